#include "run_key.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "error.hpp"

namespace fibnet {

const std::vector<RunField>& run_fields() {
  // The network's fields (fn-generate, fn-prestretch), the matrix's (the group: G, nu_m), the
  // model's overrides of data/model.txt, the solver's settings and the studies' starts.
  static const std::vector<RunField> fields = {
      {"s", "seed", "the network's seed", {}},
      {"d", "density", "seed points per unit volume", {}},
      {"p", "stretch", "the prestretch", {}},
      {"bc", "", "the periodic RVE of the same seeds (bcper)", {"per"}},
      {"C", "tessellation", "the tessellation, if not Voronoi's (Cdelaunay)", {}},
      {"T", "translate-seed", "the periodic cell translated", {}},
      {"N", "renumber-seed", "the periodic cell renumbered", {}},
      {"G", "G", "the matrix's shear modulus, Pa", {}},
      {"nu", "nu-m", "the matrix's Poisson's ratio", {}},
      {"E", "fibre-modulus", "the fibres' Young's modulus, Pa", {}},
      {"B", "B", "the fibres' nonlinearity", {}},
      {"L", "lambda1", "the stretch", {}},
      {"R", "fibre-radius", "the fibre radius, nm", {}},
      {"S", "side", "the RVE's side, um", {}},
      {"t", "tol", "the Newton tolerance", {}},
      {"k", "load-steps", "the initial load steps", {}},
      {"a", "perturb", "the start perturbed by this amplitude", {}},
      {"r", "perturb-seed", "the perturbation's seed", {}},
      {"cont", "", "a step of the continuation in G (make minima)", {""}},
  };
  return fields;
}

std::string run_fields_help() {
  std::string s;
  for (const auto& f : run_fields()) {
    const std::string field = f.key + (f.values.empty() ? "<value>" : f.values[0]);
    const std::string option = f.option.empty() ? "" : "--" + f.option;
    s += "  " + field + std::string(field.size() < 14 ? 14 - field.size() : 1, ' ') + option +
         std::string(option.size() < 17 ? 17 - option.size() : 1, ' ') + f.meaning + "\n";
  }
  return s;
}

RunKey::RunKey(const std::string& name) : name_(name) {
  auto fail = [&](const std::string& what) -> void { throw InputError("run '" + name + "': " + what); };
  if (name.empty()) fail("an empty name");
  for (size_t a = 0, b; a <= name.size(); a = b + 1) {
    b = std::min(name.find('_', a), name.size());
    const std::string token = name.substr(a, b - a);
    const RunField* best = nullptr;
    for (const auto& f : run_fields()) {
      if (token.compare(0, f.key.size(), f.key) != 0 || (best && best->key.size() >= f.key.size())) continue;
      const std::string v = token.substr(f.key.size());
      const bool allowed = f.values.empty() ? !v.empty() : std::find(f.values.begin(), f.values.end(), v) != f.values.end();
      if (allowed) best = &f;
    }
    if (!best) fail("'" + token + "' is no field of a run (fn-solve --help lists them)");
    if (find(best->key)) fail("the field " + best->key + " given twice");
    fields_.push_back({best, token.substr(best->key.size())});
  }
}

const RunKey::Field* RunKey::find(const std::string& key) const {
  for (const auto& f : fields_)
    if (f.field->key == key) return &f;
  return nullptr;
}

std::optional<std::string> RunKey::value(const std::string& key) const {
  const Field* f = find(key);
  return f ? std::optional<std::string>(f->value) : std::nullopt;
}

std::optional<double> RunKey::number(const std::string& key) const {
  const Field* f = find(key);
  if (!f) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(f->value.c_str(), &end);
  if (f->value.empty() || *end != '\0' || !std::isfinite(x))
    throw InputError("run '" + name_ + "': the field " + key + " ('" + f->value + "') is not a number");
  return x;
}

std::string RunKey::without(const std::string& key) const {
  std::string s;
  for (const auto& f : fields_)
    if (f.field->key != key) s += (s.empty() ? "" : "_") + f.field->key + f.value;
  return s;
}

}  // namespace fibnet
