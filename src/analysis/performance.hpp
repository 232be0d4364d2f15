// make accuracy and make bench: errors against a reference setting, the work-precision diagram,
// timings and scaling fits.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

// Runs that differ only in one solver setting (the stem's last field, "_t1e-6", "_k4") against
// the runs at setting REF: per setting the largest errors, median iterations and times.
Table accuracy_table(const Table& summary, const std::string& reference);
// make bench: the work-precision diagram on measured seconds. Each summary is one repetition of
// the same runs (named <base>_<method letter><tolerance>: c cold, w warm); per setting the errors
// against the reference setting (as accuracy_table; equal in every repetition, or refused), and
// the median over the repetitions of the runs' median solve time, with its smallest and largest.
Table work_precision_table(const std::vector<Table>& repetitions, const std::string& reference);
// make bench: per group of a summary (runs repeated), the median, smallest and largest solve
// time, the median iterations and the shares of assembly and factorisation (text table); with a
// baseline summary, the ratio of the medians.
std::string timing_text(const Table& ours, const Table* baseline);
// make bench: the power law time ~ fibres^b fitted per group (least squares on the logarithms,
// gsl_fit_linear) to a scaling table (fibres time_s peak_MiB group).
std::string scaling_fits(const Table& scaling);

}  // namespace fibnet
