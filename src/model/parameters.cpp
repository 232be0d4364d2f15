#include "parameters.hpp"

#include <stdexcept>

#include "format.hpp"
#include "matrix_law.hpp"

namespace fibnet {

std::string Range::text() const {
  return (lo_open ? "(" : "[") + shortest(lo) + ", " + shortest(hi) + (hi_open ? ")" : "]") + (std::isnan(except) ? "" : " except " + shortest(except));
}

std::string Range::refusal(const std::string& got) const {
  return "must be in " + text() + ", got " + got + (why.empty() ? "" : " (" + why + ")");
}

const UnitFactors& unit_factors(const std::string& unit) {
  static const std::map<std::string, UnitFactors> si = {{"Pa", {1, 1}},         {"nm", {1e-9, 1e9}}, {"um", {1e-6, 1e6}}, {"mg/mL", {1, 1}},
                                                        {"g/mL", {1e3, 1e-3}}, {"-", {1, 1}},       {"natural", {1, 1}}};
  return si.at(unit);
}

const std::vector<Parameter>& parameters() {
  // Ranges: physically meaningful, and far enough from overflow that the stress unit E_f A / s^2
  // and the side s stay normal doubles.
  static const std::vector<Parameter> table = {
      {"fibre-modulus", "Pa", 6.5e6, Range::above(0, 1e15), "fibre modulus E_f", "paper, Model Formulation: E_f = 6.5 MPa"},
      {"fibre-radius", "nm", 35, Range::above(0, 1e4), "fibre radius r", "paper: fibre diameter 70 nm"},
      {"concentration", "mg/mL", 1.0, Range::above(0, 1e3), "collagen concentration c", "paper: collagen concentration 1.0 mg/mL"},
      {"collagen-density", "g/mL", 1.34, Range::above(0, 100), "collagen density rho", "paper: collagen density 1.34 g/mL"},
      {"side", "um", 0, Range::closed(0, 1e6), "the RVE's physical side s; 0: from the collagen volume fraction, s = sqrt(A L / phi)",
       "this project (doc/model.md 3; the paper: ~20 um, from the same relation)"},
      {"B", "-", 3.8, Range::closed(0, 200), "fibre nonlinearity B (Eq. 1)", "paper, Model Formulation: B = 3.8 (from ref. 55)"},
      {"compression", "-", 1, Range::closed(0, 1), "fibres' compressive stiffness c, a fraction of Eq. 1's (1: the same law in compression; 0: fibres that buckle, no force)",
       "paper: Eq. 1 in tension and compression; c < 1, this project's control (doc/model.md 4)"},
      {"lambda1", "-", 1.1, Range::closed(0.1, 10, "at most a tenfold compression or extension; 1, no strain, is refused: Poisson's ratio 0/0").except_value(1),
       "applied stretch lambda_1", "paper, Model Solution: 10% strain"},
      {"G", "Pa", 0, Range::closed(0, 1e10), "matrix shear modulus G (Eq. 3)", "paper: 0, 110, 720 Pa for NoAg, LoAg, HiAg (data/groups.txt)"},
      {"nu-m", "-", 0.1,
       Range::above(-1, kMaxNuM, "the law needs nu_m < 0.5; nearer 0.5 its volumetric stiffness hides equilibrium below rounding"),
       "matrix Poisson's ratio nu_m (Eq. 3)", "paper: nu_m = 0.1 for the three groups (ref. 45)"},
      {"tol", "natural", 1e-10, Range::above(0, 1e-2, "a looser tolerance would accept the starting guess"),
       "residual tolerance of the solve; never below the rounding floor", "this project (doc/model.md 6)"},
  };
  return table;
}

std::string config_text() { return config_text({}); }

std::string config_text(const std::map<std::string, double>& changed) {
  for (const auto& c : changed) {
    if (c.first == "G") throw std::out_of_range("G is each group's (a groups file), not the model's");
    parameter(c.first);  // throws for a name the table does not hold
  }
  std::string s =
      "# fibnet data: the model parameters of the study, read by fn-prestretch and fn-solve with\n"
      "# --config data/model.txt (\"name = value\"; the command line overrides a value). Generated from\n"
      "# the parameter table, src/model/parameters.cpp, by fn-report model-config: the study's values\n"
      "# are the table's defaults (test_cli checks it). G is each group's (data/groups.txt).\n";
  if (!changed.empty()) s += "# A variant (make variant): the values marked 'changed' are not the table's.\n";
  for (const auto& p : parameters()) {
    if (std::string(p.name) == "G") continue;
    const std::string unit = std::string(p.unit) == "-" ? "" : std::string(p.unit) + "; ";
    const auto c = changed.find(p.name);
    if (c == changed.end())
      s += strf("%-16s = %-7s # %s%s\n", p.name, shortest(p.value).c_str(), unit.c_str(), p.source);
    else
      s += strf("%-16s = %-7s # %schanged (the table's: %s; %s)\n", p.name, shortest(c->second).c_str(), unit.c_str(), shortest(p.value).c_str(), p.source);
  }
  return s;
}

const Parameter& parameter(const std::string& name) {
  for (const auto& p : parameters())
    if (name == p.name) return p;
  throw std::out_of_range("no parameter '" + name + "'");
}

}  // namespace fibnet
