#include "cell.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "error.hpp"

namespace fibnet {

namespace {
using Rng = std::unique_ptr<gsl_rng, void (*)(gsl_rng*)>;
Rng make_rng(unsigned long seed) {
  Rng rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  return rng;
}
}  // namespace

Eigen::Vector3d random_translation(unsigned long seed) {
  Rng rng = make_rng(seed);
  Eigen::Vector3d t;
  for (int k = 0; k < 3; ++k) t[k] = gsl_rng_uniform(rng.get());
  return t;
}

Network translate_cell(const Network& net, const Eigen::Vector3d& t) {
  if (!net.periodic) throw InputError("translate_cell: only a periodic cell translates (a clipped RVE's faces would move)");
  if (!t.allFinite()) throw InputError("translate_cell: the translation is not finite");
  Network out = net;
  std::vector<Shift> k(net.nodes(), Shift::Zero());
  for (int i = 0; i < net.nodes(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double P = net.period[a];
      // The box is [-P/2, P/2): k the whole periods that bring X + P t back into it; the
      // comparisons after the subtraction catch what rounding leaves at the edges.
      double y = net.X[i][a] + P * t[a];
      int n = static_cast<int>(std::floor((y + 0.5 * P) / P));
      y = net.X[i][a] + P * (t[a] - n);
      if (y >= 0.5 * P) y -= P, ++n;
      if (y < -0.5 * P) y += P, --n;
      out.X[i][a] = y, k[i][a] = n;
    }
  for (int f = 0; f < net.size(); ++f) out.shift[f] = net.shift[f] + k[net.fibres[f].b] - k[net.fibres[f].a];
  return out;
}

Network renumber(const Network& net, unsigned long seed) {
  Rng rng = make_rng(seed);
  std::vector<int> node(net.nodes()), fibre(net.size());  // new index -> old
  std::iota(node.begin(), node.end(), 0), std::iota(fibre.begin(), fibre.end(), 0);
  gsl_ran_shuffle(rng.get(), node.data(), node.size(), sizeof(int));
  gsl_ran_shuffle(rng.get(), fibre.data(), fibre.size(), sizeof(int));
  std::vector<int> new_of(net.nodes());
  for (int i = 0; i < net.nodes(); ++i) new_of[node[i]] = i;
  Network out = net;
  for (int i = 0; i < net.nodes(); ++i) out.X[i] = net.X[node[i]], out.face[i] = net.face[node[i]];
  for (int f = 0; f < net.size(); ++f) {
    const Fibre& g = net.fibres[fibre[f]];
    const bool swap = gsl_rng_uniform(rng.get()) < 0.5;
    out.fibres[f] = swap ? Fibre{new_of[g.b], new_of[g.a]} : Fibre{new_of[g.a], new_of[g.b]};
    if (net.periodic) out.shift[f] = swap ? Shift(-net.shift[fibre[f]]) : net.shift[fibre[f]];
  }
  return out;
}

}  // namespace fibnet
