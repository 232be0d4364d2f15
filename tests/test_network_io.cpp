// The network format: exact round trip, and every malformed input rejected with file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "error.hpp"
#include "fixtures.hpp"
#include "network.hpp"

using namespace fibnet;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fibnet-test-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

// A valid two-node network with one fibre, as text, to be broken in the tests.
const char* kGood =
    "# fibnet network 1\n# nodes = 3\n# columns = id x y z face\n"
    "0 -0.5 0 0 1\n1 0 0 0 0\n2 0.5 0 0 2\n\n\n# fibres = 2\n# columns = id a b\n0 0 1\n1 1 2\n# end\n";

std::string error_of(const std::string& text) {
  const std::string path = write_text("bad.net", text);
  try {
    validate_rve(read_network(path));
  } catch (const InputError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

TEST(NetworkIo, RoundTripIsExact) {
  const Network a = fixtures::rve_network();
  Header h;
  h.kind = "network";
  h.tool = "test";
  const std::string path = temp_path("rt.net");
  write_network(path, a, h);
  const Network b = read_network(path);
  ASSERT_EQ(a.nodes(), b.nodes());
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.nodes(); ++i) {
    EXPECT_EQ(a.X[i], b.X[i]);  // bit for bit (%.17g)
    EXPECT_EQ(a.face[i], b.face[i]);
  }
  for (int f = 0; f < a.size(); ++f) EXPECT_TRUE(a.fibres[f].a == b.fibres[f].a && a.fibres[f].b == b.fibres[f].b);
  std::remove(path.c_str());
}

TEST(NetworkIo, GoodFileIsAccepted) { EXPECT_EQ(error_of(kGood), ""); }

TEST(NetworkIo, BadFilesNameTheLineAndTheProblem) {
  const std::string g = kGood;
  struct Case { std::string text, expect; };
  const Case cases[] = {
      {"", "bad.net:0: empty file"},
      {"hello\n", "bad.net:1: not a fibnet network file"},
      {replace(g, "1 0 0 0 0", "1 0 nan 0 0"), "bad.net:5: y is not finite"},
      {replace(g, "1 0 0 0 0", "1 0 1e999 0 0"), "bad.net:5: y is not finite"},
      {replace(g, "1 0 0 0 0", "1 0 zero 0 0"), "bad.net:5: y is not a number"},
      {replace(g, "1 0 0 0 0", "1 0 0 0"), "bad.net:5: node line needs 5 columns"},
      {replace(g, "1 0 0 0 0", "7 0 0 0 0"), "bad.net:5: node id 7 out of order"},
      {replace(g, "1 0 0 0 0", "1 0 0 0 9"), "bad.net:5: face code 9"},
      {replace(g, "1 1 2\n", "1 1 7\n"), "bad.net:12: fibre names a node that does not exist"},
      {replace(g, "1 1 2\n", "1 1 1\n"), "bad.net:12: fibre joins node 1 to itself"},
      {replace(g, "1 1 2\n", "1 1 0\n"), "bad.net:12: duplicate fibre"},
      {replace(g, "2 0.5 0 0 2", "2 0.4 0 0 2"), "bad.net:6: boundary node 2 is not on its face"},
      {replace(g, "1 1 2\n# end", "# end"), "bad.net:12: truncated: fibre block has 1 of 2"},
      {replace(g, "# end\n", ""), "truncated: missing '# end'"},
      {g.substr(0, g.find("\n\n\n")), "truncated: missing '# fibres"},
      {replace(g, "0 -0.5 0 0 1", "0 -0.7 0 0 1"), "node 0 lies outside the RVE"},
      {replace(g, "# nodes = 3", "# nodes = 4"), "truncated: node block has 3 of 4"},
      {replace(replace(g, "1 1 2\n", ""), "# fibres = 2", "# fibres = 1"), "node 2 belongs to no fibre"},
      {replace(replace(g, "0 0 1\n1 1 2\n", ""), "# fibres = 2", "# fibres = 0"), "empty network: no fibres"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected '" << c.expect << "', got '" << e << "'";
  }
}

TEST(NetworkIo, ZeroLengthFibreIsRejected) {
  const std::string g = kGood;
  const std::string e = error_of(replace(g, "1 0 0 0 0", "1 -0.5 0 0 0"));
  EXPECT_NE(e.find("zero-length fibre"), std::string::npos) << e;
}

TEST(NetworkIo, PartNotConnectedToTheBoundaryIsRejected) {
  // Two interior nodes joined to each other only.
  const std::string g =
      "# fibnet network 1\n# nodes = 4\n0 -0.5 0 0 1\n1 0.5 0 0 2\n2 0 0.1 0 0\n3 0 0.2 0 0\n"
      "# fibres = 2\n0 0 1\n1 2 3\n# end\n";
  const std::string e = error_of(g);
  EXPECT_NE(e.find("not connected to the boundary"), std::string::npos) << e;
}

}  // namespace
