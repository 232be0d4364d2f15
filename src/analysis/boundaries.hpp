// Is it the boundary? The paper's affine boundary against the periodic RVE (doc/studies.md,
// "Is it the boundary"; doc/model.md 2 and 6): the groups under both, the paper's claims judged
// under both, the prestretch's periodic equivalent checked against the clipped networks'
// orientation, and the answer the RVE-size series under both boundaries give.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "claims.hpp"
#include "table.hpp"

namespace fibnet {

// Two settings of the same study, side by side: the affine boundary and periodic RVEs (make
// periodic), or the committed study and a variant of it (make variant). Their names head the
// columns and the count lines.
struct Settings {
  std::string first = "affine boundary", second = "periodic";
  std::string first_note = " (the paper's)";  // beside the first's name in the claims' header
};

// Per group and variable: mean ± 95% CI under each setting (fn-stats' block 'describe' of the
// same groups), the difference and that difference in standard errors, sqrt(se_a^2 + se_p^2).
std::string boundaries_markdown(const Tables& affine, const Tables& periodic, const Settings& names = {});

// The claims (compare()) judged on each setting's evidence, a row per claim: what each gives
// and its verdict; beneath, each setting's count line and the rows whose verdicts differ.
std::string boundary_claims_markdown(const std::vector<Claim>& affine, const std::vector<Claim>& periodic, const Settings& names = {});

// The orientation of the RVE networks, clipped and periodic, at the same seed density and
// prestretch: one record per network file (its header: seed_density, prestretch, fibre_count,
// omega_ii).
struct NetworkRecord {
  double density = 0, prestretch = 0;
  bool periodic = false;
  double fibres = 0, omega11 = 0, omega22 = 0, omega33 = 0;
};
// Per (density, prestretch): each kind's n, mean fibre count and Omega_11, Omega_22 (mean ±
// SD over the networks), the periodic mean's difference from the clipped one in the clipped
// networks' SD (the network-to-network spread) and in standard errors (Welch); beneath, at how
// many of the pairs the difference is within one spread.
std::string alignment_markdown(const std::vector<NetworkRecord>& networks);

// The answer of the two RVE-size series (grids over seed_density and G_Pa, with their size-fit
// tables): per group, the value at the largest size under each boundary and whether each
// converged, in sentences that state what the numbers show, whichever way they fall.
std::string boundary_answer_markdown(const Table& affine_grid, const Tables& affine_fits, const Table& periodic_grid, const Tables& periodic_fits,
                                     const std::map<double, std::string>& group_names);

}  // namespace fibnet
