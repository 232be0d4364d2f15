#include "cli.hpp"
#include "config.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <climits>
#include <unistd.h>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <gsl/gsl_version.h>

#include "error.hpp"
#include "factorisation.hpp"  // cholmod_version
#include "parameters.hpp"
#include "provenance.hpp"
#include "run_key.hpp"
#include "voronoi.hpp"  // qhull_version

namespace fibnet {

Tool::Tool(std::string name, std::string synopsis, std::string description)
    : name_(std::move(name)), synopsis_(std::move(synopsis)), description_(std::move(description)) {
  options.add_options()("help,h", "print this help and exit")("version", "print the version and exit");
}

int Tool::main(int argc, char** argv, const std::function<void(const po::variables_map&)>& body) {
  try {
    po::variables_map vm;
    try {
      // No guessing: an option is its whole name (Boost's default takes --point for --points).
      const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
      po::store(po::command_line_parser(argc, argv).options(options).positional(positional).style(style).run(), vm);
      // The text asked for, or exit 1 if it could not be written (as coreutils do: > /dev/full).
      auto printed = [&] {
        std::cout.flush();
        if (std::cout) return 0;
        std::cerr << name_ << ": standard output: write error\n";
        return 1;
      };
      if (vm.count("help")) {
        std::cout << "Usage: " << name_ << " " << synopsis_ << "\n\n" << description_ << "\n\n" << options << "\n";
        if (!examples.empty()) {
          std::cout << (examples.size() == 1 ? "Example:\n" : "Examples:\n");
          for (const auto& e : examples) std::cout << "  " << e << "\n";
          std::cout << "\n";
        }
        std::cout << "Exit status: 0 success, 2 bad usage or input, 1 numerical failure (or differences found), 3 an output the system refused.\n";
        return printed();
      }
      if (vm.count("version")) {
        std::cout << name_ << " " << FIBNET_VERSION << "\n";
        return printed();
      }
      // The run's key before the config file: each sets what is not yet given, so that the
      // command line overrides the key's fields (or is refused where both set one) and the key
      // overrides the file.
      if (run_ && vm.count("run")) store_run_key(vm["run"].as<std::string>(), vm);
      if (config_ && vm.count("config")) read_config(config_path_ = vm["config"].as<std::string>(), vm);
      po::notify(vm);
    } catch (const po::unknown_option& e) {
      const std::string near = nearest_option(e.get_option_name());
      throw InputError("usage: " + message_text(std::string(e.what())) + (near.empty() ? "" : " (did you mean " + near + "?)") + " (see --help)");
    } catch (const po::required_option& e) {
      // A positional argument is an option to Boost ('--inputs'): named as the usage line does.
      for (unsigned i = 0; i < positional.max_total_count() && i < 8; ++i)
        if (e.get_option_name() == "--" + positional.name_for_position(i))
          throw InputError("usage: no " + positional.name_for_position(i) + " given: " + name_ + " " + synopsis_ + " (see --help)");
      throw InputError(std::string("usage: ") + e.what() + " (see --help)");
    } catch (const po::error& e) {
      throw InputError(std::string("usage: ") + message_text(e.what()) + " (see --help)");
    }
    body(vm);
    return 0;
  } catch (const InputError& e) {
    std::cerr << name_ << ": " << e.what() << "\n";
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << name_ << ": numerical failure: " << e.what() << "\n";
    return 1;
  } catch (const DifferenceError& e) {
    std::cerr << name_ << ": " << e.what() << "\n";
    return 1;
  } catch (const OutputError& e) {
    std::cerr << name_ << ": output failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return 1;
  }
}

// The option a mistyped one was most likely meant as: the nearest long name by edit distance,
// within a third of its length (at least 1, at most 3 edits), or "".
std::string Tool::nearest_option(const std::string& given) const {
  std::string word = given;
  while (!word.empty() && word[0] == '-') word.erase(0, 1);
  word = word.substr(0, word.find('='));
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diagonal = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
        diagonal = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  size_t best_d = std::clamp<size_t>(word.size() / 3, 1, 3) + 1;
  for (const auto& o : options.options()) {
    const std::string name = o->long_name();
    if (name.empty() || name == "inputs" || name == "command") continue;  // (positional)
    if (const size_t d = distance(word, name); d < best_d) best_d = d, best = "--" + name;
  }
  return best;
}

void Tool::enable_config() {
  config_ = true;
  options.add_options()("config", po::value<std::string>(), "read model parameters from this file ('name = value' lines, e.g. "
                                                            "data/model.txt); the command line overrides it");
}

void Tool::enable_run(RunOptions derived) {
  run_ = true;
  derived_ = std::move(derived);
  options.add_options()("run", po::value<std::string>(), "the run's name, whose fields set the options of this tool they name "
                                                         "(fn-solve --help lists the fields; e.g. s1_d120_p2.5_G0_nu0.1_t1e-6); "
                                                         "an option given as well is refused");
}

void Tool::store_run_key(const std::string& name, po::variables_map& vm) const {
  const RunKey key(name, "--run");
  // This tool's fields (run_key.cpp names the tool of each), then what it derives from the name.
  std::vector<std::pair<std::string, std::string>> set;
  for (const auto& f : key.fields()) {
    if (f.field->tool != name_) continue;
    // The table and the tool disagree: a programming error, loud in every solve the pipeline runs.
    if (!options.find_nothrow(f.field->option, false))
      throw std::logic_error("run_key.cpp's field " + f.field->key + " sets " + name_ + " --" + f.field->option + ", which " + name_ + " has not");
    set.emplace_back(f.field->option, f.value);
  }
  if (derived_)
    for (auto& o : derived_(key)) set.push_back(std::move(o));
  po::parsed_options parsed(&options);
  for (const auto& [option, value] : set) {
    if (vm.count(option) && !vm[option].defaulted())
      throw InputError("--run: the run '" + name + "' sets --" + option + " (" + value + "), which is given as well");
    po::option o;
    o.string_key = option;
    o.value.push_back(value);
    o.original_tokens = {"--" + option, value};
    parsed.options.push_back(o);
  }
  try {
    po::store(parsed, vm);
  } catch (const po::error& e) {
    throw InputError("--run: the run '" + name + "': " + message_text(e.what()));
  }
}

double checked_parameter(const std::string& where, const std::string& name, const std::string& text) {
  const Parameter* p = nullptr;
  for (const auto& q : parameters())
    if (name == q.name) p = &q;
  if (!p) {
    std::string names;
    for (const auto& q : parameters()) names += (names.empty() ? "" : ", ") + std::string(q.name);
    throw InputError(where + ": " + message_text("unknown parameter '" + name + "' (parameters: " + names + ")"));
  }
  double x;
  if (const std::string why = parse_decimal(text, x); !why.empty()) throw InputError(where + ": " + message_text(name + " " + why + ": '" + text + "'"));
  if (!p->range.contains(x)) throw InputError(where + ": " + message_text(name + ": " + p->range.refusal(text)));
  return x;
}

// The file's values are stored as the command line's are, after it: Boost keeps a value given
// on the command line (stored first, final) and replaces a default, and po::notify then checks
// and lands both alike. Each value is stored as its shortest round-trip text, the double read here.
void Tool::read_config(const std::string& path, po::variables_map& vm) const {
  const Config config = fibnet::read_config(path);
  po::parsed_options parsed(&options);
  for (const ConfigEntry& e : config.entries) {
    const double x = checked_parameter(config.source + ":" + std::to_string(e.line), e.name, e.value);
    if (!options.find_nothrow(e.name, false)) continue;  // another tool's parameter
    po::option o;
    o.string_key = e.name;
    o.value.push_back(shortest(x));
    o.original_tokens = {e.name, e.value};
    parsed.options.push_back(o);
  }
  po::store(parsed, vm);
}

void Tool::check_files(const std::vector<RunFile>& given_inputs, const std::vector<RunFile>& outputs) {
  std::vector<RunFile> inputs = given_inputs;
  if (config_ && !config_path_.empty()) inputs.push_back({"config", config_path_});
  check_run_files(inputs, outputs);
  for (const auto& f : inputs) {
    auto it = std::find_if(inputs_.begin(), inputs_.end(), [&](const auto& x) { return x.first == f.option; });
    if (it == inputs_.end()) inputs_.push_back({f.option, {f.path}});
    else it->second.push_back(f.path);
  }
}

std::string library_versions() {
  char buf[256];
  std::snprintf(buf, sizeof buf, "Eigen %d.%d.%d, Qhull %s, GSL %s, Boost %d.%d.%d, CHOLMOD %s, %s", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                EIGEN_MINOR_VERSION, qhull_version(), GSL_VERSION, BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100,
                cholmod_version().c_str(), nettle_version().c_str());
  return buf;
}

Header Tool::header(const std::string& kind, const po::variables_map& vm) const {
  Header h;
  h.kind = kind;
  h.tool = name_;
  h.add("build", build_description());
  h.add("libraries", library_versions());
  for (const auto& [key, value] : vm) {
    if (key == "run") continue;  // recorded as the options its fields set
    const auto& v = value.value();
    std::string s;
    if (auto p = boost::any_cast<double>(&v)) s = shortest(*p);
    else if (auto p = boost::any_cast<std::string>(&v)) s = *p;
    else if (auto p = boost::any_cast<int>(&v)) s = std::to_string(*p);
    else if (auto p = boost::any_cast<long>(&v)) s = std::to_string(*p);
    else if (auto p = boost::any_cast<unsigned long>(&v)) s = std::to_string(*p);
    else if (auto p = boost::any_cast<std::vector<std::string>>(&v)) {
      for (const auto& x : *p) s += (s.empty() ? "" : " ") + x;
    } else s = "(set)";
    h.add("param." + key, s);
  }
  // Under Slurm, the job (and step, or array task) that ran the tool: the record that a file
  // was made on the cluster (make test-slurm checks it). Absent elsewhere.
  if (const char* job = std::getenv("SLURM_JOB_ID")) {
    std::string id = job;
    if (const char* task = std::getenv("SLURM_ARRAY_TASK_ID")) id += std::string("_") + task;
    if (const char* step = std::getenv("SLURM_STEP_ID")) id += std::string(".") + step;
    h.add("slurm_job", id);
  }
  // The inputs' SHA-256 (of a list of files: of their sha256sum lines).
  if (hashes_.empty())
    for (const auto& [option, paths] : inputs_)
      hashes_.emplace_back("input_sha256." + option, paths.size() == 1 ? sha256_input(paths[0])
                                                                        : sha256_files(paths) + " (" + std::to_string(paths.size()) + " files)");
  for (const auto& kv : hashes_) h.items.push_back(kv);
  return h;
}

void require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw InputError("--" + option + ": " + what);
}


