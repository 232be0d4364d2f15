// A run's name, its key: what the run is, as fields joined by '_', each a field's key and its
// value ("s1_d120_p2.5_G0_nu0.1_t1e-6": network 1 at density 120 and prestretch 2.5, G = 0 Pa,
// nu_m = 0.1, solved to tol 1e-6). The fields are declared once, here (run_fields): make names a
// run and the files it makes by its key, fn-solve reads what the run is from it (--run), and the
// reports read a run's parameters back from its name by the same table (doc/pipeline.md, "Runs").
// The short keys are those of the names the committed figures' data carry.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace fibnet {

struct RunField {
  std::string key;      // "t"
  std::string option;   // the tool option the field's value sets ("tol"); empty for one that sets none
  std::string meaning;  // for --help and errors
  std::vector<std::string> values;  // the values it may take (bc: "per"; cont: none, ""); empty: any
};
const std::vector<RunField>& run_fields();
// The table as text, a line per field ("  t<value>   --tol   the Newton tolerance"): --help.
std::string run_fields_help();

class RunKey {
 public:
  // The fields of NAME, each the longest key of the table that begins it with a value after it
  // (a flag's exactly); InputError "run 'NAME': ..." for a field that is no key's, an empty
  // value, or a key given twice.
  explicit RunKey(const std::string& name);
  const std::string& name() const { return name_; }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  // The value of the field KEY, or empty if the name has none.
  std::optional<std::string> value(const std::string& key) const;
  // The value as a finite number, or InputError naming the run and the field.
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
  std::string name_;
  std::vector<Field> fields_;
};

}  // namespace fibnet
