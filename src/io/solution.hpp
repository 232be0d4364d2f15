// The solution file: one solved RVE (README, "File formats: solution").
//
//   # fibnet solution 1
//   # tool = fn-solve 1.0.0
//   # param.<option> = <value>     ...every option of the run
//   # columns = key value
//   <key> <value>                  ...one line per field, in a fixed order
//   # end
// Values are numbers (%.17g), 0/1 flags, or single tokens (the network's path, the label).
// Fields whose name starts with "time_" are wall-clock measurements: the only content that
// differs between two runs of the same input.
#pragma once
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "textio.hpp"

namespace fibnet {

struct Solution {
  std::vector<std::pair<std::string, std::string>> fields;
  // The fields added as numbers whose value is not finite, by name. A text field (a path, a
  // label) is not a number, whatever it reads as ("infarct.net", "nano"): only the type says.
  std::vector<std::string> non_finite;
  void add(const std::string& key, const std::string& value) { fields.emplace_back(key, value); }
  void add(const std::string& key, double value) {
    if (!std::isfinite(value)) non_finite.push_back(key);
    fields.emplace_back(key, fmt(value));
  }
};

void write_solution(const std::string& path, const Solution& s, const Header& header);
// kind: the same format under another first line, "# fibnet <kind> 1": an outcome (fn-solve
// --outcome), a stability case (make stability).
Solution read_solution(const std::string& path, const std::string& kind = "solution");
Solution parse_solution(const std::string& name, const std::string& text, const std::string& kind = "solution");  // the same, in memory

}  // namespace fibnet
