// fn-summarize: many solution files -> one table, a row per run (for gnuplot and fn-stats).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <sys/stat.h>

#include "cli.hpp"
#include "error.hpp"
#include "solution.hpp"
#include "table.hpp"

using namespace fibnet;

int main(int argc, char** argv) {
  Tool tool("fn-summarize", "--output TABLE RUN.sol...",
            "Collects solution files into one table: a row per file, named by the file's stem, and\n"
            "a column per solution field. Every file must have the same fields.");
  std::string output;
  std::vector<std::string> inputs;
  tool.options.add_options()
      ("output,o", po::value(&output)->required(), "output: the summary table")
      ("inputs", po::value(&inputs)->required(), "solution files");
  tool.positional.add("inputs", -1);
  tool.examples = {"fn-summarize --output runs.tsv s1-NoAg.sol s1-HiAg.sol"};
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    std::vector<RunFile> in;
    for (const auto& path : inputs) in.push_back({"inputs", path});
    tool.check_files(in, {{"output", output}});
    // A run is a row once: the same file given twice (by another path, or a hard link) is refused.
    std::map<std::pair<dev_t, ino_t>, std::string> files;
    for (const auto& path : inputs) {
      struct stat st;
      if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
      if (const auto [it, fresh] = files.emplace(std::make_pair(st.st_dev, st.st_ino), path); !fresh)
        throw InputError("--inputs: '" + path + "' is the same file as '" + it->second + "': each run once");
    }
    Table t;
    for (const auto& path : inputs) {
      const Solution s = read_solution(path);
      if (t.columns.empty()) {
        t.columns.push_back("run");
        for (const auto& f : s.fields) t.columns.push_back(f.first);
      }
      // The same fields in the same order as the first file's; else the first that differs, by name.
      for (size_t i = 0; i < std::max(s.fields.size(), t.columns.size() - 1); ++i) {
        const std::string* want = i + 1 < t.columns.size() ? &t.columns[i + 1] : nullptr;
        const std::string* got = i < s.fields.size() ? &s.fields[i].first : nullptr;
        if (want && got && *want == *got) continue;
        const bool has_want = want && std::any_of(s.fields.begin(), s.fields.end(), [&](const auto& f) { return f.first == *want; });
        if (want && !has_want) throw InputError(path + ": no field '" + *want + "' (" + inputs.front() + " has it)");
        if (got && std::find(t.columns.begin() + 1, t.columns.end(), *got) == t.columns.end())
          throw InputError(path + ": field '" + *got + "' is not one of " + inputs.front() + "'s");
        throw InputError(path + ": field " + std::to_string(i + 1) + " is '" + *got + "', expected '" + *want + "' (the order of " + inputs.front() + ")");
      }
      std::vector<std::string> row{encode_token(std::filesystem::path(path).stem().string())};
      for (const auto& f : s.fields) row.push_back(f.second);
      t.rows.push_back(std::move(row));
    }
    refuse_repeated_inputs("inputs", inputs);  // a copy of a run is the run again (its bytes, hashed as read)
    Header h = tool.header("summary", vm);
    h.items.erase(std::remove_if(h.items.begin(), h.items.end(), [](const auto& kv) { return kv.first == "param.inputs"; }), h.items.end());
    h.add("runs", std::to_string(inputs.size()));
    write_table(output, t, h);
  });
}
