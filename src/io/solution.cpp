#include "solution.hpp"

#include <set>
#include <stdexcept>

namespace fibnet {

void write_solution(const std::string& path, const Solution& s, const Header& header) {
  // Each value is one token (text is written encode_token'd): what a line holds, a reader reads.
  for (const auto& [k, v] : s.fields)
    if (split(v) != std::vector<std::string>{v})
      throw std::logic_error("write_solution: the value of '" + k + "' is not one token: '" + encode_token(v) + "'");
  AtomicFile out(path);
  header.write(out);
  out.printf("# columns = key value\n");
  for (const auto& [k, v] : s.fields) out.printf("%s %s\n", k.c_str(), v.c_str());
  out.printf("# end\n");
  out.commit();
}

namespace {
Solution solution_from(LineReader& in, const std::string& kind) {
  std::string first;
  if (!in.raw(first)) in.fail("empty file (expected '# fibnet " + kind + " 1')");
  if (first != "# fibnet " + kind + " 1") in.fail("not a fibnet " + kind + " file, format 1");
  Solution s;
  std::set<std::string> seen;
  std::string line;
  bool ended = false;
  while (in.raw(line)) {
    if (line == "# end") { ended = true; continue; }
    if (line.empty() || line[0] == '#') continue;
    if (ended) in.fail("content after '# end'");
    auto t = split(line);
    if (t.empty()) continue;
    if (t.size() != 2) in.fail("a solution line is 'key value', found " + std::to_string(t.size()) + " tokens");
    if (!seen.insert(t[0]).second) in.fail("duplicate key '" + t[0] + "'");
    s.add(t[0], t[1]);
  }
  if (!ended) in.fail("truncated: missing '# end'");
  return s;
}
}  // namespace

Solution read_solution(const std::string& path, const std::string& kind) {
  LineReader in(path);
  return solution_from(in, kind);
}

Solution parse_solution(const std::string& name, const std::string& text, const std::string& kind) {
  LineReader in(name, text);
  return solution_from(in, kind);
}

}  // namespace fibnet
