// The paper's claims against this reproduction (README, "The paper versus this reproduction";
// doc/model.md 8). Each claim is a row of a table (claims.cpp): its statement, where the paper
// makes it, and a small function that reads the pipeline's tables by column name and the paper's
// value and the claim's threshold from data/paper.txt.
//
// A verdict says what kind of evidence the row is:
//   holds / fails   a reproduction: the model could have disagreed, and did not / did;
//   calibrated      a target the study's inputs were tuned to reach (make calibrate), so that
//                   agreeing tests nothing (fails if the calibration missed it);
//   input           a value the study sets, or one that follows from them alone;
//   missing         a table, block, column or value it needs is absent: said so, never guessed.
// A claim about a range (every G above a threshold, every cell of the sweep) is judged at every
// point of the range, and the row reports each point. A claim about stresses whose verdict can
// depend on the reading of Eq. 2 (V the current or the reference volume, stress.hpp) is judged
// under both, a row each.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "report.hpp"

namespace fibnet {

enum class Verdict { holds, fails, missing, calibrated, input };

struct Claim {
  std::string claim, paper, ours;
  Verdict verdict = Verdict::missing;
  std::string note;
};

// What the claims are judged on: the group runs (fn-summarize), their statistics (fn-stats),
// the sweep's grid and statistics. Any of them may be absent.
struct Evidence {
  std::optional<Table> groups;
  std::optional<Tables> group_stats;
  std::optional<Table> sweep_grid;
  std::optional<Tables> sweep_stats;
};

std::vector<Claim> compare(const Values& paper, const Evidence& e);
// The table, then one line that counts the verdicts by kind (reproductions apart from the
// calibration targets and inputs).
std::string claims_markdown(const std::vector<Claim>& claims);
const char* verdict_name(Verdict v);  // "yes", "no", "no data", "calibrated", "input"

}  // namespace fibnet
