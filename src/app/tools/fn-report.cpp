// fn-report: the pipeline's tables -> the README's tables and the paper-vs-reproduction
// comparison, every column found by name (src/analysis/). One command per report, each a row of
// the registry below: its name, its inputs, what it makes, the data files it reads, and the small
// function that makes it.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "bootstrap.hpp"
#include "boundaries.hpp"
#include "calibration.hpp"
#include "claims.hpp"
#include "cli.hpp"
#include "config.hpp"
#include "error.hpp"
#include "markdown.hpp"
#include "minima.hpp"
#include "network_io.hpp"
#include "paper_tables.hpp"
#include "solution.hpp"
#include "performance.hpp"
#include "rve_size.hpp"
#include "sensitivity.hpp"
#include "stability.hpp"
#include "strain_path.hpp"
#include "values.hpp"
#include "verify.hpp"

using namespace fibnet;

namespace {

// What a command is given: its inputs, the options, and readers of the files it names.
// The tool's options (main declares each with its field). The files and texts a command reads by
// its option's name (Command::reads) are `named`, each empty where not given.
struct Args {
  std::string command, output, form;
  std::vector<std::string> inputs, set;
  double lambda1 = 0, rtol = 0, atol = 0;
  int draws = 0;
  std::optional<std::string> list, fields, block, skip, kind;
  std::map<std::string, std::optional<std::string>> named;
};

struct Run {
  const std::vector<std::string>& in;
  const Args& a;
  bool given(const char* option) const { return a.named.at(option).has_value(); }
  std::string path(const char* option) const { return a.named.at(option).value(); }
  Table table(size_t i, const char* kind = "stats") const { return read_table(in[i], kind); }
  Tables tables(size_t i, const char* kind = "stats") const { return read_tables(in[i], kind); }
  Values paper() const { return read_values(path("paper")); }
  std::map<double, std::string> group_names() const {
    std::map<double, std::string> m;
    for (const auto& g : read_groups(path("groups"))) m[g.G] = g.name;
    return m;
  }
  std::map<std::string, double> group_G() const {
    std::map<std::string, double> m;
    for (const auto& g : read_groups(path("groups"))) m[g.name] = g.G;
    return m;
  }
};

// What a command makes: text (Markdown or plain), or a table file of the given kind.
struct Made {
  std::string text;
  std::optional<Tables> tables;
  std::string kind;
  std::vector<std::pair<std::string, std::string>> more;  // further outputs: (option, text)
};
Made text(std::string s) { return {std::move(s), std::nullopt, "", {}}; }
Made table(const std::string& kind, Table t) { return {"", Tables{"", {}, {std::move(t)}}, kind, {}}; }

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

Made sensitivity(const Run& r) {
  std::string s;
  for (size_t i = 0; i < r.in.size(); ++i) {
    const Table g = r.table(i);
    // fn-stats --grid G_Pa,PARAM: the scanned parameter is the grid's other key.
    if (g.columns.size() < 2 || g.columns[0] != "G_Pa") throw InputError(r.in[i] + ": not a grid over G_Pa and a parameter");
    s += g.columns[1] == "E_f_Pa" ? "**G\\* = G s^2 / (E_f A)**, scanned by E_f\n\n" +
                                        gamma_scan_markdown(r.paper(), read_readings(r.path("readings")).front(), g) + "\n"
                                  : scan_markdown(r.paper(), r.group_G(), g.columns[1], g);
  }
  return text(s);
}


// The claims judged on the evidence of inputs first .. first + 4 ('-': absent), with the groups
// of the option `groups` names.
std::vector<Claim> claims_of(const Run& r, size_t first, const char* groups = "groups") {
  Evidence e;
  if (r.in[first] != "-") e.groups = r.table(first, "summary");
  if (r.in[first + 1] != "-") e.group_stats = r.tables(first + 1);
  if (r.in[first + 2] != "-") e.sweep_grid = r.table(first + 2);
  if (r.in[first + 3] != "-") e.sweep_stats = r.tables(first + 3);
  if (r.in[first + 4] != "-") e.sweep_runs = r.table(first + 4, "summary");
  e.design = read_groups(r.path(groups));
  Resampling rs;
  rs.draws = r.a.draws;
  return compare(r.paper(), e, &rs);
}

// make variant's model: the parameter table's defaults, or --base's values (each checked against
// the table), with --set's KEY=VALUE on top; a value equal to the table's is not a change.
Made model_config(const Run& r) {
  std::map<std::string, double> changed;
  auto take = [&](const std::string& name, double x) {
    if (x == parameter(name).value) changed.erase(name);
    else changed[name] = x;
  };
  if (r.given("base")) {
    const Config base = read_config(r.path("base"));
    for (const auto& e : base.entries) take(e.name, checked_parameter(base.source + ":" + std::to_string(e.line), e.name, e.value));
  }
  for (const auto& kv : r.a.set) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw InputError("--set " + message_text(kv) + ": not KEY=VALUE");
    const std::string name = kv.substr(0, eq);
    if (name == "G") throw InputError("--set " + message_text(kv) + ": G is each group's (give a groups file: make variant GROUPS_FILE=...)");
    take(name, checked_parameter("--set " + message_text(kv), name, kv.substr(eq + 1)));
  }
  return text(config_text(changed));
}

