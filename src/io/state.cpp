#include "state.hpp"

#include "error.hpp"

namespace fibnet {

void write_state(const std::string& path, const State& s, const Header& header) {
  AtomicFile out(path);
  header.write(out);
  out.printf("# axis = %d\n", s.axis + 1);
  for (int k = 0; k < 3; ++k) out.printf("# lambda%d = %.17g\n", k + 1, s.lambda[k]);
  out.printf("# nodes = %zu\n# columns = id x y z\n", s.x.size());
  for (size_t i = 0; i < s.x.size(); ++i) out.printf("%zu %.17g %.17g %.17g\n", i, s.x[i][0], s.x[i][1], s.x[i][2]);
  out.printf("# end\n");
  out.commit();
}

namespace {
State state_from(LineReader& in) {
  std::string first;
  if (!in.raw(first)) in.fail("empty file (expected '# fibnet state 1')");
  if (first != "# fibnet state 1") in.fail("not a fibnet state file, format 1");
  State s;
  std::vector<std::string> t;
  std::string line;
  bool ended = false;
  long declared = -1;  // '# nodes = N', which comes before the node lines: no more are read
  while (in.raw(line)) {
    if (line == "# end") { ended = true; continue; }
    if (line.empty() || line[0] == '#') continue;
    if (ended) in.fail("content after '# end'");
    if (declared < 0) {
      const auto it = in.header().find("nodes");
      if (it == in.header().end()) in.fail("a node line before '# nodes = <count>'");
      declared = in.to_long(it->second, "nodes");
    }
    if (static_cast<long>(s.x.size()) >= declared) in.fail("more node lines than '# nodes = " + std::to_string(declared) + "'");
    t = split(line);
    if (t.size() != 4) in.fail("a node line is 'id x y z', found " + std::to_string(t.size()) + " tokens");
    if (in.to_long(t[0], "node id") != static_cast<long>(s.x.size()))
      in.fail("node id " + t[0] + " out of order (expected " + std::to_string(s.x.size()) + ")");
    s.x.emplace_back(in.to_double(t[1], "x"), in.to_double(t[2], "y"), in.to_double(t[3], "z"));
  }
  if (!ended) in.fail("truncated: missing '# end'");
  const auto& h = in.header();
  auto number = [&](const std::string& key) {
    auto it = h.find(key);
    if (it == h.end()) in.fail("missing '# " + key + " = <value>'");
    return in.to_double(it->second, key.c_str());
  };
  const double axis = number("axis");
  if (axis != 1 && axis != 2 && axis != 3) in.fail("axis must be 1, 2 or 3");
  s.axis = static_cast<int>(axis) - 1;
  for (int k = 0; k < 3; ++k) {
    s.lambda[k] = number("lambda" + std::to_string(k + 1));
    if (!(s.lambda[k] > 0)) in.fail("lambda" + std::to_string(k + 1) + " must be > 0");
  }
  if (number("nodes") != static_cast<double>(s.x.size()))
    in.fail("truncated: " + std::to_string(s.x.size()) + " nodes, header says " + h.at("nodes"));
  return s;
}
}  // namespace

State read_state(const std::string& path) {
  LineReader in(path);
  return state_from(in);
}

State parse_state(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return state_from(in);
}

}  // namespace fibnet
