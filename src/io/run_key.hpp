// A run's name, its key: what the run is, as fields joined by '_', each a field's key and its
// value ("s1_d120_p2.5_G0_nu0.1_t1e-6": network 1 at density 120 and prestretch 2.5, G = 0 Pa,
// nu_m = 0.1, solved to tol 1e-6). The fields are declared once, here (run_fields): make names a
// run and the files it makes by its key, the tools read what the run is from it (--run), and the
// reports read a run's parameters back from its name by the same table (doc/tools.md, "Files are
// named by the parameters that made them"). The short keys are those of the names the committed
// figures' data carry.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace fibnet {

struct RunField {
  std::string key;      // "t"
  std::string tool;     // the tool whose option it sets ("fn-solve"); empty for one that sets none
  std::string option;   // that option ("tol")
  std::string meaning;  // for --help and errors
  std::vector<std::string> values;  // the values it may take (bc: "per"; cont: none, ""); empty: any
};
const std::vector<RunField>& run_fields();
// The table as text, a line per field ("  t<value>   --tol   the Newton tolerance"): --help.
std::string run_fields_help();

class RunKey {
 public:
  // The fields of NAME, each the key of the table that begins it (no key begins another) and
  // its value (a flag's exactly); InputError "run 'NAME': ..." for a field that is no key's, an
  // empty value, or a key given twice.
  // WHERE, if given, begins every error of this name (its file, and line: "runs.tsv:4: run ...").
  explicit RunKey(const std::string& name, const std::string& where = "");
  const std::string& name() const { return name_; }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  // The value of the field KEY (a flag's: "" for cont), or nullopt if the name has none.
  std::optional<std::string> value(const std::string& key) const;
  // The value as a finite decimal number (parse_decimal), or InputError naming the run and the field.
  std::optional<double> number(const std::string& key) const;
  // The name without the field KEY ("s1_B30_L2_G100" without G: "s1_B30_L2"); the name itself
  // if it has none.
  std::string without(const std::string& key) const;

  struct Field {
    const RunField* field;
    std::string value;
  };
  const std::vector<Field>& fields() const { return fields_; }  // in the name's order

 private:
  const Field* find(const std::string& key) const;
  [[noreturn]] void fail(const std::string& what) const;
  std::string name_, where_;
  std::vector<Field> fields_;
};

// RunKey(name, where): the name read from the file (and line) WHERE.
inline RunKey run_key(const std::string& where, const std::string& name) { return RunKey(name, where); }

}  // namespace fibnet
