// The paper's claims against this reproduction (README, "Paper vs. this reproduction"; doc/model.md 8).
// Each claim reads the pipeline's tables by column name and the paper's value and the claim's
// threshold from data/paper.txt; its verdict is holds, fails, or missing (a table, block, column
// or value it needs is absent: said so, never guessed).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "report.hpp"

namespace fibnet {

enum class Verdict { holds, fails, missing };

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
std::string claims_markdown(const std::vector<Claim>& claims);
const char* verdict_name(Verdict v);  // "yes", "no", "no data"

}  // namespace fibnet
