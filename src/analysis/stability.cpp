#include "stability.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include "markdown.hpp"
#include "run_key.hpp"
#include "solution.hpp"

#include "error.hpp"

namespace fibnet {


std::string stability_markdown(const Table& c) {
  std::map<std::string, int> status;
  std::map<std::string, int> undetermined;  // by lambda_1 and G
  std::vector<size_t> others;
  int most_iterations = 0;
  double slowest = -1;
  size_t slow = 0;
  for (size_t r = 0; r < c.rows.size(); ++r) {
    const std::string& s = c.at(r, "status");
    ++status[s];
    if (s == "undetermined") ++undetermined["lambda_1 = " + c.at(r, "lambda1") + " and G = " + c.at(r, "G_Pa") + " Pa"];
    else if (s != "converged") others.push_back(r);
    else {
      most_iterations = std::max(most_iterations, static_cast<int>(c.number(r, "iterations")));
      if (c.number(r, "time_solve_s") > slowest) slowest = c.number(r, "time_solve_s"), slow = r;
    }
  }
  std::string out = std::to_string(c.rows.size()) + " cases: ";
  for (const auto& [k, n] : status) out += std::to_string(n) + " " + k + "; ";
  out += strf("most iterations %d; slowest %.3f s.\n\n", most_iterations, slowest);
  for (const auto& [k, n] : undetermined) out += strf("Undetermined: %d cases at %s (every network and B).\n\n", n, k.c_str());
  if (slowest >= 0) others.push_back(slow);
  Markdown md;
  md.header = {"network", "B", "λ1", "G [Pa]", "ν_m", "status", "iterations", "load steps", "halvings", "residual", "time [s]", "λ_min", "reason"};
  for (size_t r : others) {
    std::vector<std::string> row;
    for (const char* k : {"network", "B", "lambda1", "G_Pa", "nu_m", "status", "iterations", "load_steps", "halvings", "residual", "time_solve_s", "lambda_min"})
      row.push_back(c.at(r, k));
    row.push_back(decode_token(c.at(r, "reason")));
    md.rows.push_back(row);
  }
  return out + md.str();
}


// ---- stability cases ---------------------------------------------------------------------------
Table cases_table(const std::vector<std::string>& files) {
  Table t;
  t.columns = {"network", "B", "lambda1", "G_Pa", "nu_m", "status", "iterations", "load_steps", "halvings", "residual", "time_solve_s", "lambda_min",
               "poisson", "sigma_tot_11_Pa", "reason"};
  for (const auto& path : files) {
    // The case's record is its solve's outcome (fn-solve --outcome), a converged one's with its
    // headline numbers.
    const Solution o = read_solution(path, "outcome");
    std::map<std::string, std::string> v(o.fields.begin(), o.fields.end());
    if (!v.count("status")) throw InputError(path + ": an outcome without a status");
    // The case's parameters are the fields of its name (run_key.hpp): s1_d120_p2.5_B3.8_L1.1_G0_nu0.1.case
    std::string stem = path.substr(path.find_last_of('/') + 1);
    const RunKey key = run_key(path, stem.substr(0, stem.rfind('.')));
    auto field = [&](const std::string& k) { return key.value(k).value_or("-"); };
    auto get = [](const std::map<std::string, std::string>& m, const std::string& k) {
      auto it = m.find(k);
      return it == m.end() || it->second.empty() ? std::string("-") : it->second;
    };
    t.rows.push_back({"s" + field("s"), field("B"), field("L"), field("G"), field("nu"), get(v, "status"), get(v, "iterations"),
                      get(v, "load_steps"), get(v, "halvings"), get(v, "residual"), get(v, "time_solve_s"), get(v, "lambda_min"),
                      get(v, "poisson"), get(v, "sigma_tot_11_Pa"), encode_token(decode_token(get(v, "reason")))});
  }
  return t;
}


// ---- make stability: the collapsed cases with weak matrices --------------------------------------
Table collapse_table(const Table& runs, const Table& refused) {
  std::map<std::string, std::map<double, double>> lat;        // case -> G -> smaller lateral stretch
  std::map<std::string, std::map<double, std::string>> why;   // case -> G -> fn-solve's status
  std::vector<std::string> order;
  std::set<double> all_G;
  auto case_of = [&](const Table& t, size_t r) {
    const RunKey run = run_key(t.source + ":" + std::to_string(t.row_line.empty() ? 0 : t.row_line[r]), decode_token(t.at(r, "run")));
    if (!run.has("G")) throw InputError(t.source + ": run '" + run.name() + "' is not named <case>_G<G>");
    const std::string name = run.without("G");
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    all_G.insert(t.number(r, "G_Pa"));
    return name;
  };
  for (size_t r = 0; r < runs.rows.size(); ++r)
    lat[case_of(runs, r)][runs.number(r, "G_Pa")] = std::min(runs.number(r, "lambda2"), runs.number(r, "lambda3"));
  for (size_t r = 0; r < refused.rows.size(); ++r) why[case_of(refused, r)][refused.number(r, "G_Pa")] = refused.at(r, "status");
  std::sort(order.begin(), order.end());  // by case, refused or not
  const std::vector<double> Gs(all_G.rbegin(), all_G.rend());  // largest first
  Table t;
  t.columns = {"case"};
  for (double G : Gs) t.columns.push_back("lat_G" + strf("%g", G));
  t.columns.insert(t.columns.end(), {"exponent", "refused"});
  for (const auto& name : order) {
    const auto& m = lat[name];
    std::vector<std::string> row{name};
    std::string refusals;
    for (double G : Gs) {
      row.push_back(m.count(G) ? strf("%.4g", m.at(G)) : "-");
      if (why[name].count(G)) refusals += (refusals.empty() ? "" : ",") + strf("G%g:", G) + why[name].at(G);
      else if (!m.count(G)) throw InputError(runs.source + ": case " + name + " has no run at G = " + strf("%g", G) + ", solved or refused");
    }
    // lambda_lat ~ G^k between the largest and the smallest G, where both were solved
    const bool ends = Gs.size() > 1 && Gs.back() > 0 && m.count(Gs.front()) && m.count(Gs.back());
    const double a = ends ? m.at(Gs.front()) : 0, b = ends ? m.at(Gs.back()) : 0;
    row.push_back(ends && a > 0 && b > 0 ? strf("%.3f", std::log(a / b) / std::log(Gs.front() / Gs.back())) : "-");
    row.push_back(refusals.empty() ? "none" : refusals);
    t.rows.push_back(row);
  }
  return t;
}

Table collapse_table(const std::vector<std::string>& files) {
  Table runs, refused;
  runs.source = refused.source = files.empty() ? "collapse" : files.front();
  runs.columns = {"run", "G_Pa", "lambda2", "lambda3"};
  refused.columns = {"run", "G_Pa", "status"};
  for (const auto& path : files) {
    LineReader first(path);
    std::string line;
    first.raw(line);
    const bool solved = line == "# fibnet solution 1";
    const Solution s = read_solution(path, solved ? "solution" : "outcome");
    auto field = [&](const std::string& k) -> const std::string& {
      for (const auto& kv : s.fields)
        if (kv.first == k) return kv.second;
      throw InputError(path + ": no field '" + k + "'");
    };
    const std::string run = std::filesystem::path(path).stem().string();
    const std::optional<std::string> G = run_key(path, run).value("G");
    if (!G) throw InputError(path + ": not named <case>_G<G>");
    if (solved) runs.rows.push_back({encode_token(run), *G, field("lambda2"), field("lambda3")});
    else refused.rows.push_back({encode_token(run), *G, field("status")});
  }
  return collapse_table(runs, refused);
}

}  // namespace fibnet
