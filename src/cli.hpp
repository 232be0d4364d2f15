// The shape every tool shares: Boost.Program_options command line, --help and --version, the
// exit codes (0 success, 2 bad usage or input, 1 numerical failure) and one-line errors.
#pragma once
#include <boost/program_options.hpp>
#include <functional>
#include <string>

#include "textio.hpp"

namespace fibnet {

namespace po = boost::program_options;

class Tool {
 public:
  Tool(std::string name, std::string synopsis, std::string description);
  po::options_description options{"Options"};
  po::positional_options_description positional;

  // Parses, then runs body; maps exceptions to exit codes with one line on stderr.
  int main(int argc, char** argv, const std::function<void(const po::variables_map&)>& body);

  // A header naming this tool with every option that was given or defaulted.
  Header header(const std::string& kind, const po::variables_map& vm) const;
  const std::string& name() const { return name_; }

 private:
  std::string name_, synopsis_, description_;
};

// Checks for options: throw InputError("--name: ...") unless the condition holds.
void require(bool ok, const std::string& option, const std::string& what);

}  // namespace fibnet

#include "units.hpp"
namespace fibnet {
// --fibre-radius, --concentration, --collagen-density (and --fibre-modulus when with_modulus):
// the physical constants of MODEL.md 3, paper values as defaults, in the units people quote.
void add_physical_options(po::options_description& o, bool with_modulus);
Physical physical_options(const po::variables_map& vm, bool with_modulus);
}  // namespace fibnet
