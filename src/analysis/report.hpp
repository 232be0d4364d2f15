// Reports: the tables the README shows, made from the pipeline's table files by column name
// (fn-report). Markdown for people; the derived tables (accuracy, stability cases, the strain
// path's end against the one-step solve) in the table format (table.hpp) for gnuplot.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

// "m ± h", each with the printf format f.
std::string pm(double m, double h, const char* f);

// A Markdown table.
struct Markdown {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string str() const;
};

// "name value" lines (data/paper.txt, data/calibration.txt): the values a report compares with.
struct Values {
  std::string source;
  std::map<std::string, double> v;
  double get(const std::string& name) const;  // throws InputError if absent
  bool has(const std::string& name) const { return v.count(name) > 0; }
};
Values read_values(const std::string& path);
Values parse_values(const std::string& name, const std::string& text);

// data/groups.txt: "name G_Pa nu_m" per line, the simulation groups.
struct Group {
  std::string name;
  double G, nu;
};
std::vector<Group> read_groups(const std::string& path);

// The per-group statistic FIELD (mean, sd, ci95_half ...) of VARIABLE in GROUP: fn-stats'
// block 'describe'.
double group_stat(const Tables& stats, const std::string& variable, const std::string& group, const std::string& field);
std::vector<std::string> stat_groups(const Tables& stats);  // in the order of the file

// The README's tables.
// Per group, mean ± 95% CI half-width of each column (fn-stats' block 'describe').
struct Described {
  std::string variable, header;
};
std::string describe_markdown(const Tables& stats, const std::vector<Described>& columns);
std::string groups_markdown(const Tables& stats);    // the paper's variables
std::string pressure_markdown(const Tables& stats);  // Fig. 8's mechanism: the matrix's mean and lateral stresses
std::string tests_markdown(const Tables& stats);
std::string sweep_markdown(const Table& grid);
std::string size_markdown(const Table& grid, const std::map<double, std::string>& group_names);
std::string table_markdown(const Tables& t);  // any table file, every block as it is
std::string stability_markdown(const Table& cases);
std::string calibration_verdict(const Table& grid, const Values& recorded, const std::string& grid_name);

// The numbers a reproduction is judged by, one "key value" per line: per-group means, per-cell
// sweep means and Pearson's r (make test compares them with tests/reference/reduced.txt).
std::string key_numbers(const Tables& group_stats, const Table& sweep_grid, const Tables& sweep_stats);

// Derived tables.
// Runs that differ only in one solver setting (the stem's last field, "_t1e-6", "_k4") against
// the runs at setting REF: per setting the largest errors, median iterations and times.
Table accuracy_table(const Table& summary, const std::string& reference);
// make bench: the work-precision diagram on measured seconds. Each summary is one repetition of
// the same runs (named <base>_<method letter><tolerance>: c cold, w warm); per setting the errors
// against the reference setting (as accuracy_table; equal in every repetition, or refused), and
// the median over the repetitions of the runs' median solve time, with its smallest and largest.
Table work_precision_table(const std::vector<Table>& repetitions, const std::string& reference);
// The stability grid's case records ("key value" files, pipeline/case.sh), a row per case.
Table cases_table(const std::vector<std::string>& case_files);

// make rve-size: per group (G) and variable (poisson, sigma_tot_11_Pa, nfm_share) of a grid over
// seed_density and G_Pa, the trend in the fibre count n fitted to the means, weighted by their
// standard errors (gsl_fit_wlinear), in two forms: "limit", y = a + b n^(-1/3), the boundary
// layer of an RVE whose surface-to-volume ratio falls as n^(-1/3), with a the large-RVE limit;
// "log", y = a + b ln n, a drift that has no limit. Block "fits": the coefficients, their
// standard errors, chi^2 per degree of freedom, and the change between the two largest sizes
// with its 95% half-width (converged: the change within it). Block "curves": each fit sampled
// over the sizes, for the figure.
Tables size_fit_tables(const Table& grid, const std::map<double, std::string>& group_names);
std::string size_fit_markdown(const Tables& fits);  // the fits block, a row per group and variable
// make rve-size: the calibration redone at each size of a grid over seed_density, prestretch
// and G_Pa: per size and prestretch the NoAg Poisson's ratio and the matrix groups' shares of
// sigma_11, the prestretch at which the NoAg ratio reaches `target` (linear between the
// bracketing grid values) and the shares there (Markdown).
std::string size_calibration_markdown(const Table& grid, const std::map<double, std::string>& group_names, double target);
// make bench: per group of a summary (runs repeated), the median, smallest and largest solve
// time, the median iterations and the shares of assembly and factorisation (text table); with a
// baseline summary, the ratio of the medians.
std::string timing_text(const Table& ours, const Table* baseline);
// make bench: the power law time ~ fibres^b fitted per group (least squares on the logarithms,
// gsl_fit_linear) to a scaling table (fibres time_s peak_MiB group).
std::string scaling_fits(const Table& scaling);
// make stability: for each collapsed case solved again with weak matrices (a summary of runs
// named <case>_G<G>), the smaller lateral stretch at each G and the exponent k of
// lambda_lat ~ G^k between the largest and smallest G.
Table collapse_table(const Table& runs);

// The file with what differs between two runs of the same study masked: time_* columns and
// fields, the tool's version and build, the inputs' SHA-256 (their headers hold the build), the
// "# param.output" line; the "# slurm_job" line (only where Slurm ran the tool) is dropped (the
// tests' comparisons of two runs).
std::string masked(const std::string& path);

}  // namespace fibnet
