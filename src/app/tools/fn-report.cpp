// fn-report: the pipeline's tables -> the README's tables and the paper-vs-reproduction
// comparison, every column found by name (report.hpp, claims.hpp). One command per report.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <map>
#include <regex>

#include "claims.hpp"
#include "cli.hpp"
#include "error.hpp"
#include "report.hpp"
#include "minima.hpp"
#include "sensitivity.hpp"
#include "strain_path.hpp"
#include "verify.hpp"

using namespace fibnet;

namespace {

struct Command {
  const char* name;
  const char* inputs;  // for --help and the arity check: the inputs, in order ("..." many)
  const char* what;
};

const Command kCommands[] = {
    {"groups", "GROUP_STATS", "per group: mean ± 95% CI of each variable (Markdown)"},
    {"pressure", "GROUP_STATS", "per group: the matrix's pressure and lateral stresses, the network's lateral stress (Markdown)"},
    {"tests", "GROUP_STATS", "the ANOVA and the post hoc t-tests (Markdown)"},
    {"sweep", "SWEEP_GRID", "the (G, nu_m) grid: mean ± SD over the networks (Markdown)"},
    {"size", "SIZE_GRID", "the RVE-size study (Markdown; --groups)"},
    {"size-fit", "SIZE_GRID", "make rve-size: the trend in the fibre count fitted per group and variable (table; --groups)"},
    {"size-trend", "SIZE_FITS", "make rve-size: the fits, a row per group and variable (Markdown)"},
    {"size-calibration", "CALIBRATION_GRID", "make rve-size: per size, the prestretch that gives the target NoAg Poisson's ratio (Markdown; --groups, --recorded)"},
    {"path", "PATH_GRID", "the strain path: a row per group and step (Markdown; --groups)"},
    {"path-increments", "PATH_SUMMARY", "the strain path: tangent stiffness and incremental Poisson's ratio per network and interval (table)"},
    {"increments", "INCREMENTS_GRID", "the strain path's increments: a row per group and interval (Markdown; --groups)"},
    {"table", "TABLE", "any table file, every block as it is (Markdown)"},
    {"text", "FILE", "a text file as a code block (Markdown)"},
    {"stability", "CASES_TABLE", "the stability grid: counts, and every case that did not converge (Markdown)"},
    {"minima", "MINIMA_SUMMARY GROUP_STATS", "the NoAg minima per network and their spread (Markdown)"},
    {"sensitivity", "GRID...", "the one-at-a-time scans against the paper: a grid over E_f_Pa is the G* scan (Markdown; --paper, --groups, --readings)"},
    {"readings", "READINGS_GRID", "the readings of the paper, a row each (Markdown; --paper, --readings)"},
    {"strain-measures", "PRESTRETCH_GRID", "the calibration under each strain measure of Poisson's ratio (Markdown; --paper, --groups)"},
    {"compare", "GROUPS_SUMMARY GROUP_STATS SWEEP_GRID SWEEP_STATS", "the paper's claims against ours (Markdown; --paper); a '-' input is absent"},
    {"calibration", "CALIBRATION_GRID", "the calibration's verdict (text; --recorded)"},
    {"key-numbers", "GROUP_STATS SWEEP_GRID SWEEP_STATS", "the numbers make test compares ('key value' lines)"},
    {"accuracy", "SUMMARY", "errors per solver setting against the runs at --reference (table)"},
    {"work-precision", "SUMMARY...", "make bench: each summary one repetition; errors against --reference and the median time with its spread (table)"},
    {"cases", "CASE...", "the stability grid's case records as one table (table)"},
    {"path-vs-one-step", "PATH_SUMMARY GROUPS_SUMMARY", "the strain path's end against the one-step solves (table; --lambda1)"},
    {"timing", "SUMMARY...", "make bench: per group the median, smallest, largest time, iterations, time shares; a second summary (the baseline): the ratio (text)"},
    {"scaling", "SCALING_TABLE", "make bench: the power law time ~ fibres^b fitted per group (text)"},
    {"collapse", "RUNS_SUMMARY", "make stability: the collapsed cases with weak matrices, lambda_lat ~ G^k (table)"},
    {"mask", "FILE", "the file with run times and tool versions masked, for comparing two runs (text)"},
    {"diff-data", "COMMITTED MADE", "make verify: two tables as numbers, within --rtol; the differences (text), exit 1 if any"},
    {"diff-table", "COMMITTED MADE", "make verify: two Markdown tables, each number within a unit of its last digit, the --exact columns as text; the differences (text), exit 1 if any"},
};

const Command& find_command(const std::string& name) {
  for (const auto& c : kCommands)
    if (name == c.name) return c;
  throw InputError("unknown command '" + name + "' (see --help)");
}

size_t arity(const Command& c) {
  const std::string s = c.inputs;
  if (s.find("...") != std::string::npos) return 0;
  return static_cast<size_t>(std::count(s.begin(), s.end(), ' ') + 1);
}

std::string help_text() {
  std::string s =
      "Renders the pipeline's tables for people (Markdown for the README), derives the tables that\n"
      "are computed from other tables, and judges the paper's claims (data/paper.txt: each claim's\n"
      "value and threshold). Every column is found by its name. Commands:\n";
  for (const auto& c : kCommands) s += strf("  %-17s %s\n  %-17s   %s\n", c.name, c.inputs, "", c.what);
  return s;
}

// The kind a file says it is on its first line ("# fibnet <kind> <format>"), or "?".
std::string file_kind(const std::string& path) {
  LineReader first(path);
  std::string line;
  first.raw(line);
  return line.rfind("# fibnet ", 0) == 0 ? line.substr(9, line.rfind(' ') - 9) : "?";
}

std::vector<std::string> lines_of(const std::string& path) {
  LineReader r(path);
  std::vector<std::string> v;
  std::string line;
  while (r.raw(line)) v.push_back(line);
  return v;
}

std::string read_text(const std::string& path) {
  std::string s;
  for (const auto& line : lines_of(path)) s += line + "\n";
  return s;
}

std::map<double, std::string> group_names(const std::string& path) {
  std::map<double, std::string> m;
  for (const auto& g : read_groups(path)) m[g.G] = g.name;
  return m;
}

std::map<std::string, double> group_G(const std::string& path) {
  std::map<std::string, double> m;
  for (const auto& g : read_groups(path)) m[g.name] = g.G;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  Tool tool("fn-report", "COMMAND INPUT... --output FILE [options]", help_text());
  tool.options.add_options()
      ("command", po::value<std::string>()->required(), "what to make (above)")
      ("inputs", po::value<std::vector<std::string>>()->default_value({}, ""), "input files")
      ("output,o", po::value<std::string>()->required(), "output file ('-': standard output)")
      ("list", po::value<std::string>(), "a file naming further inputs, separated by white space (more than a command line holds)")
      ("paper", po::value<std::string>()->default_value("data/paper.txt"), "the paper's values and the claims' thresholds")
      ("groups", po::value<std::string>()->default_value("data/groups.txt"), "the simulation groups (name G_Pa nu_m)")
      ("recorded", po::value<std::string>()->default_value("data/calibration.txt"), "the recorded calibration")
      ("readings", po::value<std::string>()->default_value("data/readings.txt"), "the readings of the paper (the first: this project's)")
      ("reference", po::value<std::string>(), "accuracy: the setting the others are compared with")
      ("lambda1", real("lambda1", 1.1, Range(0, 10, true)), "path-vs-one-step: the strain path's last lambda_1")
      ("rtol", real("rtol", 1e-6, Range(0, 1)), "diff-data: the relative tolerance")
      ("exact", po::value<std::string>()->default_value(""), "diff-table: comma-separated columns compared as text");
  tool.positional.add("command", 1).add("inputs", -1);
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    const std::string cmd = vm["command"].as<std::string>();
    const Command& c = find_command(cmd);
    std::vector<std::string> in = vm["inputs"].as<std::vector<std::string>>();
    if (vm.count("list")) {
      LineReader list(vm["list"].as<std::string>());
      std::vector<std::string> t;
      while (list.next(t)) in.insert(in.end(), t.begin(), t.end());
    }
    const size_t n = arity(c);
    if ((n && in.size() != n) || (!n && in.empty()))
      throw InputError(cmd + ": expected " + c.inputs + ", got " + std::to_string(in.size()) + " input(s)");
    const std::string output = vm["output"].as<std::string>();
    std::vector<RunFile> inputs;
    for (const auto& p : in)
      if (p != "-") inputs.push_back({"inputs", p});
    if (vm.count("list")) inputs.push_back({"list", vm["list"].as<std::string>()});
    // The data files the command reads, given or defaulted: an output never overwrites one.
    const std::map<std::string, std::vector<const char*>> reads = {
        {"compare", {"paper"}}, {"sensitivity", {"paper", "groups", "readings"}}, {"readings", {"paper", "readings"}},
        {"strain-measures", {"paper", "groups"}}, {"path", {"groups"}}, {"increments", {"groups"}}, {"size", {"groups"}}, {"calibration", {"recorded"}},
        {"size-fit", {"groups"}}, {"size-calibration", {"groups", "recorded"}}};
    if (auto it = reads.find(cmd); it != reads.end())
      for (const char* opt : it->second) inputs.push_back({opt, vm[opt].as<std::string>()});
    tool.check_files(inputs, output == "-" ? std::vector<RunFile>{} : std::vector<RunFile>{{"output", output}});
    auto tables = [](const std::string& p, const char* kind) { return read_tables(p, kind); };
    auto table = [](const std::string& p, const char* kind) { return read_table(p, kind); };

    std::string text;  // a Markdown or text output, or:
    Table derived;     // a table output (one block), or
    Tables blocks;     // one of several blocks
    bool is_table = false;
    if (cmd == "groups") text = groups_markdown(tables(in[0], "stats"));
    else if (cmd == "pressure") text = pressure_markdown(tables(in[0], "stats"));
    else if (cmd == "tests") text = tests_markdown(tables(in[0], "stats"));
    else if (cmd == "sweep") text = sweep_markdown(table(in[0], "stats"));
    else if (cmd == "size") text = size_markdown(table(in[0], "stats"), group_names(vm["groups"].as<std::string>()));
    else if (cmd == "size-fit") {
      blocks = size_fit_tables(table(in[0], "stats"), group_names(vm["groups"].as<std::string>()));
      is_table = true;
    } else if (cmd == "size-trend") text = size_fit_markdown(tables(in[0], "size-fit"));
    else if (cmd == "size-calibration") {
      text = size_calibration_markdown(table(in[0], "stats"), group_names(vm["groups"].as<std::string>()),
                                       read_values(vm["recorded"].as<std::string>()).get("calibration.poisson_target"));
    } else if (cmd == "path-increments") {
      derived = path_increments(table(in[0], "summary"));
      is_table = true;
    } else if (cmd == "increments") {
      text = increments_markdown(table(in[0], "stats"), group_names(vm["groups"].as<std::string>()));
    } else if (cmd == "path") {
      text = path_markdown(table(in[0], "stats"), group_names(vm["groups"].as<std::string>()));
    } else if (cmd == "table") {
      text = table_markdown(tables(in[0], file_kind(in[0]).c_str()));
    } else if (cmd == "text") {
      text = "```\n";
      for (const auto& line : lines_of(in[0]))
        if (line.rfind("# fibnet ", 0) != 0) text += line + "\n";
      text += "```\n";
    } else if (cmd == "stability") text = stability_markdown(table(in[0], "stability"));
    else if (cmd == "minima") text = minima_markdown(table(in[0], "summary"), tables(in[1], "stats"));
    else if (cmd == "sensitivity") {
      const Values paper = read_values(vm["paper"].as<std::string>());
      const auto G = group_G(vm["groups"].as<std::string>());
      for (const auto& p : in) {
        const Table g = table(p, "stats");
        // fn-stats --grid G_Pa,PARAM: the scanned parameter is the grid's other key.
        if (g.columns.size() < 2 || g.columns[0] != "G_Pa") throw InputError(p + ": not a grid over G_Pa and a parameter");
        text += g.columns[1] == "E_f_Pa" ? "**G\\* = G s^2 / (E_f A)**, scanned by E_f\n\n" +
                                               gamma_scan_markdown(paper, read_readings(vm["readings"].as<std::string>()).front(), g) + "\n"
                                         : scan_markdown(paper, G, g.columns[1], g);
      }
    } else if (cmd == "readings") {
      text = readings_markdown(read_values(vm["paper"].as<std::string>()), read_readings(vm["readings"].as<std::string>()), table(in[0], "stats"));
    } else if (cmd == "strain-measures") {
      text = strain_measures_markdown(read_values(vm["paper"].as<std::string>()), group_G(vm["groups"].as<std::string>()), table(in[0], "stats"));
    } else if (cmd == "compare") {
      Evidence e;
      if (in[0] != "-") e.groups = table(in[0], "summary");
      if (in[1] != "-") e.group_stats = tables(in[1], "stats");
      if (in[2] != "-") e.sweep_grid = table(in[2], "stats");
      if (in[3] != "-") e.sweep_stats = tables(in[3], "stats");
      text = claims_markdown(compare(read_values(vm["paper"].as<std::string>()), e));
    } else if (cmd == "calibration") {
      text = calibration_verdict(table(in[0], "stats"), read_values(vm["recorded"].as<std::string>()), in[0]);
    } else if (cmd == "key-numbers") {
      text = key_numbers(tables(in[0], "stats"), table(in[1], "stats"), tables(in[2], "stats"));
    } else if (cmd == "timing") {
      if (in.size() > 2) throw InputError("timing: expected SUMMARY [BASELINE_SUMMARY], got " + std::to_string(in.size()) + " inputs");
      const Table ours = table(in[0], "summary");
      const std::optional<Table> base = in.size() > 1 ? std::optional<Table>(table(in[1], "summary")) : std::nullopt;
      text = timing_text(ours, base ? &*base : nullptr);
    } else if (cmd == "scaling") {
      text = scaling_fits(table(in[0], "scaling"));
    } else if (cmd == "collapse") {
      derived = collapse_table(table(in[0], "summary"));
      is_table = true;
    } else if (cmd == "mask") {
      text = masked(in[0]);
    } else if (cmd == "diff-data" || cmd == "diff-table") {
      std::vector<std::string> d;
      if (cmd == "diff-data") {
        // (the kind is the committed file's: both must be one)
        const std::string kind = file_kind(in[0]);
        d = diff_tables(read_tables(in[0], kind), read_tables(in[1], kind), vm["rtol"].as<double>());
      } else {
        std::vector<std::string> exact;
        for (const auto& t : split(std::regex_replace(vm["exact"].as<std::string>(), std::regex(","), " "))) exact.push_back(t);
        d = diff_markdown(in[1] + " against " + in[0], read_text(in[0]), read_text(in[1]), exact);
      }
      for (const auto& line : d) text += line + "\n";
      if (!d.empty()) {
        std::fputs(text.c_str(), stderr);
        throw NumericalError(std::to_string(d.size()) + " difference(s) between " + in[1] + " and " + in[0]);
      }
    } else if (cmd == "accuracy") {
      if (!vm.count("reference")) throw InputError("accuracy: --reference SETTING is required");
      derived = accuracy_table(table(in[0], "summary"), vm["reference"].as<std::string>());
      is_table = true;
    } else if (cmd == "work-precision") {
      if (!vm.count("reference")) throw InputError("work-precision: --reference SETTING is required");
      std::vector<Table> reps;
      for (const auto& p : in) reps.push_back(table(p, "summary"));
      derived = work_precision_table(reps, vm["reference"].as<std::string>());
      is_table = true;
    } else if (cmd == "cases") {
      derived = cases_table(in);
      is_table = true;
    } else if (cmd == "path-vs-one-step") {
      derived = path_vs_one_step(table(in[0], "summary"), table(in[1], "summary"), vm["lambda1"].as<double>());
      is_table = true;
    }
    if (is_table && output == "-") throw InputError(cmd + ": writes a table file: give --output FILE");
    if (is_table) {
      // A derived table's file kind is its command's name (the stability grid's cases: "stability";
      // the path's increments, a row per network and interval for fn-stats: "summary").
      Header h = tool.header(cmd == "cases" ? std::string("stability") : cmd == "path-increments" ? std::string("summary") : cmd, vm);
      if (cmd == "cases") {  // thousands of paths: the count instead
        h.items.erase(std::remove_if(h.items.begin(), h.items.end(), [](const auto& kv) { return kv.first == "param.inputs"; }), h.items.end());
        h.add("cases", std::to_string(in.size()));
      }
      if (blocks.blocks.empty()) write_table(output, derived, h);
      else write_tables(output, blocks, h);
      return;
    }
    if (output == "-") {
      std::fputs(text.c_str(), stdout);
      if (std::fflush(stdout) != 0) throw InputError("standard output: write failed");
      return;
    }
    AtomicFile out(output);
    out.printf("%s", text.c_str());
    out.commit();
  });
}
