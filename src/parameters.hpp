// The model's parameters, each declared once: name, unit, default (the paper's value), the
// admissible range with its reason, a one-line doc and the source. The table feeds the tools'
// command lines (program_options), their range checks, --help, and --config: a file of
// "name = value" lines (data/model.txt, the study's parameters) that the command line overrides.
#pragma once
#include <string>
#include <vector>

#include "cli.hpp"
#include "units.hpp"

namespace fibnet {

struct Parameter {
  const char* name;     // the option: "fibre-modulus"
  const char* unit;     // "Pa", "nm", "-"
  double value;         // the default: the paper's value
  Range range;          // admissible values, and why they end there
  const char* doc;      // "fibre modulus E_f"
  const char* source;   // "paper, Model Formulation: E_f = 6.5 MPa"
};

// The table (parameters.cpp). Throws std::out_of_range for a name it does not hold.
const std::vector<Parameter>& parameters();
const Parameter& parameter(const std::string& name);

// Adds the named parameters to a tool's options, each with its default, range, unit and source.
void add_parameters(po::options_description& o, const std::vector<std::string>& names);

// --fibre-radius, --concentration, --collagen-density (and --fibre-modulus when with_modulus):
// the physical constants of doc/model.md 3, read into Physical in SI units.
void add_physical_options(po::options_description& o, bool with_modulus);
Physical physical_options(const po::variables_map& vm, bool with_modulus);

}  // namespace fibnet
