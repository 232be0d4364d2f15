// fn-generate: RNG seed and seed-point density -> seed points and the raw Voronoi network of
// the parent box [-1, 1]^3 (doc/model.md 1).
#include <cstdio>

#include "cli.hpp"
#include "error.hpp"
#include "network_io.hpp"
#include "points.hpp"
#include "seeds.hpp"
#include "voronoi.hpp"

using namespace fibnet;

int main(int argc, char** argv) {
  Tool tool("fn-generate", "--seed S --density D [--periodic P] --points POINTS.pts --output RAW.net",
            "Draws round(8 D) seed points uniformly in the parent box [-1,1]^3 (GSL mt19937 seeded\n"
            "with S) and writes them, then their Voronoi tessellation (Qhull 'v Qbb') as a network.\n"
            "With --periodic P: round(D / P) seed points in the periodic box of sides (1/P, 1, 1), and\n"
            "their periodic Voronoi tessellation (the seeds and their 26 images), which fn-prestretch\n"
            "--stretch P maps to the periodic unit RVE (doc/model.md 2). With --tessellation delaunay,\n"
            "the Delaunay network of the same seed points instead (a node per seed, a fibre per edge of\n"
            "the Delaunay tetrahedra: the connectivity control, make connectivity).");
  struct {
    std::string seed, tessellation, points, output;
    double density = 0;
    std::optional<double> periodic;
  } a;
  tool.options.add_options()
      ("seed", po::value(&a.seed)->required(), "RNG seed (gsl_rng_mt19937), in [1, 4294967295]: each gives its own stream")
      ("density", real("density", Range::above(0, 6.25e6), &a.density)->required(), "seed points per unit RVE volume, in (0, 6.25e6]")
      ("periodic", real("periodic", Range::closed(1, 100), &a.periodic), "tessellate the periodic box (1/P, 1, 1) for the prestretch P, in [1, 100]")
      ("tessellation", po::value(&a.tessellation)->default_value("voronoi"), "the network: voronoi (the paper's) or delaunay (its dual, of higher connectivity)")
      ("points", po::value(&a.points)->required(), "output: the seed points")
      ("output,o", po::value(&a.output)->required(), "output: the raw Voronoi network");
  // A periodic RVE's network is tessellated in the periodic box of its prestretch (doc/model.md
  // 2): a name with bcper sets --periodic to its p, and has one.
  tool.enable_run([](const RunKey& k) -> std::vector<std::pair<std::string, std::string>> {
    if (k.value("bc") != "per") return {};
    if (!k.value("p")) throw InputError("--run: run '" + k.name() + "': bcper without p (the prestretch whose periodic box is tessellated)");
    return {{"periodic", *k.value("p")}};
  });
  tool.examples = {"fn-generate --seed 1 --density 120 --points s1.pts --output s1-raw.net", "fn-generate --seed 1 --density 120 --periodic 2.5 --points s1p.pts --output s1p-raw.net"};
  return tool.main(argc, argv, [&](const po::variables_map& vm) {
    const std::string &points = a.points, &output = a.output, &kind = a.tessellation;
    tool.check_files({}, {{"points", points}, {"output", output}});
    const unsigned long seed = parse_seed(a.seed);
    const bool periodic = a.periodic.has_value();
    require(kind == "voronoi" || kind == "delaunay", "tessellation", "must be voronoi or delaunay, got '" + message_text(kind, 40) + "'");
    require(kind == "voronoi" || !periodic, "tessellation", "the periodic tessellation is Voronoi's only");
    const Eigen::Vector3d box(periodic ? 1 / *a.periodic : 2.0, periodic ? 1 : 2, periodic ? 1 : 2);
    const long n = periodic ? seed_count(a.density, box.prod()) : seed_count(a.density);
    require(n >= 5, "density", "gives " + std::to_string(n) + (periodic ? " seed points in the periodic box" : " seed points in the parent box") + "; need at least 5");
    const Points p = periodic ? draw_seed_points(seed, n, box) : draw_seed_points(seed, n);
    Voronoi v;
    if (kind == "delaunay") v.network = delaunay(p);
    else v = periodic ? periodic_voronoi(p, box) : voronoi(p);
    Header hp = tool.header("points", vm);
    Header hn = tool.header("network", vm);
    hn.add("seed_points", std::to_string(p.size()));
    hn.add(kind + "_nodes", std::to_string(v.network.nodes()));
    hn.add(kind + "_fibres", std::to_string(v.network.size()));
    // The two outputs stand or fall together, however the tool is stopped where it can be: the
    // signals wait (a file-size limit then fails a write, EFBIG) until both are in place or
    // neither is.
    const DeferSignals defer;
    write_points(points, p, hp);
    try {
      write_network(output, v.network, hn);
    } catch (...) {
      std::remove(points.c_str());
      throw;
    }
  });
}
