#include "network_io.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <numeric>
#include <set>

#include "error.hpp"

namespace fibnet {

namespace {
// A boundary node must lie on its face to this tolerance; a node inside the RVE within it.
constexpr double kFaceTol = 1e-9;

long count_line(LineReader& in, const char* key) {
  std::string s, k, v;
  while (in.raw(s)) {
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (parse_header_item(s, k, v) && k == key) {
      char* end = nullptr;
      errno = 0;
      long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 0 || errno == ERANGE) in.fail(std::string("bad count '") + v + "'");
      // Each entry is a line of its own, of at least 6 bytes ("0 1 2\n"): a larger count is no file's.
      if (static_cast<size_t>(n) > in.limits().bytes / 6)
        in.fail(std::string("'# ") + key + " = " + v + "': more lines than a file of at most " + std::to_string(in.limits().bytes) + " bytes holds");
      return n;
    }
    if (s[0] != '#') in.fail(std::string("expected '# ") + key + " = <count>' before data");
  }
  in.fail(std::string("truncated: missing '# ") + key + " = <count>'");
}

void expect_data(LineReader& in, std::vector<std::string>& t, long i, long n, const char* what) {
  std::string s;
  while (in.raw(s)) {
    size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    if (s[a] == '#') {
      // Comments (such as the '# columns' line) may stand anywhere; a count or the end may not.
      std::string k, v;
      bool structural = s == "# end" || (parse_header_item(s, k, v) && (k == "nodes" || k == "fibres"));
      if (!structural) continue;
      in.fail("truncated: " + std::string(what) + " block has " + std::to_string(i) + " of " +
              std::to_string(n) + " lines");
    }
    t = split(s);
    return;
  }
  in.fail("truncated: " + std::string(what) + " block has " + std::to_string(i) + " of " +
          std::to_string(n) + " lines");
}
}  // namespace

namespace {
NetworkFile network_from(LineReader& in, const std::string& path);
}

NetworkFile read_network(const std::string& path) {
  LineReader in(path);
  return network_from(in, path);
}

NetworkFile parse_network(const std::string& name, const std::string& text) {
  LineReader in(name, text);
  return network_from(in, name);
}

namespace {
NetworkFile network_from(LineReader& in, const std::string& path) {
  NetworkFile file;
  file.source = path;
  Network& net = file.net;
  std::string first;
  if (!in.raw(first)) in.fail("empty file (expected '# fibnet network 1')");
  if (first.rfind("# fibnet network ", 0) != 0) in.fail("not a fibnet network file (first line '" + first.substr(0, 60) + "')");
  if (first != "# fibnet network 1") in.fail("unsupported network format version: '" + first + "'");

  std::vector<std::string> t;
  const long n = count_line(in, "nodes");  // (no reserve: memory follows the lines that are there)
  // A periodic network names its box before the nodes (the header's leading block).
  if (auto it = in.header().find("period"); it != in.header().end()) {
    const auto v = split(it->second);
    const int at = in.header_line("period");  // (the nodes' count is read: report the period's own line)
    if (v.size() != 3) in.fail_at(at, "'# period = " + it->second + "' needs 3 box sides");
    for (int k = 0; k < 3; ++k) {
      double x;
      if (const std::string why = parse_decimal(v[k], x); !why.empty()) in.fail_at(at, "period " + why + ": '" + v[k] + "'");
      if (!(x > 0)) in.fail_at(at, "'# period = " + it->second + "': a box side must be positive");
      net.period[k] = x;
    }
    net.periodic = true;
  }
  for (long i = 0; i < n; ++i) {
    expect_data(in, t, i, n, "node");
    if (t.size() != 5) in.fail("node line needs 5 columns (id x y z face), has " + std::to_string(t.size()));
    if (in.to_long(t[0], "node id") != i) in.fail("node id " + t[0] + " out of order (expected " + std::to_string(i) + ")");
    Eigen::Vector3d x(in.to_double(t[1], "x"), in.to_double(t[2], "y"), in.to_double(t[3], "z"));
    long f = in.to_long(t[4], "face");
    if (f < 0 || f > 6) in.fail("face code " + t[4] + " is not 0..6");
    net.X.push_back(x);
    net.face.push_back(static_cast<int>(f));
    file.node_line.push_back(in.line_number());
  }
  const long m = count_line(in, "fibres");
  std::set<std::array<long, 5>> seen;
  for (long i = 0; i < m; ++i) {
    expect_data(in, t, i, m, "fibre");
    if (!net.periodic && t.size() != 3) in.fail("fibre line needs 3 columns (id a b), has " + std::to_string(t.size()));
    if (net.periodic && t.size() != 6) in.fail("fibre line of a periodic network needs 6 columns (id a b s1 s2 s3), has " + std::to_string(t.size()));
    if (in.to_long(t[0], "fibre id") != i) in.fail("fibre id " + t[0] + " out of order (expected " + std::to_string(i) + ")");
    long a = in.to_long(t[1], "node a"), b = in.to_long(t[2], "node b");
    if (a < 0 || a >= n || b < 0 || b >= n) in.fail("fibre names a node that does not exist (" + t[1] + ", " + t[2] + "; there are " + std::to_string(n) + ")");
    Shift S = Shift::Zero();
    if (net.periodic)
      for (int k = 0; k < 3; ++k) {
        const long v = in.to_long(t[3 + k], "shift");
        if (v < -1 || v > 1) in.fail("fibre shift " + t[3 + k] + " is not -1, 0 or 1 (a fibre crosses at most one face of its box per axis)");
        S[k] = static_cast<int>(v);
      }
    // A periodic fibre may join a node to its own image (a one-seed tessellation's, a period long).
    if (a == b && S.isZero()) in.fail("fibre joins node " + t[1] + " to itself" + (net.periodic ? " (shift 0 0 0)" : ""));
    // One fibre per pair of nodes and shift, whichever way round it is written (a node to its
    // own image: S and -S are the same fibre).
    Shift key = a < b ? S : Shift(-S);
    if (a == b && std::lexicographical_compare(S.data(), S.data() + 3, key.data(), key.data() + 3)) key = S;
    if (!seen.insert({std::min(a, b), std::max(a, b), key[0], key[1], key[2]}).second) in.fail("duplicate fibre between nodes " + t[1] + " and " + t[2]);
    net.fibres.push_back({static_cast<int>(a), static_cast<int>(b)});
    if (net.periodic) net.shift.push_back(S);
    if (net.rest_length(net.size() - 1) <= 1e-12) in.fail("zero-length fibre between nodes " + t[1] + " and " + t[2]);
    file.fibre_line.push_back(in.line_number());
  }
  std::string s;
  bool ended = false;
  while (in.raw(s)) {
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (s == "# end") { ended = true; continue; }
    if (ended || s[0] != '#') in.fail("unexpected content after the fibre block");
  }
  if (!ended) in.fail("truncated: missing '# end'");
  file.meta = in.header();
  return file;
}
}  // namespace