// make variant: this study (inputs 0-4) against a variant of it (5-9), named by --names.
Made variant(const Run& r) {
  std::string names = r.path("names");
  const size_t comma = names.find(',');
  if (comma == std::string::npos) throw InputError("--names: two names, comma-separated, got '" + message_text(names) + "'");
  const Settings settings{names.substr(0, comma), names.substr(comma + 1), ""};
  std::string s = "### The paper's claims\n\n" + boundary_claims_markdown(claims_of(r, 0), claims_of(r, 5, "variant-groups"), settings);
  if (r.in[1] != "-" && r.in[6] != "-") s += "\n### The groups\n\n" + boundaries_markdown(r.tables(1), r.tables(6), settings);
  return text(s);
}

// Each network's header: where it came from and its orientation tensor (fn-prestretch).
Made alignment(const Run& r) {
  std::vector<NetworkRecord> nets;
  for (const auto& path : r.in) {
    const NetworkFile f = read_network(path);
    auto number = [&](const char* key) {
      const std::string v = f.meta_or(key, "");
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') throw InputError(path + ": no number '# " + key + " = ...' in its header (not an RVE network of fn-prestretch)");
      return x;
    };
    nets.push_back({number("seed_density"), number("prestretch"), f.net.periodic, number("fibre_count"), number("omega_11"), number("omega_22"), number("omega_33")});
  }
  return text(alignment_markdown(nets));
}

Made timing(const Run& r) {
  if (r.in.size() > 2) throw InputError("timing: expected SUMMARY [BASELINE_SUMMARY], got " + std::to_string(r.in.size()) + " inputs");
  const Table ours = r.table(0, "summary");
  const std::optional<Table> base = r.in.size() > 1 ? std::optional<Table>(r.table(1, "summary")) : std::nullopt;
  return text(timing_text(ours, base ? &*base : nullptr));
}

std::string reference(const Run& r, const char* command) {
  if (!r.given("reference")) throw InputError(std::string(command) + ": --reference SETTING is required");
  return r.path("reference");
}

// make verify: the differences, one a line, and exit 1 (a numerical failure) if there are any.
Made differences(std::vector<std::string> d, const Run& r) {
  std::string s;
  for (const auto& line : d) s += line + "\n";
  if (!d.empty()) {
    std::fputs(s.c_str(), stderr);
    throw DifferenceError(std::to_string(d.size()) + " difference(s) between " + r.in[1] + " and " + r.in[0]);
  }
  return text(s);
}

// What a script reads from a file, through the file's own reader (so that no script knows a
// format): a solution's fields or a configuration file's values, one a line, as the file writes
// them; a table's columns, a row a line, tab-separated (every block's rows, in order).
// make minima: the solved starts' summary, the groups' statistics, and the outcomes (fn-solve
// --outcome) of the starts that found no minimum, each a row (run: its file's stem, status).
Made minima(const Run& r) {
  if (r.in.size() < 2) throw InputError("minima: expected MINIMA_SUMMARY GROUP_STATS [OUTCOME...], got " + std::to_string(r.in.size()) + " input(s)");
  Table refused;
  refused.source = r.in.size() > 2 ? r.in[2] : "minima";
  refused.columns = {"run", "status"};
  for (size_t i = 2; i < r.in.size(); ++i) {
    const Solution s = read_solution(r.in[i], "outcome");
    const auto st = std::find_if(s.fields.begin(), s.fields.end(), [](const auto& kv) { return kv.first == "status"; });
    if (st == s.fields.end()) throw InputError(r.in[i] + ": an outcome without a status");
    if (st->second == "converged") throw InputError(r.in[i] + ": a converged start's outcome: give its solution in the summary");
    refused.rows.push_back({encode_token(std::filesystem::path(r.in[i]).stem().string()), st->second});
  }
  return text(minima_markdown(r.table(0, "summary"), r.tables(1), refused));
}

// --fields NAME,...: the names, each one non-empty.
std::vector<std::string> field_names(const std::string& given, const char* option = "fields") {
  std::vector<std::string> names;
  for (std::string rest = given, name; !rest.empty();) {
    const size_t comma = rest.find(',');
    name = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    if (name.empty()) throw InputError(std::string("--") + option + " '" + message_text(given) + "': an empty name");
    names.push_back(name);
  }
  return names;
}

