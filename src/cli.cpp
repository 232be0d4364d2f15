#include "cli.hpp"

#include <cmath>
#include <iostream>

#include "error.hpp"

namespace fibnet {

Tool::Tool(std::string name, std::string synopsis, std::string description)
    : name_(std::move(name)), synopsis_(std::move(synopsis)), description_(std::move(description)) {
  options.add_options()("help,h", "print this help and exit")("version", "print the version and exit");
}

int Tool::main(int argc, char** argv, const std::function<void(const po::variables_map&)>& body) {
  try {
    po::variables_map vm;
    try {
      po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
      if (vm.count("help")) {
        std::cout << "Usage: " << name_ << " " << synopsis_ << "\n\n" << description_ << "\n\n" << options << "\n"
                  << "Exit status: 0 success, 2 bad usage or input, 1 numerical failure.\n";
        return 0;
      }
      if (vm.count("version")) {
        std::cout << name_ << " " << FIBNET_VERSION << "\n";
        return 0;
      }
      po::notify(vm);
    } catch (const po::error& e) {
      throw InputError(std::string("usage: ") + e.what() + " (see --help)");
    }
    body(vm);
    return 0;
  } catch (const InputError& e) {
    std::cerr << name_ << ": " << e.what() << "\n";
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << name_ << ": numerical failure: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << name_ << ": error: " << e.what() << "\n";
    return 1;
  }
}

Header Tool::header(const std::string& kind, const po::variables_map& vm) const {
  Header h;
  h.kind = kind;
  h.tool = name_;
  for (const auto& [key, value] : vm) {
    const auto& v = value.value();
    std::string s;
    if (auto p = boost::any_cast<double>(&v)) s = fmt(*p);
    else if (auto p = boost::any_cast<std::string>(&v)) s = *p;
    else if (auto p = boost::any_cast<int>(&v)) s = std::to_string(*p);
    else if (auto p = boost::any_cast<long>(&v)) s = std::to_string(*p);
    else if (auto p = boost::any_cast<unsigned long>(&v)) s = std::to_string(*p);
    else if (auto p = boost::any_cast<std::vector<std::string>>(&v)) {
      for (const auto& x : *p) s += (s.empty() ? "" : " ") + x;
    } else s = "(set)";
    h.add("param." + key, s);
  }
  return h;
}

void require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw InputError("--" + option + ": " + what);
}

}  // namespace fibnet

namespace fibnet {

void add_physical_options(po::options_description& o, bool with_modulus) {
  Physical d;
  o.add_options()
      ("fibre-radius", po::value<double>()->default_value(d.fibre_radius * 1e9), "fibre radius r [nm]")
      ("concentration", po::value<double>()->default_value(d.concentration), "collagen concentration c [mg/mL]")
      ("collagen-density", po::value<double>()->default_value(d.collagen_density * 1e-3), "collagen density rho [g/mL]");
  if (with_modulus)
    o.add_options()("fibre-modulus", po::value<double>()->default_value(d.fibre_modulus), "fibre modulus E_f [Pa]");
}

Physical physical_options(const po::variables_map& vm, bool with_modulus) {
  Physical p;
  p.fibre_radius = vm["fibre-radius"].as<double>() * 1e-9;
  p.concentration = vm["concentration"].as<double>();
  p.collagen_density = vm["collagen-density"].as<double>() * 1e3;
  require(p.fibre_radius > 0, "fibre-radius", "must be > 0");
  require(p.concentration > 0, "concentration", "must be > 0");
  require(p.collagen_density > 0, "collagen-density", "must be > 0");
  if (with_modulus) {
    p.fibre_modulus = vm["fibre-modulus"].as<double>();
    require(p.fibre_modulus > 0 && std::isfinite(p.fibre_modulus), "fibre-modulus", "must be finite and > 0");
  }
  return p;
}

}  // namespace fibnet