void write_network(const std::string& path, const Network& net, const Header& header) {
  AtomicFile out(path);
  header.write(out);
  if (net.periodic) out.printf("# period = %.17g %.17g %.17g\n", net.period[0], net.period[1], net.period[2]);
  out.printf("# nodes = %d\n# columns = id x y z face\n", net.nodes());
  for (int i = 0; i < net.nodes(); ++i)
    out.printf("%d %.17g %.17g %.17g %d\n", i, net.X[i][0], net.X[i][1], net.X[i][2], net.face[i]);
  out.printf("\n\n# fibres = %d\n# columns = id a b%s\n", net.size(), net.periodic ? " s1 s2 s3" : "");
  for (int f = 0; f < net.size(); ++f) {
    out.printf("%d %d %d", f, net.fibres[f].a, net.fibres[f].b);
    if (net.periodic) out.printf(" %d %d %d", net.shift[f][0], net.shift[f][1], net.shift[f][2]);
    out.printf("\n");
  }
  out.printf("# end\n");
  out.commit();
}

void validate_rve(const Network& net, const std::string& source, const std::vector<int>& node_line) {
  auto where = [&](const std::vector<int>& lines, int i) {
    return source + ":" + (lines.empty() ? std::string("?") : std::to_string(lines[i])) + ": ";
  };
  if (net.size() == 0) throw InputError(source + ": empty network: no fibres");
  if (net.periodic) {
    // The periodic RVE is the unit box itself; every node interior, none on a face, and the
    // network one piece (a part that is not moves rigidly against the rest: the translation
    // that fixing one node removes is the whole network's only).
    if ((net.period - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff() > kFaceTol)
      throw InputError(source + ": periodic network of period " + shortest(net.period[0]) + " x " + shortest(net.period[1]) + " x " +
                       shortest(net.period[2]) + ", not the unit RVE (a side off by " + shortest((net.period - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff()) +
                       ", more than " + shortest(kFaceTol) + "; a raw network: fn-prestretch maps it to the RVE)");
    for (int i = 0; i < net.nodes(); ++i) {
      if (net.X[i].cwiseAbs().maxCoeff() > 0.5 + kFaceTol)
        throw InputError(where(node_line, i) + "node " + std::to_string(i) + " lies outside the periodic box [-0.5, 0.5]^3");
      if (net.face[i] != 0)
        throw InputError(where(node_line, i) + "node " + std::to_string(i) + " has face code " + std::to_string(net.face[i]) + ": a periodic network has no faces (face 0)");
    }
  }
  int nb = 0;
  for (int i = 0; i < net.nodes() && !net.periodic; ++i) {
    const auto& x = net.X[i];
    if (x.cwiseAbs().maxCoeff() > 0.5 + kFaceTol)
      throw InputError(where(node_line, i) + "node " + std::to_string(i) + " lies outside the RVE [-0.5, 0.5]^3");
    if (int f = net.face[i]; f != 0) {
      ++nb;
      if (std::abs(x[face_axis(f)] - face_coordinate(f)) > kFaceTol)
        throw InputError(where(node_line, i) + "boundary node " + std::to_string(i) + " is not on its face " + std::to_string(f));
    }
  }
  if (nb == 0 && !net.periodic) throw InputError(source + ": network has no boundary nodes");
  // Every node must reach the boundary through fibres: breadth-first search from all boundary
  // nodes at once.
  std::vector<std::vector<int>> adj(net.nodes());
  for (const auto& f : net.fibres) {
    adj[f.a].push_back(f.b);
    adj[f.b].push_back(f.a);
  }
  std::vector<char> reached(net.nodes(), 0);
  std::vector<int> queue;
  for (int i = 0; i < net.nodes(); ++i)
    if (net.boundary(i) || (net.periodic && i == 0)) reached[i] = 1, queue.push_back(i);
  for (size_t q = 0; q < queue.size(); ++q)
    for (int j : adj[queue[q]])
      if (!reached[j]) reached[j] = 1, queue.push_back(j);
  for (int i = 0; i < net.nodes(); ++i)
    if (!reached[i] || adj[i].empty())
      throw InputError(where(node_line, i) + "node " + std::to_string(i) +
                       (adj[i].empty() ? " belongs to no fibre" : net.periodic ? " is not connected to node 0 (the network is in pieces)" : " is not connected to the boundary"));
}

}  // namespace fibnet
