#include "seeds.hpp"

#include <cmath>
#include <gsl/gsl_rng.h>
#include <memory>

#include "error.hpp"

namespace fibnet {

long seed_count(double density) {
  constexpr double kParentVolume = 8.0;  // [-1, 1]^3 in RVE units
  return std::lround(kParentVolume * density);
}

unsigned long parse_seed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 10 && text.find_first_not_of("0123456789") == std::string::npos;
  const unsigned long s = digits ? std::stoul(text) : 0;
  if (!digits || s < 1 || s > kMaxSeed)
    throw InputError("--seed: must be an integer in [1, 4294967295] (GSL's mt19937 repeats other seeds' streams), got '" + text + "'");
  return s;
}

Points draw_seed_points(unsigned long seed, long count) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  Points p(count);
  for (auto& x : p)
    for (int k = 0; k < 3; ++k) x[k] = 2.0 * gsl_rng_uniform(rng.get()) - 1.0;
  return p;
}

void write_points(const std::string& path, const Points& p, const Header& header) {
  AtomicFile out(path);
  header.write(out);
  out.printf("# points = %zu\n# columns = x y z\n", p.size());
  for (const auto& x : p) out.printf("%.17g %.17g %.17g\n", x[0], x[1], x[2]);
  out.printf("# end\n");
  out.commit();
}

namespace {
Points parse(LineReader& in) {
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
  return parse(in);
}

Points parse_points(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return parse(in);
}

}  // namespace fibnet