namespace {
// The range check of a real option, for a notifier.
void check_real(const std::string& name, const Range& r, double x) { require(r.contains(x), name, r.refusal(shortest(x))); }
}  // namespace

po::typed_value<double>* real(const std::string& name, const Range& r, double* to) {
  return po::value<double>(to)->notifier([name, r](double x) { check_real(name, r, x); });
}

po::typed_value<double>* real(const std::string& name, const Range& r, std::optional<double>* to) {
  return po::value<double>()->notifier([name, r, to](double x) {
    check_real(name, r, x);
    *to = x;
  });
}

po::typed_value<double>* real(const std::string& name, double default_value, const Range& r, double* to) {
  return real(name, r, to)->default_value(default_value, shortest(default_value));
}

po::typed_value<int>* integer(const std::string& name, int default_value, int lo, int hi, int* to) {
  return po::value<int>(to)->default_value(default_value)->notifier([name, lo, hi](int x) {
    require(x >= lo && x <= hi, name, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
  });
}

bool valid_label(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '.' || c == '_' || c == '+' || c == '-')) return false;
  return true;
}

po::typed_value<std::string>* label_option(const std::string& name, const std::string& default_value, std::string* to) {
  return po::value<std::string>(to)->default_value(default_value)->notifier([name](const std::string& s) {
    require(valid_label(s), name, "must be 1 to 64 characters from A-Z a-z 0-9 . _ + - (one token in every file), got '" + message_text(s, 80) + "'");
  });
}

