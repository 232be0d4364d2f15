#include "calibration.hpp"

#include <algorithm>
#include <cmath>

#include "error.hpp"

namespace fibnet {


// ---- the strain path's end against the one-step solve ---------------------------------------------

// ---- calibration (make calibrate) ----------------------------------------------------------------
std::string calibration_verdict(const Table& g, const Values& rec, const std::string& grid_name) {
  const double fmin = rec.get("calibration.fibres_min"), fmax = rec.get("calibration.fibres_max"), target = rec.get("calibration.poisson_target");
  // The cell of the fibre-count range whose mean Poisson's ratio (in a strain measure) is nearest the target.
  auto nearest = [&](const std::string& column) {
    long best = -1;
    for (size_t r = 0; r < g.rows.size(); ++r) {
      const double f = g.number(r, "mean_fibres");
      if (f < fmin || f > fmax) continue;
      if (best < 0 || std::abs(g.number(r, column) - target) < std::abs(g.number(best, column) - target)) best = static_cast<long>(r);
    }
    return best;
  };
  std::string out = "# fibnet calibration verdict (from " + grid_name + ")\n" +
                    strf("# rule: mean fibres in [%g, %g], mean NoAg Poisson's ratio (engineering strain) nearest %g\n", fmin, fmax, target);
  const long best = nearest("mean_poisson");
  if (best < 0) return out + "no cell of the grid has its mean fibre count in the range\n";
  const double d = g.number(best, "seed_density"), p = g.number(best, "prestretch");
  out += strf("chosen seed_density %g prestretch %g: %.0f fibres, NoAg Poisson ratio %.3f\n", d, p, g.number(best, "mean_fibres"), g.number(best, "mean_poisson"));
  const double rd = rec.get("seed_density"), rp = rec.get("prestretch");
  out += strf("recorded in %s: seed_density %g prestretch %g: %s\n", rec.source.c_str(), rd, rp, rd == d && rp == p ? "agrees" : "DIFFERS from the verdict");
  // The same rule in the other strain measures (the study's choice is engineering strain).
  // The same rule in the other strain measures (the study's choice is engineering strain); the
  // target is reached if the range's cells lie on both sides of it.
  for (const auto& [name, column] : {std::pair<const char*, const char*>{"logarithmic", "mean_poisson_log"}, {"Green", "mean_poisson_green"}}) {
    if (!g.has(column)) continue;
    const long b = nearest(column);
    bool above = false, below = false;
    for (size_t r = 0; r < g.rows.size(); ++r)
      if (g.number(r, "mean_fibres") >= fmin && g.number(r, "mean_fibres") <= fmax) (g.number(r, column) >= target ? above : below) = true;
    out += strf("in %s strain the rule would choose seed_density %g prestretch %g: %.0f fibres, NoAg Poisson ratio %.3f (%.3f at the recorded cell)%s\n",
                name, g.number(b, "seed_density"), g.number(b, "prestretch"), g.number(b, "mean_fibres"), g.number(b, column), g.number(best, column),
                above && below ? "" : strf("; the target %g is not reached in the grid", target).c_str());
  }
  return out;
}

}  // namespace fibnet
