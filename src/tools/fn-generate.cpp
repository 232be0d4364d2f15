// fn-generate: RNG seed and seed-point density -> seed points and the raw Voronoi network of
// the parent box [-1, 1]^3 (MODEL.md 1).
#include "cli.hpp"
#include "error.hpp"
#include "seeds.hpp"
#include "voronoi.hpp"

using namespace fibnet;

int main(int argc, char** argv) {
  Tool tool("fn-generate", "--seed S --density D --points P.pts --output RAW.net",
            "Draws round(8 D) seed points uniformly in the parent box [-1,1]^3 (GSL mt19937 seeded\n"
            "with S) and writes them, then their Voronoi tessellation (Qhull 'v Qbb') as a network.");
  tool.options.add_options()
      ("seed", po::value<unsigned long>()->required(), "RNG seed (gsl_rng_mt19937)")
      ("density", po::value<double>()->required(), "seed points per unit RVE volume (> 0)")
      ("points", po::value<std::string>()->required(), "output: the seed points")
      ("output,o", po::value<std::string>()->required(), "output: the raw Voronoi network");
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    const double density = vm["density"].as<double>();
    require(density > 0 && std::isfinite(density), "density", "must be finite and > 0");
    const long n = seed_count(density);
    require(n >= 5 && n <= 50000000, "density", "gives " + std::to_string(n) + " seed points; need 5 to 5e7");
    const Points p = draw_seed_points(vm["seed"].as<unsigned long>(), n);
    const Voronoi v = voronoi(p);
    Header hp = tool.header("points", vm);
    write_points(vm["points"].as<std::string>(), p, hp);
    Header hn = tool.header("network", vm);
    hn.add("seed_points", std::to_string(p.size()));
    hn.add("voronoi_nodes", std::to_string(v.network.nodes()));
    hn.add("voronoi_fibres", std::to_string(v.network.size()));
    write_network(vm["output"].as<std::string>(), v.network, hn);
  });
}
