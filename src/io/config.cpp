#include "config.hpp"

#include <map>

#include "error.hpp"

namespace fibnet {

namespace {
std::string trim(const std::string& x) {
  const size_t a = x.find_first_not_of(" \t"), b = x.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : x.substr(a, b - a + 1);
}

Config config_from(LineReader& in) {
  Config c;
  c.source = in.path();
  std::map<std::string, int> given;  // name -> its line
  std::string line;
  while (in.raw(line)) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) in.fail("expected 'name = value'");
    const std::string name = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (name.empty() || name.find_first_of(" \t") != std::string::npos) in.fail("expected 'name = value', one word before '='");
    if (value.empty()) in.fail("'" + name + "' has no value");
    if (const auto [it, first] = given.emplace(name, in.line_number()); !first)
      in.fail("'" + name + "' given twice (first on line " + std::to_string(it->second) + ")");
    c.entries.push_back({name, value, in.line_number()});
  }
  return c;
}
}  // namespace

const ConfigEntry* Config::find(const std::string& name) const {
  for (const auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

void Config::fail(const ConfigEntry& e, const std::string& what) const {
  throw InputError(source + ":" + std::to_string(e.line) + ": " + message_text(what));
}

double Config::number(const ConfigEntry& e) const {
  double x;
  if (const std::string why = parse_decimal(e.value, x); !why.empty()) fail(e, e.name + " " + why + ": '" + e.value + "'");
  return x;
}

Config read_config(const std::string& path) {
  LineReader in(path);
  return config_from(in);
}

Config parse_config(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return config_from(in);
}

}  // namespace fibnet
