// fn-summarize: many solution files -> one table, a row per run (for gnuplot and fn-stats).
#include <algorithm>
#include <filesystem>

#include "cli.hpp"
#include "error.hpp"
#include "solution.hpp"
#include "table.hpp"

using namespace fibnet;

int main(int argc, char** argv) {
  Tool tool("fn-summarize", "--output TABLE RUN.sol...",
            "Collects solution files into one table: a row per file, named by the file's stem, and\n"
            "a column per solution field. Every file must have the same fields.");
  tool.options.add_options()
      ("output,o", po::value<std::string>()->required(), "output: the summary table")
      ("inputs", po::value<std::vector<std::string>>()->required(), "solution files");
  tool.positional.add("inputs", -1);
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    const auto& inputs = vm["inputs"].as<std::vector<std::string>>();
    std::vector<RunFile> in;
    for (const auto& path : inputs) in.push_back({"inputs", path});
    tool.check_files(in, {{"output", vm["output"].as<std::string>()}});
    Table t;
    for (const auto& path : inputs) {
      const Solution s = read_solution(path);
      if (t.columns.empty()) {
        t.columns.push_back("run");
        for (const auto& f : s.fields) t.columns.push_back(f.first);
      }
      if (s.fields.size() + 1 != t.columns.size()) throw InputError(path + ": has " + std::to_string(s.fields.size()) + " fields, the first file has " + std::to_string(t.columns.size() - 1));
      std::vector<std::string> row{encode_token(std::filesystem::path(path).stem().string())};
      for (size_t i = 0; i < s.fields.size(); ++i) {
        if (s.fields[i].first != t.columns[i + 1]) throw InputError(path + ": field " + std::to_string(i + 1) + " is '" + s.fields[i].first + "', expected '" + t.columns[i + 1] + "'");
        row.push_back(s.fields[i].second);
      }
      t.rows.push_back(std::move(row));
    }
    Header h = tool.header("summary", vm);
    h.items.erase(std::remove_if(h.items.begin(), h.items.end(), [](const auto& kv) { return kv.first == "param.inputs"; }), h.items.end());
    h.add("runs", std::to_string(inputs.size()));
    write_table(vm["output"].as<std::string>(), t, h);
  });
}
