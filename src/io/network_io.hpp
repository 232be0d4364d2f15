// The network's text format (README, "File formats: network"), and the RVE checks a network
// read from a file must pass before it is solved.
//
//   # fibnet network 1
//   # tool = fn-prestretch 1.0.0
//   # <key> = <value>            ...parameters and metadata
//   # nodes = N
//   # columns = id x y z face
//   0 <x> <y> <z> <face>         ...N lines, id = 0..N-1 in order
//   (two blank lines: gnuplot's "index 1" is the fibre block)
//   # fibres = M
//   # columns = id a b
//   0 <a> <b>                    ...M lines
//   # end
//
// A periodic network (network.hpp) adds, before the nodes, "# period = <a1> <a2> <a3>" (its
// box's sides), and its fibres carry their shifts: "# columns = id a b s1 s2 s3", each s in
// {-1, 0, 1}. A file without the period line is read as before.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "network.hpp"
#include "textio.hpp"

namespace fibnet {

// A network as a file holds it: the network, where it came from (for error messages), and the
// "# key = value" header items.
struct NetworkFile {
  Network net;
  std::string source;
  std::vector<int> node_line, fibre_line;  // the source line of each node and fibre
  std::map<std::string, std::string> meta;
  std::string meta_or(const std::string& key, const std::string& fallback) const {
    auto it = meta.find(key);
    return it == meta.end() ? fallback : it->second;
  }
};

// Reads and checks the format: structure, counts, finite coordinates, face codes, node ids,
// no self-loops, no zero-length or duplicate fibres. Throws InputError("file:line: ...").
NetworkFile read_network(const std::string& path);
NetworkFile parse_network(const std::string& name, const std::string& text);  // the same, in memory
void write_network(const std::string& path, const Network& net, const Header& header);

// The RVE checks the solver needs (doc/model.md 2 and 6): every node inside the RVE, every boundary
// node on the face its code names, at least one fibre, and every node connected to the boundary
// (for a periodic network: the unit box, no face codes, and every node connected to node 0)
// (a part that is not is a rigid-body mode and makes the Newton matrix singular). The messages
// name source and the node's line, where known.
void validate_rve(const Network& net, const std::string& source = "network", const std::vector<int>& node_line = {});
inline void validate_rve(const NetworkFile& f) { validate_rve(f.net, f.source, f.node_line); }

}  // namespace fibnet
