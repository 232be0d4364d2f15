// make stability: the stiff and extreme cases, a row per case, and the collapsed cases with weak
// matrices.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

std::string stability_markdown(const Table& cases);  // the counts, and every case that did not converge
// The stability grid's case records ("key value" files, pipeline/case.sh), a row per case.
Table cases_table(const std::vector<std::string>& case_files);

// make stability: for each collapsed case solved again with weak matrices (a summary of runs
// named <case>_G<G>), the smaller lateral stretch at each G and the exponent k of
// lambda_lat ~ G^k between the largest and smallest G. The solves that fn-solve refused (a table
// run, G_Pa, status: a lateral stretch below what the tolerance resolves is "unresolved") are
// '-' at their G, named in the column "refused"; the exponent needs both ends.
Table collapse_table(const Table& runs, const Table& refused);
// The same from the runs' files (make stability): each a solution, or the outcome (fn-solve
// --outcome) of a solve it refused, named <case>_G<G>.<ext>; none: an empty table.
Table collapse_table(const std::vector<std::string>& files);

}  // namespace fibnet
