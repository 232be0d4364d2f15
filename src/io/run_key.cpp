#include "run_key.hpp"

#include <algorithm>

#include "error.hpp"
#include "textio.hpp"

namespace fibnet {

const std::vector<RunField>& run_fields() {
  // The network's fields (fn-generate, fn-prestretch), the matrix's (the group: G, nu_m), the
  // model's overrides of data/model.txt, the solver's settings and the studies' starts.
  static const std::vector<RunField> fields = {
      {"s", "fn-generate", "seed", "the network's seed", {}},
      {"d", "fn-generate", "density", "seed points per unit volume", {}},
      {"C", "fn-generate", "tessellation", "the tessellation, if not Voronoi's (Cdelaunay)", {}},
      {"p", "fn-prestretch", "stretch", "the prestretch (and with bcper fn-generate's --periodic)", {}},
      {"bc", "", "", "the periodic RVE of the same seeds (bcper)", {"per"}},
      {"T", "fn-prestretch", "translate-seed", "the periodic cell translated", {}},
      {"N", "fn-prestretch", "renumber-seed", "the periodic cell renumbered", {}},
      {"G", "fn-solve", "G", "the matrix's shear modulus, Pa", {}},
      {"nu", "fn-solve", "nu-m", "the matrix's Poisson's ratio", {}},
      {"E", "fn-solve", "fibre-modulus", "the fibres' Young's modulus, Pa", {}},
      {"B", "fn-solve", "B", "the fibres' nonlinearity", {}},
      {"L", "fn-solve", "lambda1", "the stretch", {}},
      {"R", "fn-solve", "fibre-radius", "the fibre radius, nm", {}},
      {"S", "fn-solve", "side", "the RVE's side, um", {}},
      {"t", "fn-solve", "tol", "the Newton tolerance", {}},
      {"k", "fn-solve", "load-steps", "the initial load steps", {}},
      {"a", "fn-solve", "perturb", "the start perturbed by this amplitude", {}},
      {"r", "fn-solve", "perturb-seed", "the perturbation's seed", {}},
      {"cont", "", "", "a step of the continuation in G (make minima)", {""}},
  };
  return fields;
}

std::string run_fields_help() {
  std::string s;
  for (const auto& f : run_fields()) {
    const std::string field = f.key + (f.values.empty() ? "<value>" : f.values[0]);
    const std::string option = f.option.empty() ? "" : f.tool + " --" + f.option;
    s += "  " + field + std::string(field.size() < 14 ? 14 - field.size() : 1, ' ') + option +
         std::string(option.size() < 30 ? 30 - option.size() : 1, ' ') + f.meaning + "\n";
  }
  return s;
}

void RunKey::fail(const std::string& what) const {
  throw InputError((where_.empty() ? "" : where_ + ": ") + "run '" + name_ + "': " + what);
}

RunKey::RunKey(const std::string& name, const std::string& where) : name_(name), where_(where) {
  if (name.empty()) fail("an empty name");
  for (size_t a = 0, b; a <= name.size(); a = b + 1) {
    b = std::min(name.find('_', a), name.size());
    const std::string token = name.substr(a, b - a);
    const RunField* best = nullptr;
    for (const auto& f : run_fields()) {
      if (token.compare(0, f.key.size(), f.key) != 0) continue;
      const std::string v = token.substr(f.key.size());
      if (f.values.empty() ? !v.empty() : std::find(f.values.begin(), f.values.end(), v) != f.values.end()) best = &f;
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
  double x = 0;
  if (const std::string why = parse_decimal(f->value, x); !why.empty()) fail("the field " + key + " ('" + f->value + "') " + why);
  return x;
}

std::string RunKey::without(const std::string& key) const {
  std::string s;
  for (const auto& f : fields_)
    if (f.field->key != key) s += (s.empty() ? "" : "_") + f.field->key + f.value;
  return s;
}

}  // namespace fibnet