std::string join_words(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}

Made fields(const Run& r) {
  if (!r.a.fields) throw InputError("fields: --fields NAME,... is required");
  const std::vector<std::string> names = field_names(*r.a.fields);
  const std::string& path = r.in[0];
  const std::string kind = file_kind(path);
  std::string s;
  if (kind == "points" || kind == "state")
    throw InputError(path + ": a " + kind + " file: fields reads solutions, outcomes, networks, configuration files and tables");
  const bool tabular = kind != "network" && kind != "solution" && kind != "outcome" && kind != "?" && kind.rfind("data:", 0) != 0;
  if (r.a.block && !tabular) throw InputError(path + ": --block names a table's block; this is a " + (kind == "?" ? std::string("'key value'") : kind.rfind("data:", 0) == 0 ? std::string("data") : kind) + " file");
  if (kind == "network") {
    // A network's nodes (id x y z face) or its fibres (id a b, and s1 s2 s3 if periodic), a row a
    // line, as its reader has them: the names all of one kind.
    const Network net = read_network(path).net;
    const std::vector<std::string> node_columns = {"id", "x", "y", "z", "face"};
    const std::vector<std::string> fibre_columns = net.periodic ? std::vector<std::string>{"id", "a", "b", "s1", "s2", "s3"}
                                                                : std::vector<std::string>{"id", "a", "b"};
    auto all_in = [&](const std::vector<std::string>& cols) {
      return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return std::find(cols.begin(), cols.end(), n) != cols.end(); });
    };
    const bool nodes = all_in(node_columns), fibres = all_in(fibre_columns);  // (id alone is both: refused)
    if (nodes == fibres)
      throw InputError(path + ": --fields " + message_text(*r.a.fields) + ": name the nodes' columns (" + join_words(node_columns) +
                       ") or the fibres' (" + join_words(fibre_columns) + "), of one kind");
    const int rows = nodes ? net.nodes() : net.size();
    for (int i = 0; i < rows; ++i)
      for (size_t k = 0; k < names.size(); ++k) {
        const std::string& n = names[k];
        std::string v;
        if (n == "id") v = std::to_string(i);
        else if (nodes) v = n == "face" ? std::to_string(net.face[i]) : fmt(net.X[i][n[0] - 'x']);
        else v = n == "a" ? std::to_string(net.fibres[i].a) : n == "b" ? std::to_string(net.fibres[i].b) : std::to_string(net.shift[i][n[1] - '1']);
        s += v + (k + 1 < names.size() ? "\t" : "\n");
      }
    return text(s);
  }
  if (kind == "solution" || kind == "outcome") {
    const Solution sol = read_solution(path, kind);
    for (const auto& name : names) {
      const auto it = std::find_if(sol.fields.begin(), sol.fields.end(), [&](const auto& kv) { return kv.first == name; });
      if (it == sol.fields.end()) throw InputError(path + ": no field '" + message_text(name) + "'");
      s += it->second + "\n";
    }
  } else if (const auto d = kind.rfind("data:", 0) == 0 ? read_data_table(path) : std::nullopt) {  // data/seeds.txt, groups.txt ...
    std::vector<size_t> at;
    for (const auto& name : names) {
      const auto c = std::find(d->columns.begin(), d->columns.end(), name);
      if (c == d->columns.end()) throw InputError(path + ": no column '" + message_text(name) + "' (its columns: " + join_words(d->columns) + ")");
      at.push_back(static_cast<size_t>(c - d->columns.begin()));
    }
    for (const auto& row : d->rows)
      for (size_t i = 0; i < at.size(); ++i) s += row[at[i]] + (i + 1 < at.size() ? "\t" : "\n");
  } else if (kind == "?" || kind.rfind("data:", 0) == 0) {  // a configuration file (config.hpp): data/*.txt, a --config
    const Config c = read_config(path);
    for (const auto& name : names) {
      const ConfigEntry* e = c.find(name);
      if (!e) throw InputError(path + ": no value '" + message_text(name) + "'");
      s += e->value + "\n";
    }
  } else {
    const std::string block = r.a.block.value_or("");
    bool found = block.empty();
    for (const Table& t : read_tables(path, kind).blocks) {
      if (!block.empty() && t.name != block) continue;
      found = true;
      std::vector<int> at;
      for (const auto& name : names) at.push_back(t.column(name));
      for (const auto& row : t.rows)
        for (size_t i = 0; i < at.size(); ++i) s += row[at[i]] + (i + 1 < at.size() ? "\t" : "\n");
    }
    if (!found) throw InputError(path + ": no block '" + message_text(block) + "'");
  }
  return text(s);
}

