#include "points.hpp"

#include "error.hpp"

namespace fibnet {

void write_points(const std::string& path, const Points& p, const Header& header) {
  AtomicFile out(path);
  header.write(out);
  out.printf("# points = %zu\n# columns = x y z\n", p.size());
  for (const auto& x : p) out.printf("%.17g %.17g %.17g\n", x[0], x[1], x[2]);
  out.printf("# end\n");
  out.commit();
}

namespace {
Points points_from(LineReader& in) {
  std::string first;
  if (!in.raw(first)) in.fail("empty file (expected '# fibnet points 1')");
  if (first != "# fibnet points 1") in.fail("not a fibnet points file, format 1");
  std::vector<std::string> t;
  Points p;
  while (in.next(t)) {
    // '# points = N' comes before the points: no more are read.
    const auto declared = in.header().find("points");
    if (declared == in.header().end()) in.fail("a point line before '# points = <count>'");
    if (static_cast<long>(p.size()) >= in.to_long(declared->second, "points")) in.fail("more point lines than '# points = " + declared->second + "'");
    if (t.size() != 3) in.fail("point line needs 3 columns (x y z), has " + std::to_string(t.size()));
    p.emplace_back(in.to_double(t[0], "x"), in.to_double(t[1], "y"), in.to_double(t[2], "z"));
  }
  auto it = in.header().find("points");
  if (it == in.header().end()) in.fail("missing '# points = <count>'");
  if (std::to_string(p.size()) != it->second)
    in.fail("truncated: " + std::to_string(p.size()) + " points, header says " + it->second);
  return p;
}
}  // namespace

Points read_points(const std::string& path) {
  LineReader in(path);
  return points_from(in);
}

Points parse_points(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return points_from(in);
}

}  // namespace fibnet
