#include "bootstrap.hpp"

#include <gsl/gsl_rng.h>
#include <algorithm>
#include <map>
#include <memory>

#include "format.hpp"
#include "textio.hpp"
#include "stats.hpp"

namespace fibnet {

// A summary table's numeric columns (those that are numbers in every row), and its rows by network.
struct Resampler::Runs {
  const Table* t = nullptr;
  std::map<std::string, std::vector<double>> column;
  std::map<std::string, std::vector<size_t>> rows_of;  // network -> rows
  explicit Runs(const Table& table) : t(&table) {
    for (const auto& c : table.columns) {
      std::vector<double> v;
      bool all = true;
      for (size_t r = 0; r < table.rows.size() && all; ++r) {
        double x;
        all = parse_decimal(table.rows[r][static_cast<size_t>(table.column(c))], x).empty();
        v.push_back(x);
      }
      if (all) column.emplace(c, std::move(v));
    }
    if (table.has("network"))
      for (size_t r = 0; r < table.rows.size(); ++r) rows_of[table.at(r, "network")].push_back(r);
  }
  // The rows of the networks of pick in turn (a network drawn twice, twice).
  std::vector<size_t> rows(const std::vector<std::string>& pick) const {
    std::vector<size_t> out;
    for (const auto& n : pick)
      if (const auto it = rows_of.find(n); it != rows_of.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    return out;
  }
  const std::vector<double>* values(const std::string& c) const {
    const auto it = column.find(c);
    return it == column.end() ? nullptr : &it->second;
  }
};

namespace {

std::string number(double x, bool defined = true) { return defined ? fmt(x) : "-"; }

// A describe row's fields from the statistics of x (stats.hpp; fn-stats --group-by).
void describe_into(const Table& d, std::vector<std::string>& row, const Describe& s) {
  for (size_t c = 0; c < d.columns.size(); ++c) {
    const std::string& col = d.columns[c];
    if (col == "n") row[c] = std::to_string(s.n);
    else if (col == "mean") row[c] = number(s.mean);
    else if (col == "sd") row[c] = number(s.sd, s.spread_defined());
    else if (col == "ci95_half") row[c] = number(s.ci_half, s.spread_defined());
    else if (col == "ci95_low") row[c] = number(s.mean - s.ci_half, s.spread_defined());
    else if (col == "ci95_high") row[c] = number(s.mean + s.ci_half, s.spread_defined());
  }
}

}  // namespace

std::vector<std::string> networks_of(const Evidence& e) {
  std::vector<std::string> n;
  if (!e.groups || !e.groups->has("network")) return n;
  for (size_t r = 0; r < e.groups->rows.size(); ++r)
    if (std::find(n.begin(), n.end(), e.groups->at(r, "network")) == n.end()) n.push_back(e.groups->at(r, "network"));
  return n;
}

std::vector<std::vector<std::string>> draws(const std::vector<std::string>& networks, const Resampling& r) {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), r.seed);
  std::vector<std::vector<std::string>> out(static_cast<size_t>(r.draws));
  for (auto& d : out)
    for (size_t k = 0; k < networks.size(); ++k) d.push_back(networks[gsl_rng_uniform_int(rng.get(), networks.size())]);
  return out;
}

Resampler::Resampler(const Evidence& e) : e_(e) {
  if (e.groups) groups_ = std::make_shared<Runs>(*e.groups);
  if (e.sweep_runs) sweep_ = std::make_shared<Runs>(*e.sweep_runs);
}

Evidence Resampler::draw(const std::vector<std::string>& pick) const {
  Evidence r = e_;
  if (groups_) {
    const std::vector<size_t> rows = groups_->rows(pick);
    Table g = *e_.groups;
    g.rows.clear();
    for (size_t k : rows) g.rows.push_back(e_.groups->rows[k]);
    r.groups = g;
    if (e_.group_stats)
      for (auto& b : r.group_stats->blocks) {
        if (b.name != "describe") continue;
        for (auto& row : b.rows) {
          const std::vector<double>* v = groups_->values(row[static_cast<size_t>(b.column("variable"))]);
          if (!v) continue;
          const std::string& group = row[static_cast<size_t>(b.column("group"))];
          std::vector<double> x;
          for (size_t k : rows)
            if (e_.groups->at(k, "label") == group) x.push_back((*v)[k]);
          describe_into(b, row, describe(x));
        }
      }
  }
  if (sweep_) {
    const std::vector<size_t> rows = sweep_->rows(pick);
    const std::vector<double>*G = sweep_->values("G_Pa"), *nu = sweep_->values("nu_m");
    if (e_.sweep_grid && G && nu) {
      std::map<std::pair<double, double>, std::vector<size_t>> cell;
      for (size_t k : rows) cell[{(*G)[k], (*nu)[k]}].push_back(k);
      Table& g = *r.sweep_grid;
      for (size_t row = 0; row < g.rows.size(); ++row) {
        const auto it = cell.find({e_.sweep_grid->number(row, "G_Pa"), e_.sweep_grid->number(row, "nu_m")});
        if (it == cell.end()) continue;
        for (size_t c = 0; c < g.columns.size(); ++c) {
          const std::string& col = g.columns[c];
          if (col == "n") g.rows[row][c] = std::to_string(it->second.size());
          // (the means only: the claims read no cell's spread, which is kept as it was)
          if (col.rfind("mean_", 0) != 0) continue;
          const std::vector<double>* v = sweep_->values(col.substr(5));
          if (!v) continue;
          double sum = 0;
          for (size_t k : it->second) sum += (*v)[k];
          g.rows[row][c] = number(sum / static_cast<double>(it->second.size()));
        }
      }
    }
    if (e_.sweep_stats)
      for (auto& b : r.sweep_stats->blocks) {
        if (b.name != "pearson") continue;
        for (auto& row : b.rows) {
          const std::vector<double>*xv = sweep_->values(row[static_cast<size_t>(b.column("x"))]), *yv = sweep_->values(row[static_cast<size_t>(b.column("y"))]);
          if (!xv || !yv) continue;
          std::vector<double> x, y;
          for (size_t k : rows) x.push_back((*xv)[k]), y.push_back((*yv)[k]);
          const Correlation c = pearson(x, y);
          row[static_cast<size_t>(b.column("r"))] = number(c.r, c.defined);
          if (b.has("p")) row[static_cast<size_t>(b.column("p"))] = number(c.p, c.defined);
          row[static_cast<size_t>(b.column("n"))] = std::to_string(x.size());
        }
      }
  }
  return r;
}

}  // namespace fibnet