// A file's "key value" fields by name, in order: a solution's or an outcome's (their reader), or
// a file of such lines (key-numbers).
std::vector<std::pair<std::string, std::string>> key_values(const std::string& path) {
  const std::string kind = file_kind(path);
  if (kind == "solution" || kind == "outcome") return read_solution(path, kind).fields;
  if (kind != "?") throw InputError(path + ": a " + kind + " file: diff-fields compares solutions, outcomes and 'key value' files");
  LineReader in(path);
  std::vector<std::pair<std::string, std::string>> kv;
  std::vector<std::string> t;
  while (in.next(t)) {
    if (t.size() != 2) in.fail("expected 'key value', found " + std::to_string(t.size()) + " tokens");
    kv.emplace_back(t[0], t[1]);
  }
  return kv;
}

// A table file of --kind from plain rows: a value per --fields name on each line (blank lines and
// '#' comments skipped), one token each. For what only a script measures (make bench's peak
// memory from /usr/bin/time), so that the table's header is the tool's, as every table's is.
Made tabulate(const Run& r) {
  if (!r.a.fields) throw InputError("tabulate: --fields NAME,... is required");
  if (!r.a.kind) throw InputError("tabulate: --kind KIND is required");
  const std::string& kind = *r.a.kind;
  const bool word = !kind.empty() && std::islower(static_cast<unsigned char>(kind[0])) &&
                    std::all_of(kind.begin(), kind.end(), [](unsigned char c) { return std::islower(c) || std::isdigit(c) || c == '-'; });
  if (!word) throw InputError("--kind '" + message_text(kind) + "': a lower-case word (a-z, 0-9, -)");
  Table t;
  t.columns = field_names(*r.a.fields);
  LineReader in(r.in[0]);
  for (std::vector<std::string> row; in.next(row);) {
    if (row.size() != t.columns.size())
      in.fail(std::to_string(row.size()) + " values, expected " + std::to_string(t.columns.size()) + " (--fields " + message_text(*r.a.fields) + ")");
    t.rows.push_back(row);
  }
  return table(kind, std::move(t));
}

// Two files' numeric fields within |b - a| <= rtol |a| + atol: the --fields named (in both), or
// every field of either (a field in one only is a difference); text fields equal as text.
Made diff_fields(const Run& r) {
  const auto a = key_values(r.in[0]), b = key_values(r.in[1]);
  const double rtol = r.a.rtol, atol = r.a.atol;
  std::map<std::string, std::string> va(a.begin(), a.end()), vb(b.begin(), b.end());
  std::vector<std::string> names;
  if (r.a.fields) names = field_names(*r.a.fields);
  else {
    for (const auto& [k, v] : a) names.push_back(k);
    for (const auto& [k, v] : b)
      if (!va.count(k)) names.push_back(k);
  }
  // --skip NAME,...: fields left out, a name ending in '*' every field it begins.
  std::vector<std::string> skip;
  if (r.a.skip) skip = field_names(*r.a.skip, "skip");
  auto skipped = [&](const std::string& k) {
    for (const auto& p : skip)
      if (p.back() == '*' ? k.compare(0, p.size() - 1, p, 0, p.size() - 1) == 0 : k == p) return true;
    return false;
  };
  std::vector<std::string> d;
  for (const auto& k : names) {
    if (skipped(k)) continue;
    if (!va.count(k) || !vb.count(k)) {
      d.push_back(k + ": only in " + (va.count(k) ? r.in[0] : vb.count(k) ? r.in[1] : "neither"));
      continue;
    }
    char *ea = nullptr, *eb = nullptr;
    const double x = std::strtod(va[k].c_str(), &ea), y = std::strtod(vb[k].c_str(), &eb);
    const bool numbers = *ea == '\0' && *eb == '\0' && !va[k].empty() && !vb[k].empty();
    if (numbers ? !(std::abs(y - x) <= rtol * std::abs(x) + atol) : va[k] != vb[k])
      d.push_back(k + ": " + va[k] + " in " + r.in[0] + ", " + vb[k] + " in " + r.in[1]);
  }
  return differences(d, r);
}

struct Command {
  const char* name;
  const char* inputs;  // for --help and the arity check: the inputs, in order ("..." many)
  const char* what;
  std::vector<const char*> reads;  // the data files it reads (options): an output never overwrites one
  std::function<Made(const Run&)> make;
};

