// fn-prestretch: raw network and a prestretch p (or a target Omega_11) -> the clipped RVE
// network (MODEL.md 2), recording its orientation tensor, what was removed, and its side s.
#include <cmath>

#include "clip.hpp"
#include "cli.hpp"
#include "error.hpp"

using namespace fibnet;

int main(int argc, char** argv) {
  Tool tool("fn-prestretch", "--input RAW.net (--stretch P | --omega11 W) --output RVE.net",
            "Stretches the raw network by diag(P,1,1), clips it to the RVE [-1/2,1/2]^3, keeps the\n"
            "largest connected component, prunes dangling ends, merges near-duplicate nodes and drops\n"
            "zero-length and duplicate fibres. With --omega11, P is found by bisection so that the\n"
            "clipped network's length-weighted orientation tensor has Omega_11 = W.");
  tool.options.add_options()
      ("input,i", po::value<std::string>()->required(), "the raw network (fn-generate)")
      ("stretch", po::value<double>(), "prestretch p >= 1 along the 1-axis")
      ("omega11", po::value<double>(), "target Omega_11 in (1/3, 1): find p")
      ("merge-tol", po::value<double>()->default_value(1e-9), "merge nodes closer than this [RVE side]")
      ("output,o", po::value<std::string>()->required(), "output: the RVE network");
  add_physical_options(tool.options, false);
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    require(vm.count("stretch") + vm.count("omega11") == 1, "stretch", "give exactly one of --stretch and --omega11");
    const Physical phys = physical_options(vm, false);
    const double tol = vm["merge-tol"].as<double>();
    require(tol >= 0 && tol < 0.01, "merge-tol", "must be in [0, 0.01)");
    const Network raw = read_network(vm["input"].as<std::string>());
    double p;
    if (vm.count("stretch")) {
      p = vm["stretch"].as<double>();
      require(p >= 1 && p <= 100, "stretch", "must be in [1, 100]");
    } else {
      const double w = vm["omega11"].as<double>();
      require(w > 0 && w < 1, "omega11", "must be in (0, 1)");
      p = stretch_for_alignment(raw, w, tol);
    }
    ClipReport r;
    const Network rve = prestretch_and_clip(raw, p, tol, &r);
    const Eigen::Matrix3d omega = orientation_tensor(rve);
    Header h = tool.header("network", vm);
    h.add("seed", raw.meta_or("param.seed", "-"));
    h.add("seed_density", raw.meta_or("param.density", "-"));
    h.add("prestretch", p);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) h.add("omega_" + std::to_string(i + 1) + std::to_string(j + 1), omega(i, j));
    for (const auto& [name, count] : r.counts()) h.add(name, std::to_string(count));
    h.add("total_length", rve.total_length());
    h.add("side_um", phys.side(rve.total_length()) * 1e6);
    write_network(vm["output"].as<std::string>(), rve, h);
  });
}
