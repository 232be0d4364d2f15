// make verify: a regenerated study against the one the repository holds, compared as data.
//
// Figures are compared through the tables they plot, not their bytes: PNG and SVG bytes hold only
// on the same gnuplot, cairo and fonts, and a changed number can render alike. Two tables agree
// when they have the same blocks, columns and rows, every text value is the same (a path by its
// file name: the two runs write into different folders), and every number b of the regenerated
// table is within rtol of the committed a, relative to the larger of |a| and |b|, or within 1e-8
// of the column's largest |value| (the solver's resolution: a value that is zero up to rounding,
// 1e-17 against -3e-18, agrees).
// Columns and fields named time_* are measurements and are not compared; nor are '#' lines
// (provenance). The README's tables (Markdown) agree when every line has the same text between
// its numbers, and each number is within one unit of its last printed digit (a value that moved
// in its seventh digit may round the other way); the columns named `exact` (the comparison's
// verdicts) must be the same text.
#pragma once
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

// One line per difference ("file: block b, row r, column c: a against b"), empty if they agree.
std::vector<std::string> diff_tables(const Tables& committed, const Tables& made, double rtol);
std::vector<std::string> diff_markdown(const std::string& name, const std::string& committed, const std::string& made,
                                       const std::vector<std::string>& exact);

// The file with what differs between two runs of the same study masked: time_* columns and
// fields, the tool's version and build, the inputs' SHA-256 (their headers hold the build), the
// "# param.output" line; the "# slurm_job" line (only where Slurm ran the tool) is dropped (the
// tests' comparisons of two runs).
std::string masked(const std::string& path);

}  // namespace fibnet