// The commands, one entry each: a table rather than code, so it is as long as the list of
// reports, and --help, the arity check and the dispatch all read it.
const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"parameters", "", "the model's parameters: unit, default, range and why it ends there, source (Markdown)", {},
       [](const Run&) { return text(parameters_markdown()); }},
      {"model-config", "", "the parameter table's defaults as a config file (data/model.txt is this); --base FILE's values and --set KEY=VALUE... on top (make variant)",
       {"base"}, model_config},
      {"variant", "GROUPS_SUMMARY GROUP_STATS SWEEP_GRID SWEEP_STATS SWEEP_SUMMARY VARIANT_GROUPS_SUMMARY VARIANT_GROUP_STATS VARIANT_SWEEP_GRID VARIANT_SWEEP_STATS VARIANT_SWEEP_SUMMARY",
       "make variant: the paper's claims judged on this study and on a variant ('-': a table it does not have), and the groups side by side (Markdown; --names, --paper, --groups, --variant-groups)",
       {"paper", "groups", "variant-groups"}, variant},
      {"groups", "GROUP_STATS", "per group: mean ± 95% CI of each variable (Markdown)", {}, [](const Run& r) { return text(groups_markdown(r.tables(0))); }},
      {"pressure", "GROUP_STATS", "per group: the matrix's pressure and lateral stresses, the network's lateral stress (Markdown)", {},
       [](const Run& r) { return text(pressure_markdown(r.tables(0))); }},
      {"kinematics", "GROUP_STATS", "per group: the fibre stretch against the affine motion's, the non-affinity, the orientation before and after (Markdown)", {},
       [](const Run& r) { return text(kinematics_markdown(r.tables(0))); }},
      {"tests", "GROUP_STATS", "the ANOVA and the post hoc t-tests (Markdown)", {}, [](const Run& r) { return text(tests_markdown(r.tables(0))); }},
      {"sweep", "SWEEP_GRID", "the (G, nu_m) grid: mean ± SD over the networks (Markdown)", {}, [](const Run& r) { return text(sweep_markdown(r.table(0))); }},
      {"compare", "GROUPS_SUMMARY GROUP_STATS SWEEP_GRID SWEEP_STATS SWEEP_SUMMARY",
       "the paper's claims against ours, each verdict again over --draws resamples of the networks (Markdown; --paper); a '-' input is absent",
       {"paper", "groups"},
       [](const Run& r) {
         const std::string& form = r.a.form;
         require(form == "full" || form == "brief" || form == "headline", "form", "must be full, brief or headline, got '" + form + "'");
         // (the resampled verdicts computed once for every form asked for)
         const auto claims = claims_of(r, 0);
         auto of = [&](const std::string& f) {
           return f == "brief" ? claims_brief_markdown(claims) : f == "headline" ? claims_headline(claims) : claims_markdown(claims);
         };
         Made m = text(of(form));
         for (const char* f : {"brief", "headline"})
           if (r.given(f)) m.more.push_back({f, of(f)});
         return m;
       }},
      {"compare-boundaries",
       "GROUPS_SUMMARY GROUP_STATS SWEEP_GRID SWEEP_STATS SWEEP_SUMMARY PERIODIC_GROUPS_SUMMARY PERIODIC_GROUP_STATS PERIODIC_SWEEP_GRID PERIODIC_SWEEP_STATS "
       "PERIODIC_SWEEP_SUMMARY",
       "the paper's claims judged under the affine boundary and under periodic boundaries, side by side (Markdown; --paper, --groups)", {"paper", "groups"},
       [](const Run& r) { return text(boundary_claims_markdown(claims_of(r, 0), claims_of(r, 5))); }},
      {"boundaries", "GROUP_STATS PERIODIC_GROUP_STATS", "per group and variable: the affine boundary against periodic boundaries (Markdown)", {},
       [](const Run& r) { return text(boundaries_markdown(r.tables(0), r.tables(1))); }},
      {"alignment", "NETWORK...", "the orientation of clipped against periodic RVE networks at each seed density and prestretch (Markdown)", {}, alignment},
      {"boundary-answer", "SIZE_GRID SIZE_FITS PERIODIC_SIZE_GRID PERIODIC_SIZE_FITS",
       "make rve-size under both boundaries: per group, what the two series say (Markdown; --groups)", {"groups"},
       [](const Run& r) { return text(boundary_answer_markdown(r.table(0), r.tables(1, "size-fit"), r.table(2), r.tables(3, "size-fit"), r.group_names())); }},
      {"key-numbers", "GROUP_STATS SWEEP_GRID SWEEP_STATS", "the numbers make test compares ('key value' lines)", {},
       [](const Run& r) { return text(key_numbers(r.tables(0), r.table(1), r.tables(2))); }},
      {"calibration", "CALIBRATION_GRID", "the calibration's verdict (text; --recorded)", {"recorded"},
       [](const Run& r) { return text(calibration_verdict(r.table(0), read_values(r.path("recorded")), r.in[0])); }},
      {"sensitivity", "GRID...", "the one-at-a-time scans against the paper: a grid over E_f_Pa is the G* scan (Markdown; --paper, --groups, --readings)",
       {"paper", "groups", "readings"}, sensitivity},
      {"readings", "READINGS_GRID", "the readings of the paper, a row each (Markdown; --paper, --readings)", {"paper", "readings"},
       [](const Run& r) { return text(readings_markdown(r.paper(), read_readings(r.path("readings")), r.table(0))); }},
      {"strain-measures", "PRESTRETCH_GRID", "the calibration under each strain measure of Poisson's ratio (Markdown; --paper, --groups)", {"paper", "groups"},
       [](const Run& r) { return text(strain_measures_markdown(r.paper(), r.group_G(), r.table(0))); }},
      {"path", "PATH_GRID", "the strain path: a row per group and step (Markdown; --groups)", {"groups"},
       [](const Run& r) { return text(path_markdown(r.table(0), r.group_names())); }},
      {"path-increments", "PATH_SUMMARY", "the strain path: tangent stiffness and incremental Poisson's ratio per network and interval (table)", {},
       [](const Run& r) { return table("summary", path_increments(r.table(0, "summary"))); }},
      {"increments", "INCREMENTS_GRID", "the strain path's increments: a row per group and interval (Markdown; --groups)", {"groups"},
       [](const Run& r) { return text(increments_markdown(r.table(0), r.group_names())); }},
      {"path-vs-one-step", "PATH_SUMMARY GROUPS_SUMMARY", "the strain path's end against the one-step solves (table; --lambda1)", {},
       [](const Run& r) { return table("path-vs-one-step", path_vs_one_step(r.table(0, "summary"), r.table(1, "summary"), r.a.lambda1)); }},
      {"minima", "MINIMA_SUMMARY GROUP_STATS [OUTCOME...]", "the NoAg minima per network and their spread; the outcomes of the starts that found none (Markdown)", {},
       minima},
      {"size", "SIZE_GRID", "the RVE-size study (Markdown; --groups)", {"groups"}, [](const Run& r) { return text(size_markdown(r.table(0), r.group_names())); }},
      {"size-fit", "SIZE_GRID", "make rve-size: the trend in the fibre count fitted per group and variable, and the calibrated size against it (table; --groups, --recorded)",
       {"groups", "recorded"},
       [](const Run& r) {
         return Made{"", size_fit_tables(r.table(0), r.group_names(), read_values(r.path("recorded")).get("seed_density")), "size-fit", {}};
       }},
      {"size-trend", "SIZE_FITS", "make rve-size: the fits, a row per group and variable (Markdown)", {},
       [](const Run& r) { return text(size_fit_markdown(r.tables(0, "size-fit"))); }},
      {"size-calibration", "CALIBRATION_GRID", "make rve-size: per size, the prestretch that gives the target NoAg Poisson's ratio (Markdown; --groups, --recorded)",
       {"groups", "recorded"},
       [](const Run& r) {
         return text(size_calibration_markdown(r.table(0), r.group_names(), read_values(r.path("recorded")).get("calibration.poisson_target")));
       }},
      {"stability", "CASES_TABLE", "the stability grid: counts, and every case that did not converge (Markdown)", {},
       [](const Run& r) { return text(stability_markdown(r.table(0, "stability"))); }},
      {"cases", "CASE...", "the stability grid's case records as one table (table)", {}, [](const Run& r) { return table("stability", cases_table(r.in)); }},
      {"collapse", "[RUN...]",
       "make stability: the collapsed cases solved with weak matrices, lambda_lat ~ G^k; each RUN a solution or the outcome of a solve fn-solve refused, named <case>_G<G> (table)",
       {}, [](const Run& r) { return table("collapse", collapse_table(r.in)); }},
      {"accuracy", "SUMMARY", "errors per solver setting against the runs at --reference (table)", {},
       [](const Run& r) { return table("accuracy", accuracy_table(r.table(0, "summary"), reference(r, "accuracy"))); }},
      {"work-precision", "SUMMARY...", "make bench: each summary one repetition; errors against --reference and the median time with its spread (table)", {},
       [](const Run& r) {
         std::vector<Table> reps;
         for (size_t i = 0; i < r.in.size(); ++i) reps.push_back(r.table(i, "summary"));
         return table("work-precision", work_precision_table(reps, reference(r, "work-precision")));
       }},
      {"timing", "SUMMARY...", "make bench: per group the median, smallest, largest time, iterations, time shares; a second summary (the baseline): the ratio (text)",
       {}, timing},
      {"tabulate", "ROWS", "a table file of --kind with the --fields columns, from plain rows (a value per name each line): a script's measurements as a table (table)", {},
       tabulate},
      {"scaling", "SCALING_TABLE", "make bench: the power law time ~ fibres^b fitted per group (text)", {},
       [](const Run& r) { return text(scaling_fits(r.table(0, "scaling"))); }},
      {"table", "TABLE", "any table file, every block as it is (Markdown)", {},
       [](const Run& r) { return text(table_markdown(read_tables(r.in[0], file_kind(r.in[0])))); }},
      {"text", "FILE", "a text file as a code block (Markdown)", {},
       [](const Run& r) {
         std::string s = "```\n";
         for (const auto& line : lines_of(r.in[0]))
           if (line.rfind("# fibnet ", 0) != 0) s += line + "\n";
         return text(s + "```\n");
       }},
      {"fields", "FILE", "what a script reads (--fields NAME,...): a solution's fields or a configuration file's values, one a line; a table's or a data table's columns (data/groups.txt), or a network's node or fibre columns, a row a line, tab-separated (text)",
       {}, fields},
      {"mask", "FILE", "the file with run times and tool versions masked, for comparing two runs (text)", {},
       [](const Run& r) { return text(masked(r.in[0])); }},
      {"make-data", "CALIBRATION SEEDS GROUPS SWEEP PAPER READINGS", "the data files as the Makefile's definitions (':=' lines)", {},
       [](const Run& r) { return text(make_definitions({r.in[0], r.in[1], r.in[2], r.in[3], r.in[4], r.in[5]})); }},
      {"diff-data", "COMMITTED MADE", "make verify: two tables as numbers, within --rtol; the differences (text), exit 1 if any", {},
       [](const Run& r) {
         const std::string kind = file_kind(r.in[0]);  // (the committed file's: both must be one)
         return differences(diff_tables(read_tables(r.in[0], kind), read_tables(r.in[1], kind), r.a.rtol), r);
       }},
      {"diff-fields", "A B",
       "two files' fields (solutions, outcomes, 'key value' files: key-numbers), each number within --rtol x |A| + --atol, the --fields named or every one; the differences (text), exit 1 if any",
       {}, diff_fields},
      {"diff-table", "COMMITTED MADE",
       "make verify: two Markdown tables, each number within a unit of its last digit, the --exact columns as text; the differences (text), exit 1 if any", {},
       [](const Run& r) {
         std::string exact = r.path("exact");
         std::replace(exact.begin(), exact.end(), ',', ' ');
         return differences(diff_markdown(r.in[1] + " against " + r.in[0], read_text(r.in[0]), read_text(r.in[1]), split(exact)), r);
       }},
  };
  return all;
}

