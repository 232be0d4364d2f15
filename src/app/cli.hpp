// The shape every tool shares: Boost.Program_options command line, --help and --version, the
// exit codes (0 success, 2 bad usage or input, 1 numerical failure or differences found, 3 an
// output the system refused: error.hpp) and one-line errors.
#pragma once
#include <boost/program_options.hpp>
#include <functional>
#include <optional>
#include <string>

#include "parameters.hpp"
#include "run_key.hpp"
#include "textio.hpp"
#include "units.hpp"

namespace fibnet {

namespace po = boost::program_options;

// An input or output file of a run, with the option that names it.
struct RunFile {
  std::string option, path;
};

class Tool {
 public:
  Tool(std::string name, std::string synopsis, std::string description);
  po::options_description options{"Options"};
  po::positional_options_description positional;
  std::vector<std::string> examples;  // command lines that --help shows, each as run from the repository

  // Parses, then runs body; maps exceptions to exit codes with one line on stderr.
  int main(int argc, char** argv, const std::function<void(const po::variables_map&)>& body);

  // A header naming this tool with every option that was given or defaulted, the build and the
  // libraries (provenance.hpp), and the SHA-256 of every input given to check_files.
  Header header(const std::string& kind, const po::variables_map& vm) const;
  const std::string& name() const { return name_; }

  // check_run_files (below), remembering the inputs for header().
  void check_files(const std::vector<RunFile>& inputs, const std::vector<RunFile>& outputs);

  // Adds --config FILE: model parameters (parameters.hpp) from "name = value" lines, '#'
  // comments; the command line overrides the file, and a parameter this tool does not take is
  // skipped (one file serves every tool). Each error names the file and line.
  void enable_config();
  // Adds --run NAME: a run's name (run_key.hpp), whose fields of this tool set the options they
  // name (another tool's skipped), and `derived` the options this tool reads from the name as a
  // whole (fn-generate: --periodic P where the name has bcper); the header records the options,
  // not the name.
  using RunOptions = std::function<std::vector<std::pair<std::string, std::string>>(const RunKey&)>;
  void enable_run(RunOptions derived = {});

 private:
  void read_config(const std::string& path, po::variables_map& vm) const;
  void store_run_key(const std::string& name, po::variables_map& vm) const;
  std::string nearest_option(const std::string& given) const;
  std::string name_, synopsis_, description_;
  bool config_ = false, run_ = false;
  RunOptions derived_;
  std::string config_path_;
  std::vector<std::pair<std::string, std::vector<std::string>>> inputs_;  // by option
  mutable std::vector<std::pair<std::string, std::string>> hashes_;      // computed once
};

// The model's parameter `name` given as `text` at `where` ("data/model.txt:7", "--set B=5"):
// a parameter of the table (parameters.hpp) and a number in its range, or InputError
// "where: what is wrong". A config file's lines and make variant's --set are read by it.
double checked_parameter(const std::string& where, const std::string& name, const std::string& text);

// "Eigen 3.4.0, Qhull 2020.2..., GSL 2.7.1, Boost 1.74, CHOLMOD 3.0.14, nettle 3.8": the versions
// the tools were compiled against, each from the layer that uses the library.
std::string library_versions();

// Checks for options: throw InputError("--name: ...") unless the condition holds.
void require(bool ok, const std::string& option, const std::string& what);

// Option values checked where they are declared: po::notify runs the check, and a value out
// of range is "--name: must be in [lo, hi], got x" (exit 2), naming the flag that was given.
// Each value lands in a field of the tool's own arguments, named where the option is declared
// (Boost's store-to, filled by po::notify once the command line and --config are stored): a tool
// reads its fields, typed, and never a value by its option's name (deal.II's step-44: declared
// once, read back typed). An option with no default that may be absent lands in a std::optional.
po::typed_value<double>* real(const std::string& name, const Range& r, double* to);
po::typed_value<double>* real(const std::string& name, const Range& r, std::optional<double>* to);
po::typed_value<double>* real(const std::string& name, double default_value, const Range& r, double* to);
po::typed_value<int>* integer(const std::string& name, int default_value, int lo, int hi, int* to);
// A value of any other type, into an optional (absent: empty).
template <class T>
po::typed_value<T>* optional_value(std::optional<T>* to) {
  return po::value<T>()->notifier([to](const T& x) { *to = x; });
}

// Adds the named parameters to a tool's options, each with its default, range, unit and source,
// and its value landing in the field given with its name.
void add_parameters(po::options_description& o, const std::vector<std::pair<std::string, double*>>& fields);

// --fibre-radius, --concentration, --collagen-density, --side (and --fibre-modulus when
// with_modulus): the physical constants of doc/model.md 3, in the table's units; physical() is
// them in SI units.
struct PhysicalArgs {
  double fibre_radius = 0, concentration = 0, collagen_density = 0, side = 0, fibre_modulus = 0;
  bool with_modulus = false;
  Physical physical() const;
};
void add_physical_options(po::options_description& o, PhysicalArgs& into, bool with_modulus);

// A run label (fn-solve --label): 1 to 64 characters from [A-Za-z0-9._+-], so that it is one
// token in every file the pipeline writes. "-" means no label.
po::typed_value<std::string>* label_option(const std::string& name, const std::string& default_value, std::string* to);
bool valid_label(const std::string& s);

// The files of one run, checked before anything is read or written: an output that names an
// input or another output (the same file after resolving links, '.' and '..'; hard links by
// identity) is refused, and so is an output that exists and is not a regular file (a
// directory, a device, a FIFO, a socket), whose directory does not exist or cannot be written,
// or whose temporary (AtomicFile::temporary) is a longer name than the directory allows.
// Throws InputError naming the option (exit 2).
void check_run_files(const std::vector<RunFile>& inputs, const std::vector<RunFile>& outputs);

// The same input given twice (by another path, a link, or a copy: the same bytes) would count
// twice in what a summary or a report makes of its inputs. By their hashes (sha256_input: of the
// bytes parsed where they were read, else of the file); throws InputError naming both.
void refuse_repeated_inputs(const std::string& option, const std::vector<std::string>& paths);

// Text to standard output, every write, the flush and the close checked (a long text to
// /dev/full fails at a write, not at the flush); throws InputError if any fails.
void write_standard_output(const std::string& text);

}  // namespace fibnet
