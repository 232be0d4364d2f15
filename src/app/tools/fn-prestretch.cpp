// fn-prestretch: raw network and a prestretch p (or a target Omega_11) -> the clipped RVE
// network (doc/model.md 2), recording its orientation tensor, what was removed, and its side s.
#include <cmath>

#include "cell.hpp"
#include "clip.hpp"
#include "cli.hpp"
#include "parameters.hpp"
#include "error.hpp"
#include "network_io.hpp"

using namespace fibnet;

int main(int argc, char** argv) {
  Tool tool("fn-prestretch", "--input RAW.net (--stretch P | --omega11 W) [--config MODEL.txt] --output RVE.net",
            "Stretches the raw network by diag(P,1,1), clips it to the RVE [-1/2,1/2]^3, keeps the\n"
            "largest connected component, merges near-duplicate nodes and drops zero-length and\n"
            "duplicate fibres, and prunes every part that carries no load: dangling ends and, more\n"
            "generally, each part that reaches the faces through one node only (the biconnected\n"
            "components that do not hold the faces; doc/model.md 2). With --omega11, P is found by\n"
            "bisection so that the clipped network's length-weighted orientation tensor has\n"
            "Omega_11 = W. A periodic network (fn-generate --periodic P) is stretched by diag(P,1,1)\n"
            "to the periodic unit RVE, with nothing to clip or prune; --stretch must be its P.\n"
            "--translate-seed and --renumber-seed describe the same RVE otherwise, another start for\n"
            "the solver (make minima BC=periodic): the periodic cell's origin moved by a random\n"
            "vector, the nodes and fibres numbered in a random order.");
  struct {
    std::string input, output;
    std::optional<double> stretch, omega11;
    double merge_tol = 0;
    int translate_seed = 0, renumber_seed = 0;
    PhysicalArgs physical;
  } a;
  tool.options.add_options()
      ("input,i", po::value(&a.input)->required(), "the raw network (fn-generate)")
      ("stretch", real("stretch", Range::closed(1, 100), &a.stretch), "prestretch p along the 1-axis, in [1, 100]")
      ("omega11", real("omega11", Range::open(0, 1), &a.omega11), "target Omega_11, in (0, 1) (reachable: (1/3, 1)): find p")
      ("merge-tol", real("merge-tol", 1e-9, Range::below(0, 0.01), &a.merge_tol), "merge nodes closer than this [RVE side], in [0, 0.01)")
      ("translate-seed", integer("translate-seed", 0, 0, 2147483647, &a.translate_seed),
       "a periodic RVE only: move the cell's origin by a vector uniform in [0, 1)^3 periods drawn with this seed (gsl_rng_mt19937; 0: not moved)")
      ("renumber-seed", integer("renumber-seed", 0, 0, 2147483647, &a.renumber_seed),
       "number the nodes and fibres in a random order drawn with this seed, each fibre's ends swapped with probability 1/2 (0: as they come)")
      ("output,o", po::value(&a.output)->required(), "output: the RVE network");
  add_physical_options(tool.options, a.physical, false);
  tool.enable_config();
  tool.enable_run();
  tool.examples = {"fn-prestretch --input s1-raw.net --stretch 2.5 --config data/model.txt --output s1.net"};
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    require(a.stretch.has_value() + a.omega11.has_value() == 1, "stretch", "give exactly one of --stretch and --omega11");
    const Physical phys = a.physical.physical();
    const double tol = a.merge_tol;
    tool.check_files({{"input", a.input}}, {{"output", a.output}});
    const NetworkFile input = read_network(a.input);
    const Network& raw = input.net;
    // (A periodic network's box is drawn for its P: --omega11 would need a new tessellation per trial.)
    require(!raw.periodic || a.stretch, "omega11", "a periodic network is tessellated for its prestretch: give --stretch P");
    const double p = a.stretch ? *a.stretch : stretch_for_alignment(raw, *a.omega11, tol);
    ClipReport r;
    Network rve = raw.periodic ? prestretch_periodic(raw, p, &r) : prestretch_and_clip(raw, p, tol, &r);
    const int translate = a.translate_seed, order = a.renumber_seed;
    require(!translate || rve.periodic, "translate-seed", "only a periodic RVE translates (a clipped RVE's faces would move)");
    if (translate) rve = translate_cell(rve, random_translation(translate));
    if (order) rve = renumber(rve, order);
    const Eigen::Matrix3d omega = orientation_tensor(rve);
    Header h = tool.header("network", vm);
    h.add("seed", input.meta_or("param.seed", "-"));
    h.add("seed_density", input.meta_or("param.density", "-"));
    h.add("prestretch", p);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) h.add("omega_" + std::to_string(i + 1) + std::to_string(j + 1), omega(i, j));
    for (const auto& [name, count] : r.counts()) h.add(name, std::to_string(count));
    h.add("total_length", rve.total_length());
    h.add("side_um", phys.side(rve.total_length()) * 1e6);
    write_network(a.output, rve, h);
  });
}