const Command& find_command(const std::string& name) {
  for (const auto& c : commands())
    if (name == c.name) return c;
  throw InputError("unknown command '" + name + "' (see --help)");
}

// How many inputs a command takes, from its synopsis: "" none, "A B" two, "A..." one or more,
// "[A...]" any number (SIZE_MAX both).
size_t arity(const Command& c) {
  const std::string s = c.inputs;
  if (s.find("...") != std::string::npos) return SIZE_MAX;
  return s.empty() ? 0 : static_cast<size_t>(std::count(s.begin(), s.end(), ' ') + 1);
}

std::string help_text() {
  std::string s =
      "Renders the pipeline's tables for people (Markdown for the README), derives the tables that\n"
      "are computed from other tables, and judges the paper's claims (data/paper.txt: each claim's\n"
      "value and threshold). Every column is found by its name. Commands:\n";
  for (const auto& c : commands()) s += strf("  %-17s %s\n  %-17s   %s\n", c.name, c.inputs, "", c.what);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  Tool tool("fn-report", "COMMAND INPUT... --output FILE [options]", help_text());
  Args a;
  auto& named_options = a.named;
  // A file or text option, by name: empty unless given, or its default.
  auto named = [&named_options](const char* option, const char* default_value = nullptr) {
    std::optional<std::string>* to = &named_options[option];
    po::typed_value<std::string>* v = optional_value(to);
    return default_value ? v->default_value(default_value) : v;
  };
  tool.options.add_options()
      ("command", po::value(&a.command)->required(), "what to make (above)")
      ("inputs", po::value(&a.inputs)->default_value({}, ""), "input files")
      ("output,o", po::value(&a.output)->required(), "output file ('-': standard output)")
      ("list", optional_value(&a.list), "a file naming further inputs, separated by white space (more than a command line holds)")
      ("paper", named("paper", "data/paper.txt"), "the paper's values and the claims' thresholds")
      ("groups", named("groups", "data/groups.txt"), "the simulation groups (name G_Pa nu_m)")
      ("recorded", named("recorded", "data/calibration.txt"), "the recorded calibration")
      ("readings", named("readings", "data/readings.txt"), "the readings of the paper (the first: this project's)")
      ("reference", named("reference"), "accuracy: the setting the others are compared with")
      ("lambda1", real("lambda1", 1.1, Range::above(0, 10), &a.lambda1), "path-vs-one-step: the strain path's last lambda_1")
      ("rtol", real("rtol", 1e-6, Range::closed(0, 1), &a.rtol), "diff-data, diff-fields: the relative tolerance")
      ("atol", real("atol", 0, Range::closed(0, 1e300), &a.atol), "diff-fields: the absolute tolerance")
      ("draws", integer("draws", Resampling{}.draws, 0, 100000, &a.draws), "compare: resamples of the networks each verdict is judged on again (0: none)")
      ("form", po::value(&a.form)->default_value("full"), "compare: full (every note), brief (short cells) or headline (the count and the differences)")
      ("brief", named("brief"), "compare: the brief form as well, into this file")
      ("headline", named("headline"), "compare: the headline as well, into this file")
      ("exact", named("exact", ""), "diff-table: comma-separated columns compared as text")
      ("fields", optional_value(&a.fields), "fields, diff-fields, tabulate: the comma-separated names to read (tabulate: to write)")
      ("kind", optional_value(&a.kind), "tabulate: the table's kind, its first line's '# fibnet KIND'")
      ("block", optional_value(&a.block), "fields: the table's block to read (its '# block NAME' line), not every block")
      ("skip", optional_value(&a.skip), "diff-fields: the comma-separated names left out (NAME* : every name that begins NAME)")
      ("base", named("base"), "model-config: a model file whose values start from")
      ("set", po::value(&a.set)->multitoken(), "model-config: KEY=VALUE ... on top (each a parameter in its range)")
      ("names", named("names", "this study,the variant"), "variant: the two settings' names, comma-separated")
      ("variant-groups", named("variant-groups", "data/groups.txt"), "variant: the variant's groups");
  tool.positional.add("command", 1).add("inputs", -1);
  tool.examples = {"fn-report table stats.txt --output -", "fn-report model-config --set B=5 --output my-model.txt"};
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    const std::string& cmd = a.command;
    const Command& c = find_command(cmd);
    std::vector<std::string> in = a.inputs;
    if (a.list) {
      LineReader list(*a.list);
      std::vector<std::string> t;
      while (list.next(t)) in.insert(in.end(), t.begin(), t.end());
    }
    const size_t n = arity(c);
    if (n == SIZE_MAX ? in.empty() && c.inputs[0] != '[' : in.size() != n)
      throw InputError(cmd + ": expected " + (n ? c.inputs : "no input") + ", got " + std::to_string(in.size()) + " input(s)");
    const std::string& output = a.output;
    std::vector<RunFile> inputs;
    for (const auto& p : in)
      if (p != "-") inputs.push_back({"inputs", p});
    if (a.list) inputs.push_back({"list", *a.list});
    for (const char* opt : c.reads)
      if (const auto& v = a.named.at(opt)) inputs.push_back({opt, *v});  // an output never overwrites one
    std::vector<RunFile> outputs;
    if (output != "-") outputs.push_back({"output", output});
    for (const char* extra : {"brief", "headline"})
      if (const auto& v = a.named.at(extra)) {
        if (cmd != "compare") throw InputError(std::string("--") + extra + ": an output of compare only");
        outputs.push_back({extra, *v});
      }
    tool.check_files(inputs, outputs);

    if (arity(c) == SIZE_MAX) refuse_repeated_inputs("inputs", in);
    const Made made = c.make(Run{in, a});
    if (made.tables) {
      if (output == "-") throw InputError(cmd + ": writes a table file: give --output FILE");
      Header h = tool.header(made.kind, vm);
      if (cmd == "cases") {  // thousands of paths: the count instead
        h.items.erase(std::remove_if(h.items.begin(), h.items.end(), [](const auto& kv) { return kv.first == "param.inputs"; }), h.items.end());
        h.add("cases", std::to_string(in.size()));
      }
      if (made.tables->blocks.size() == 1 && made.tables->blocks[0].name.empty()) write_table(output, made.tables->blocks[0], h);
      else write_tables(output, *made.tables, h);
      return;
    }
    // Every output written under its temporary name first, then each renamed.
    std::vector<std::unique_ptr<AtomicFile>> files;
    for (const auto& [option, text] : made.more) {
      files.push_back(std::make_unique<AtomicFile>(*a.named.at(option)));
      files.back()->printf("%s", text.c_str());
    }
    if (output != "-") {
      files.push_back(std::make_unique<AtomicFile>(output));
      files.back()->printf("%s", made.text.c_str());
    }
    for (auto& f : files) f->commit();
    if (output == "-") write_standard_output(made.text);
  });
}
