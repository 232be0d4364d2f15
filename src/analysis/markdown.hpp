// Markdown for people: the README's tables and the reports' (fn-report), rendered from rows.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"

namespace fibnet {

// "m ± h", each with the printf format f.
std::string pm(double m, double h, const char* f);

// The parameter table (parameters.hpp): name, unit, default, range and why it ends there, source.
std::string parameters_markdown();

// A Markdown table.
struct Markdown {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string str() const;
};

std::string table_markdown(const Tables& t);  // any table file, every block as it is

}  // namespace fibnet
