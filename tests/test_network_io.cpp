// The network format: exact round trip, and every malformed input rejected with file and line.
// The reader every format shares (LineReader): markers matched exactly, trailing blanks dropped,
// bounded lines and files, the bytes read hashed as they are read; header values that stay what
// they were through a file.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <sys/stat.h>

#include "error.hpp"
#include "network_io.hpp"
#include "fixtures.hpp"
#include "network.hpp"
#include "provenance.hpp"
#include "solution.hpp"
#include "state.hpp"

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
  const Network b = read_network(path).net;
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

// "# end" is a marker, matched exactly (trailing blanks aside): a comment that begins like it,
// inside a block, is a comment; trailing blanks on any line change nothing.
TEST(LineReader, MarkersMatchExactlyAndTrailingBlanksAreDropped) {
  const std::string g = kGood;
  EXPECT_EQ(error_of(replace(g, "1 0 0 0 0\n", "# end of the -x face\n1 0 0 0 0\n")), "");
  EXPECT_EQ(error_of(replace(g, "# end\n", "# end \t\n")), "");
  std::string blanks;
  for (size_t a = 0, b; a < g.size(); a = b + 1) b = g.find('\n', a), blanks += g.substr(a, b - a) + " \t \r\n";
  EXPECT_EQ(error_of(blanks), "");
  const Network x = parse_network("x", blanks).net, y = parse_network("y", g).net;
  EXPECT_EQ(x.X, y.X);
  EXPECT_EQ(error_of(replace(g, "# end\n", "# ended\n")).find("truncated: missing '# end'") != std::string::npos, true);
}

// A line longer than the limit, and a file larger than it, are refused with their line; so is a
// count that no file within the limit could hold, before anything is allocated for it.
TEST(LineReader, LinesAndFilesAreBounded) {
  ReadLimits small;
  small.line = 100, small.bytes = 1000;
  const std::string text = "# fibnet network 1\n" + std::string(200, 'x') + "\n";
  std::string line;
  try {
    LineReader in("t", text, small);
    while (in.raw(line)) {}
    ADD_FAILURE() << "a long line was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t:2: a line longer than 100 bytes");
  }
  std::string many;
  for (int i = 0; i < 200; ++i) many += "# comment\n";
  try {
    LineReader in("t", many, small);
    while (in.raw(line)) {}
    ADD_FAILURE() << "a large file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the file is larger than 1000 bytes"), std::string::npos) << e.what();
  }
  // An endless source, a FIFO fed forever by another thread: the limit ends the read.
  const std::string fifo = temp_path("endless.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::FILE* f = std::fopen(fifo.c_str(), "w");
    while (f && std::fputs("# a comment, for ever\n", f) >= 0) {}
    if (f) std::fclose(f);
  });
  std::signal(SIGPIPE, SIG_IGN);
  try {
    LineReader in(fifo, small);
    while (in.raw(line)) {}
    ADD_FAILURE() << "an endless FIFO was read to its end";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the file is larger than 1000 bytes"), std::string::npos) << e.what();
  }
  writer.join();
  std::remove(fifo.c_str());
  const std::string e = error_of(replace(kGood, "# nodes = 3", "# nodes = 99999999999999"));
  EXPECT_NE(e.find("bad.net:2: '# nodes = 99999999999999': more lines than a file of at most"), std::string::npos) << e;
}

// Lines read the same however the file is cut into the reader's chunks (64 KiB): a file of long
// lines, CRLF ends among them, read from disk and from memory.
TEST(LineReader, ChunksDoNotCutLines) {
  std::string text;
  for (int i = 0; i < 3000; ++i) text += std::string(37 + i % 91, 'a' + i % 26) + (i % 3 ? "\r\n" : "\n");
  const std::string path = write_text("chunks.txt", text);
  LineReader file(path), memory("m", text);
  std::string a, b;
  int n = 0;
  while (file.raw(a)) {
    ASSERT_TRUE(memory.raw(b));
    ASSERT_EQ(a, std::string(37 + n % 91, 'a' + n % 26)) << "line " << n + 1;
    ASSERT_EQ(a, b);
    ++n;
  }
  EXPECT_FALSE(memory.raw(b));
  EXPECT_EQ(n, 3000);
  // Read to its end, the file's SHA-256 is recorded: of the bytes read, the same as of the file.
  EXPECT_EQ(sha256_as_read(path), sha256_file(path));
  EXPECT_EQ(sha256_as_read("m"), "");  // (a text in memory is no file)
  std::remove(path.c_str());
}

// The hash is of what was parsed, in the pass that parsed it: a file replaced afterwards, or a
// pipe that cannot be read twice, records the bytes the network came from.
TEST(LineReader, TheHashIsOfTheBytesParsed) {
  const std::string path = write_text("hashed.net", kGood);
  const std::string before = sha256_file(path);
  read_network(path);
  std::ofstream(path) << "# fibnet network 1\n# something else\n";
  EXPECT_EQ(sha256_input(path), before);
  EXPECT_NE(sha256_file(path), before);
  std::remove(path.c_str());
}

// Header values are what they were, through a file and back: spaces, '%', control characters
// (encoded), a leading '#', leading and trailing spaces. Carried into a solution's data they
// are one token.
TEST(HeaderValues, RoundTripAsTheyWere) {
  const std::vector<std::string> values = {"7 (by hand)", "100%", "a\nG_Pa 999", "#3", "  both  ", "tab\there", "%41"};
  Header h;
  h.kind = "state";
  h.tool = "test";
  for (size_t i = 0; i < values.size(); ++i) h.add("v" + std::to_string(i), values[i]);
  const std::string path = temp_path("header.state");
  write_state(path, State{0, {1, 1, 1}, {{0, 0, 0}}}, h);
  LineReader in(path);
  std::string line;
  int lines = 0;
  while (in.raw(line)) ++lines;
  EXPECT_EQ(lines, 2 + static_cast<int>(values.size()) + 4 + 2 + 1 + 1);  // format, tool; axis, stretches; count, columns; a node; end
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(in.header().at("v" + std::to_string(i)), values[i]);
  std::remove(path.c_str());
  for (const auto& v : values) {
    EXPECT_EQ(split(encode_token(v)).size(), 1u) << v;
    EXPECT_EQ(decode_token(encode_token(v)), v);
  }
}

// A solution knows its numbers by their type: text that reads as a number ("infarct.net" as
// "inf", "nano" as "nan") is text. And a value that is not one token is never written.
TEST(SolutionFields, NumbersAreKnownByTypeNotByText) {
  Solution s;
  s.add("network", "infarct.net");
  s.add("label", "nano");
  s.add("poisson", std::nan(""));
  s.add("J", 1.0);
  s.add("energy", -HUGE_VAL);
  EXPECT_EQ(s.non_finite, (std::vector<std::string>{"poisson", "energy"}));
  Solution t;
  t.add("seed", "7 (by hand)");
  Header h;
  h.kind = "solution";
  h.tool = "test";
  EXPECT_THROW(write_solution(temp_path("t.sol"), t, h), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(temp_path("t.sol")));
}

}  // namespace