void check_run_files(const std::vector<RunFile>& inputs, const std::vector<RunFile>& outputs) {
  namespace fs = std::filesystem;
  auto resolved = [](const std::string& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
    return ec ? fs::absolute(p).lexically_normal() : r;
  };
  auto same = [&](const std::string& a, const std::string& b) {
    std::error_code ec;
    if (resolved(a) == resolved(b)) return true;
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    const RunFile& o = outputs[i];
    for (const RunFile& in : inputs)
      if (same(o.path, in.path))
        throw InputError("--" + o.option + ": '" + o.path + "' is the input --" + in.option + "; an output never overwrites an input");
    for (size_t j = 0; j < i; ++j)
      if (same(o.path, outputs[j].path))
        throw InputError("--" + o.option + ": '" + o.path + "' is also the output --" + outputs[j].option);
    std::error_code ec;
    const fs::path p = resolved(o.path);
    // An output replaces its target by renaming a new file over it: a device, a FIFO or a
    // socket would be replaced (as root, /dev/null), not written. Only a regular file, or none.
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st) && !fs::is_regular_file(st)) {
      const char* kind = fs::is_directory(st) ? "a directory" : fs::is_character_file(st) ? "a character device"
                       : fs::is_block_file(st) ? "a block device" : fs::is_fifo(st) ? "a FIFO" : fs::is_socket(st) ? "a socket" : "not a regular file";
      throw InputError("--" + o.option + ": '" + o.path + "' is " + kind + ": an output is a regular file, written under a temporary name and renamed over it");
    }
    const fs::path dir = p.parent_path();
    if (!fs::is_directory(dir, ec))
      throw InputError("--" + o.option + ": '" + o.path + "': directory '" + dir.string() + "' does not exist");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
      throw InputError("--" + o.option + ": '" + o.path + "': directory '" + dir.string() + "' is not writable");
    // The temporary's name must fit the directory, or the output would fail after the work.
    const long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
    const std::string tmp = AtomicFile::temporary(AtomicFile::target(o.path)), tmp_name = fs::path(tmp).filename().string();
    const size_t longest = name_max > 0 ? name_max : NAME_MAX;
    if (tmp_name.size() > longest)
      throw InputError("--" + o.option + ": '" + o.path + "': its temporary '" + tmp_name + "' (" + std::to_string(tmp_name.size()) +
                       " bytes) is longer than a name in its directory may be (" + std::to_string(longest) + " bytes)");
    if (tmp.size() >= PATH_MAX)
      throw InputError("--" + o.option + ": '" + o.path + "': its temporary's path is longer than a path may be (" + std::to_string(PATH_MAX - 1) + " bytes)");
    // Writable is what writing says (as root, access() says yes to a read-only or /proc file
    // system): the temporary made and removed now, before the work.
    try {
      AtomicFile::probe(o.path);
    } catch (const InputError& e) {
      throw InputError("--" + o.option + ": " + e.what());
    }
  }
}

