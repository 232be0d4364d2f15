// make minima: how unique a NoAg answer is. Without the matrix a network may have several stable
// equilibria at lambda_1 = 1.1, and which one a solve reaches depends on its start. Each network is
// solved from several starts: the one-step cold solve (the tables'), 2 and 4 load steps, the strain
// path, random perturbations of the reference state at several amplitudes (each interior node moved
// by up to that fraction of its shortest fibre along each axis, fn-solve --perturb), a
// continuation in G, and on periodic RVEs the same cell translated and renumbered
// (geometry/cell.hpp). Two certified minima are the same if their energies agree to 1e-9
// (relative). What this finds is a lower bound on the number of minima: other starts may find
// others. A start may also end in none (fn-solve refuses it: its status is counted). The reported
// minimum, in every table of the studies, is the one-step start's.
#pragma once
#include <string>

#include "table.hpp"

namespace fibnet {

// minima = fn-summarize of every start's solution (runs named s<seed>_<network>[_T<seed>][_N<seed>]_G..._nu...
// [_k<steps>|_L<lambda>|_a<amp>_r<seed>|_cont]), group_stats = the group runs' statistics (the
// between-network CI), refused = the starts that ended in no minimum (columns run, status: their
// outcomes; the one-step start is never among them). Markdown: the distinct minima of each network
// with the starts that reached them; their spread against the between-network CI; per kind of
// start (a perturbation per amplitude), how many left the one-step solve's minimum or found none.
std::string minima_markdown(const Table& minima, const Tables& group_stats, const Table& refused);

}  // namespace fibnet
