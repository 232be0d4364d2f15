// The claims' uncertainty over the networks (doc/results.md, "Verdicts and their uncertainty").
// The study's networks are a sample of the model's, so each verdict is judged again on resamples
// of them: the networks drawn with replacement, the same draw in every group and every cell of
// the sweep (they are the same networks there: paired), and every mean the claims read
// recomputed from the runs of the draw (the groups' and the sweep's per-run summaries). The
// tests' p-values (the groups' ANOVA and post hoc tests) are not redrawn: they are themselves
// statements about the sample.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "claims.hpp"

namespace fibnet {

struct Resampling {
  int draws = 400;   // (a share near 95 % known to about 1 %)
  unsigned long seed = 1;  // gsl_rng_mt19937: the same draws, run after run
  double level = 0.95;     // a verdict held in at least this share of the draws is the verdict
};

// The networks of the study: the groups' runs' "network" column, in order of first appearance.
std::vector<std::string> networks_of(const Evidence& e);

// The draws: each as many networks as there are, drawn uniformly with replacement.
std::vector<std::vector<std::string>> draws(const std::vector<std::string>& networks, const Resampling& r);

// The evidence as the networks of a draw (with repeats) would give it: the group runs of those
// networks, their per-group statistics (the describe block), the sweep's per-cell means (not
// their spreads, which no claim reads) and its Pearson correlation recomputed from the sweep's
// runs (e.sweep_runs); what cannot be recomputed is kept as it was. The runs' numbers are read
// once, for every draw.
class Resampler {
 public:
  explicit Resampler(const Evidence& e);
  Evidence draw(const std::vector<std::string>& pick) const;

 private:
  struct Runs;  // a summary's numeric columns, by network
  const Evidence& e_;
  std::shared_ptr<const Runs> groups_, sweep_;
};

}  // namespace fibnet