void refuse_repeated_inputs(const std::string& option, const std::vector<std::string>& paths) {
  std::map<std::string, std::string> seen;  // sha256 -> the first path
  for (const auto& p : paths) {
    if (p == "-") continue;  // (standard input: read once)
    if (const auto [it, fresh] = seen.emplace(sha256_input(p), p); !fresh)
      throw InputError("--" + option + ": '" + p + "' is the same input as '" + it->second + "' (the same bytes): each input once");
  }
}

void write_standard_output(const std::string& text) {
  const bool written = std::fwrite(text.data(), 1, text.size(), stdout) == text.size();
  const bool flushed = std::fflush(stdout) == 0;
  const bool clean = !std::ferror(stdout);
  const int saved = errno;
  const bool closed = std::fclose(stdout) == 0;  // (nothing is written after the output)
  if (!(written && flushed && clean && closed)) throw OutputError(std::string("standard output: write error: ") + std::strerror(errno ? errno : saved));
}

void add_parameters(po::options_description& o, const std::vector<std::pair<std::string, double*>>& fields) {
  for (const auto& [n, to] : fields) {
    const Parameter& p = parameter(n);
    const std::string unit = std::string(p.unit) == "-" ? "" : std::string(" [") + p.unit + "]";
    const std::string doc = std::string(p.doc) + unit + ", in " + p.range.text() + " (" + p.source + ")";
    o.add_options()(p.name, real(p.name, p.value, p.range, to), doc.c_str());
  }
}

void add_physical_options(po::options_description& o, PhysicalArgs& a, bool with_modulus) {
  add_parameters(o, {{"fibre-radius", &a.fibre_radius}, {"concentration", &a.concentration}, {"collagen-density", &a.collagen_density}, {"side", &a.side}});
  if (with_modulus) add_parameters(o, {{"fibre-modulus", &a.fibre_modulus}});
  a.with_modulus = with_modulus;
}

Physical PhysicalArgs::physical() const {
  Physical p;
  p.fibre_radius = parameter("fibre-radius").to_si(fibre_radius);
  p.concentration = parameter("concentration").to_si(concentration);
  p.collagen_density = parameter("collagen-density").to_si(collagen_density);
  p.side_given = parameter("side").to_si(side);
  require(p.volume_fraction() < 1, "concentration", "must be below the collagen density (volume fraction c / rho < 1)");
  if (with_modulus) p.fibre_modulus = parameter("fibre-modulus").to_si(fibre_modulus);
  return p;
}

}  // namespace fibnet
