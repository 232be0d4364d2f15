// The model's parameters, each declared once: name, unit, default (the paper's value), the
// admissible range with its reason, a one-line doc and the source. The table feeds the tools'
// command lines (app/cli.hpp: program_options, range checks, --help), the defaults of Physical
// (units.hpp) and --config (data/model.txt, the study's parameters, checked against it by a
// test).
#pragma once
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace fibnet {

// An admissible interval for a parameter; a value outside it (or NaN) is refused. Made by name:
// Range::closed(0, 1) is [0, 1], Range::above(0, 1e3) is (0, 1e3], Range::below(0, 0.01) is
// [0, 0.01), Range::open(0, 1) is (0, 1); each with a reason, and .except(x) refuses x inside.
struct Range {
  static Range closed(double lo, double hi, std::string why = "") { return Range(lo, hi, false, false, std::move(why)); }
  static Range above(double lo, double hi, std::string why = "") { return Range(lo, hi, true, false, std::move(why)); }
  static Range below(double lo, double hi, std::string why = "") { return Range(lo, hi, false, true, std::move(why)); }
  static Range open(double lo, double hi, std::string why = "") { return Range(lo, hi, true, true, std::move(why)); }
  Range except_value(double x) const {
    Range r = *this;
    r.except = x;
    return r;
  }
  Range(double lo_, double hi_, bool lo_open_ = false, bool hi_open_ = false, std::string why_ = "", double except_ = NAN)
      : lo(lo_), hi(hi_), lo_open(lo_open_), hi_open(hi_open_), why(std::move(why_)), except(except_) {}
  double lo, hi;
  bool lo_open, hi_open;  // (lo, ...] or [..., hi)
  std::string why;        // appended to the message, if not empty
  double except;          // a value inside that is refused (lambda_1 = 1: no strain), or NaN
  bool contains(double x) const { return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi) && !(x == except); }
  std::string text() const;                 // "(0, 10]", "[0.1, 10] except 1"
  // The refusal of a value outside, one wording for the command line and a config file:
  // "must be in [0.1, 10] except 1, got 1 (why)".
  std::string refusal(const std::string& got) const;
};


// One of the table's units in SI, and SI in it (each factor written as a decimal, so that a
// conversion rounds as the literal would): Pa 1, nm 1e-9 m, um 1e-6 m, mg/mL 1 kg/m^3, g/mL 1e3
// kg/m^3, and 1 for the dimensionless ("-", "natural"). Throws std::out_of_range for another.
struct UnitFactors {
  double to_si, from_si;
};
const UnitFactors& unit_factors(const std::string& unit);

struct Parameter {
  const char* name;     // the option: "fibre-modulus"
  const char* unit;     // "Pa", "nm", "-"
  double value;         // the default: the paper's value
  Range range;          // admissible values, and why they end there
  const char* doc;      // "fibre modulus E_f"
  const char* source;   // "paper, Model Formulation: E_f = 6.5 MPa"
  // A value in the parameter's unit in SI, and back (the model computes in SI: units.hpp).
  double to_si(double x) const { return x * unit_factors(unit).to_si; }
  double from_si(double x) const { return x * unit_factors(unit).from_si; }
};

// The table (parameters.cpp). Throws std::out_of_range for a name it does not hold.
const std::vector<Parameter>& parameters();
const Parameter& parameter(const std::string& name);

// The table's defaults as a config file (config.hpp): "name = default  # unit; source" a line,
// every parameter but G, which is a group's (data/groups.txt). data/model.txt is this text, so
// that the study's values are the table's (test_cli fails on drift; fn-report model-config).
std::string config_text();
// The same with some values changed (make variant): each changed line gives its default in its
// comment. A name that is not a parameter, or G, throws std::out_of_range; the values are the
// caller's to check against each range.
std::string config_text(const std::map<std::string, double>& changed);

}  // namespace fibnet
