// The paper's claims against this reproduction (README, "The paper versus this reproduction";
// doc/model.md 8). Each claim is a row of a table (claims.cpp): its statement, where the paper
// makes it, and a small function that reads the pipeline's tables by column name and the paper's
// value and the claim's threshold from data/paper.txt.
//
// A verdict says what kind of evidence the row is:
//   holds / fails     the model could have disagreed, and did not / did;
//   partly            a claim about a range (groups, values of G or nu_m, cells) that holds on a
//                     part of it only: the row names the part;
//   undecided         the verdict does not survive the networks' resampling (bootstrap.hpp): it
//                     is held in fewer than 95 % of the draws (the row says in how many);
//   calibrated        a target the study's inputs were tuned to reach (make calibrate), or what
//                     follows from such a target, so that agreeing tests nothing (fails if the
//                     calibration missed it);
//   input             a value the study sets;
//   by construction   what follows from another row or from the equations, by one rule: the same
//                     verdict given by the affine motion at the measured stretches, or by the
//                     measured stretches through the matrix's law, or by another row, named
//                     (fails if the claim does not hold);
//   missing           a table, block, column or value it needs is absent: said so, never guessed.
// And each row is one of three kinds: a reproduction of the paper as its text defines the
// quantities (stresses are Cauchy stresses: the paper says so); an alternative, the same claim
// with the stresses per reference volume (as if the paper's code had divided Eq. 2's force sums
// by the undeformed volume), reported beside it and counted apart; or an aside, a comparison that
// is not a claim of the model (the run time). A claim about a range (every G above a threshold,
// every cell of the sweep) is judged at every point of the range, and the row reports each point.
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "markdown.hpp"
#include "paper_tables.hpp"
#include "values.hpp"

namespace fibnet {

enum class Verdict { holds, fails, missing, calibrated, input, implied, partly, undecided };
enum class Kind { reproduction, alternative, aside };

struct Claim {
  std::string claim, paper, ours;
  Verdict verdict = Verdict::missing;
  std::string note;
  Kind kind = Kind::reproduction;
  // The number the verdict turns on, where there is one (a ratio against its threshold, a
  // share), with what it is called: the networks' resampling gives its interval.
  double statistic = NAN;
  std::string statistic_name;
  std::string support;  // how the verdict fared over the resampled networks (compare, with a Resampling)
};

// What the claims are judged on: the group runs (fn-summarize), their statistics (fn-stats),
// the sweep's grid and statistics, and the groups. Any of them may be absent.
struct Evidence {
  std::optional<Table> groups;
  std::optional<Tables> group_stats;
  std::optional<Table> sweep_grid;
  std::optional<Tables> sweep_stats;
  // The groups themselves (data/groups.txt): which label has no matrix (G = 0, the paper's
  // NoAg), which have one, and their order by G. A claim about the groups without them has no data.
  std::vector<Group> design;
  std::optional<Table> sweep_runs = std::nullopt;  // the sweep's per-run summary: for the affine correlation and the resampling
};

struct Resampling;
// The claims judged on e; with a Resampling, each reproduction's verdict again on resamples of
// the networks (bootstrap.hpp): undecided where it is held in fewer than its level of the draws.
std::vector<Claim> compare(const Values& paper, const Evidence& e, const Resampling* resampling = nullptr);
// The table, then one line that counts the verdicts: the reproductions apart from the
// calibration targets, inputs and what holds by construction, the alternatives and asides apart.
std::string claims_markdown(const std::vector<Claim>& claims);
// The same table with short cells for the README's first screens: the claim, the paper, the
// first clause of this reproduction's value, the verdict (the notes stay in the full table).
std::string claims_brief_markdown(const std::vector<Claim>& claims);
// The headline: the count line, then a line for each reproduction that does not hold whole (no,
// partly, undecided), the paper's value beside this reproduction's.
std::string claims_headline(const std::vector<Claim>& claims);
std::string claims_count(const std::vector<Claim>& claims);  // that count line alone
const char* verdict_name(Verdict v);  // "yes", "no", "no data", "calibrated", "input", "by construction", "partly", "undecided"

}  // namespace fibnet
