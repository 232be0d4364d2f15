// The one syntax of the project's configuration files (data/model.txt, data/paper.txt,
// data/calibration.txt, data/sweep.txt; fn-solve and fn-prestretch --config): "name = value"
// lines, '#' to the end of a line a comment, blank lines ignored; a value may be a list of
// words. A name given twice is an error that names both lines, and so is a line without '=';
// every error names the file and line. One parser reads them all (this one): the tools' --config,
// the reports' values (values.hpp), and what the Makefile needs (fn-report make-data).
#pragma once
#include <string>
#include <vector>

#include "textio.hpp"

namespace fibnet {

struct ConfigEntry {
  std::string name, value;
  int line = 0;
};

struct Config {
  std::string source;
  std::vector<ConfigEntry> entries;  // in the file's order
  const ConfigEntry* find(const std::string& name) const;  // null if absent
  [[noreturn]] void fail(const ConfigEntry& e, const std::string& what) const;  // "file:line: what"
  double number(const ConfigEntry& e) const;  // the value as a finite decimal number, or fail
};

Config read_config(const std::string& path);
Config parse_config(const std::string& name, const std::string& text);  // the same, in memory

}  // namespace fibnet
