// The text conventions every file shares (io/textio, io/config): numbers are decimal and what
// they say, a header's metadata is its leading block, tokens round-trip, configuration errors
// name their file and line, and an output appears whole under its name or not at all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "config.hpp"
#include "error.hpp"
#include "provenance.hpp"
#include "textio.hpp"
#include "values.hpp"

namespace fs = std::filesystem;
using namespace fibnet;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory per test, removed after it.
struct Scratch : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("fibnet-textio-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string at(const std::string& name) const { return (dir / name).string(); }
  size_t files() const { return std::distance(fs::directory_iterator(dir), fs::directory_iterator()); }
};

}  // namespace

TEST(Decimal, OnlyDecimalFiniteRepresentableNumbers) {
  double x = 0;
  EXPECT_EQ(parse_decimal("1.5e3", x), "");
  EXPECT_EQ(x, 1500);
  EXPECT_EQ(parse_decimal("-0.25", x), "");
  EXPECT_EQ(x, -0.25);
  EXPECT_EQ(parse_decimal("0x10", x), "is not a number");  // strtod would read 16
  EXPECT_EQ(parse_decimal("1p3", x), "is not a number");
  EXPECT_EQ(parse_decimal("12abc", x), "is not a number");
  EXPECT_EQ(parse_decimal("", x), "is not a number");
  EXPECT_EQ(parse_decimal("nan", x), "is not finite");
  EXPECT_EQ(parse_decimal("inf", x), "is not finite");
  EXPECT_EQ(parse_decimal("1e999", x), "is not finite");
  EXPECT_EQ(parse_decimal("1e-400", x), "is beyond what a double holds");  // underflows to 0
  EXPECT_EQ(parse_decimal("1e-310", x), "is beyond what a double holds");  // subnormal
  EXPECT_EQ(parse_decimal("2.2250738585072014e-308", x), "");              // the least normal
}

TEST(Tokens, EveryByteRoundTripsAsOneToken) {
  std::string all;
  for (int c = 1; c < 256; ++c) all += static_cast<char>(c);
  for (const std::string& s : {std::string("plain"), std::string("a b\tc\nd%e"), all, std::string("100%")}) {
    const std::string t = encode_token(s);
    EXPECT_EQ(split(t).size(), 1u) << t;
    EXPECT_EQ(t.find('\n'), std::string::npos);
    EXPECT_EQ(decode_token(t), s);
    const std::string v = encode_value(" " + s + " ");
    EXPECT_EQ(v.find('\n'), std::string::npos) << "a newline in a header value would forge a line";
    EXPECT_EQ(decode_token(v), " " + s + " ");
  }
}

TEST(Header, MetadataIsTheLeadingBlockOnly) {
  const std::string text = "# fibnet x 1\n# key = first\n#  spaced = no\n#key = no\n1 2\n# key = forged\n# late = no\n3 4\n";
  LineReader r("t.txt", text);
  std::vector<std::string> tokens;
  while (r.next(tokens)) {
  }
  EXPECT_EQ(r.header().at("key"), "first");
  EXPECT_EQ(r.header().count("late"), 0u);
  EXPECT_EQ(r.header().count("spaced"), 0u) << "exactly '# key'";
  EXPECT_EQ(r.header().count("#key"), 0u);
}

TEST(Header, ErrorsNameTheLineAndQuoteNoControlCharacters) {
  const std::string text = "a\nb\n";
  LineReader r("t.txt", text);
  std::string line;
  r.raw(line);
  const std::string e = error_of([&] { r.fail("bad value '\x1b[31mred\r'"); });
  EXPECT_EQ(e.rfind("t.txt:1: bad value '%1B[31mred%0D'", 0), 0u) << e;
  const std::string longer = error_of([&] { r.fail(std::string(5000, 'x')); });
  EXPECT_LT(longer.size(), 400u) << "a message is one readable line";
}

TEST(Config, EntriesInOrderWithTheirLines) {
  const Config c = parse_config("m.txt", "# comment\n\nG = 110   # Pa\nlabels = NoAg LoAg HiAg\r\n");
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_EQ(c.entries[0].name, "G");
  EXPECT_EQ(c.entries[0].value, "110");
  EXPECT_EQ(c.entries[0].line, 3);
  EXPECT_EQ(c.number(c.entries[0]), 110);
  EXPECT_EQ(c.entries[1].value, "NoAg LoAg HiAg");
  EXPECT_EQ(c.find("labels"), &c.entries[1]);
  EXPECT_EQ(c.find("absent"), nullptr);
  EXPECT_EQ(error_of([&] { c.number(c.entries[1]); }).rfind("m.txt:4: ", 0), 0u);
}

TEST(Config, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(error_of([] { parse_config("m.txt", "a = 1\nb = 2\na = 3\n"); }).rfind("m.txt:3: ", 0), 0u);
  EXPECT_NE(error_of([] { parse_config("m.txt", "a = 1\nb = 2\na = 3\n"); }).find("line 1"), std::string::npos)
      << "a duplicate names both lines";
  EXPECT_EQ(error_of([] { parse_config("m.txt", "a = 1\nno equals here\n"); }).rfind("m.txt:2: ", 0), 0u);
  EXPECT_EQ(error_of([] { parse_config("m.txt", " = 3\n"); }).rfind("m.txt:1: ", 0), 0u);
  EXPECT_EQ(error_of([] { parse_config("m.txt", "a =\n"); }).rfind("m.txt:1: ", 0), 0u);
  const Config c = parse_config("m.txt", "x = 0x10\ny = nan\n");
  EXPECT_EQ(error_of([&] { c.number(c.entries[0]); }).rfind("m.txt:1: ", 0), 0u);
  EXPECT_EQ(error_of([&] { c.number(c.entries[1]); }).rfind("m.txt:2: ", 0), 0u);
}

TEST_F(Scratch, AnOutputAppearsOnlyWhenCommitted) {
  const std::string out = at("a.txt");
  {
    AtomicFile f(out);
    f.line("half");
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(files(), 1u);  // the temporary
  }  // not committed: removed
  EXPECT_EQ(files(), 0u);
  AtomicFile f(out);
  f.line("whole");
  f.commit();
  EXPECT_EQ(slurp(out), "whole\n");
  EXPECT_EQ(files(), 1u);
}

TEST_F(Scratch, AStaleTemporaryIsNeitherWrittenThroughNorInTheWay) {
  const std::string out = at("a.txt");
  const std::string victim = at("victim.txt");
  { std::ofstream(victim) << "keep\n"; }
  fs::create_symlink(victim, AtomicFile::temporary(out, 0));  // planted under the first name
  AtomicFile f(out);
  f.line("new");
  f.commit();
  EXPECT_EQ(slurp(victim), "keep\n") << "a link under the temporary's name is never followed";
  EXPECT_EQ(slurp(out), "new\n");
  EXPECT_TRUE(fs::is_symlink(AtomicFile::temporary(out, 0))) << "and is not removed either";
}

TEST_F(Scratch, AnOutputThatIsALinkIsWrittenThroughIt) {
  const std::string real = at("real.txt"), link = at("link.txt"), dangling = at("dangling.txt");
  { std::ofstream(real) << "old\n"; }
  fs::create_symlink("real.txt", link);
  fs::create_symlink("made.txt", dangling);
  EXPECT_EQ(AtomicFile::target(link), real);
  for (const auto& [path, file] : {std::pair{link, real}, std::pair{dangling, at("made.txt")}}) {
    AtomicFile f(path);
    f.line("new");
    f.commit();
    EXPECT_TRUE(fs::is_symlink(path)) << path << ": the link stays a link";
    EXPECT_EQ(slurp(file), "new\n");
  }
}

TEST_F(Scratch, AProbeLeavesNothingAndRefusesWhatCannotBeWritten) {
  AtomicFile::probe(at("a.txt"));
  EXPECT_EQ(files(), 0u);
  EXPECT_NE(error_of([&] { AtomicFile::probe(at("absent/a.txt")); }), "");
  if (fs::exists("/proc/self")) {
    EXPECT_NE(error_of([] { AtomicFile::probe("/proc/self/fibnet.txt"); }), "");
  }
}

// The record of an input (io/provenance): SHA-256 against the standard's test vectors, and of
// the bytes the parser read, whatever the file became after.
TEST_F(Scratch, TheHashIsTheStandardsAndOfWhatWasRead) {
  const std::string f = at("abc.txt");
  { std::ofstream(f) << "abc"; }
  EXPECT_EQ(sha256_file(f), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");  // FIPS 180-2, "abc"
  { std::ofstream(f) << ""; }
  EXPECT_EQ(sha256_file(f), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  { std::ofstream(f) << "1 2\n"; }
  {
    LineReader r(f);
    std::vector<std::string> tokens;
    while (r.next(tokens)) {
    }
  }
  const std::string as_read = sha256_input(f);
  EXPECT_EQ(as_read, sha256_file(f));
  { std::ofstream(f) << "3 4\n"; }  // replaced after it was read
  EXPECT_EQ(sha256_input(f), as_read);
  EXPECT_NE(sha256_file(f), as_read);
  EXPECT_NE(error_of([&] { sha256_file(at("absent.txt")); }), "");
}

// data/groups.txt (io/values): in increasing G from the group without a matrix, one nu_m; the
// pipeline takes the first as NoAg and the last as the stiffest, so another order is refused. Its
// columns are read by the names of its "# columns =" line, in any order, with others beside them.
TEST_F(Scratch, GroupsAreInOrderOfGFromTheOneWithoutAMatrix) {
  auto groups = [&](const std::string& rows, const std::string& columns = "label G_Pa nu_m") {
    const std::string f = at("groups.txt");
    { std::ofstream(f) << "# columns = " << columns << "\n" << rows; }
    return f;
  };
  const auto ok = read_groups(groups("A 0 0.1 0\nB 110 0.1 0.125\nC 720 0.1 0.25\n", "label G_Pa nu_m agarose_percent"));
  ASSERT_EQ(ok.size(), 3u);
  EXPECT_EQ(ok[2].name, "C");
  EXPECT_EQ(ok[1].G, 110);
  const auto reordered = read_groups(groups("0.1 0 A\n0.1 110 B\n", "nu_m G_Pa label"));
  ASSERT_EQ(reordered.size(), 2u);
  EXPECT_EQ(reordered[1].name, "B");
  EXPECT_EQ(reordered[1].G, 110);
  EXPECT_EQ(reordered[1].nu, 0.1);
  const std::string f = at("groups.txt");
  EXPECT_EQ(error_of([&] { read_groups(groups("A 110 0.1\nB 0 0.1\n")); }).rfind(f + ":2: the first group must be", 0), 0u);
  EXPECT_EQ(error_of([&] { read_groups(groups("A 0 0.1\nB 720 0.1\nC 110 0.1\n")); }).rfind(f + ":4: the groups must be in increasing G_Pa", 0), 0u);
  EXPECT_EQ(error_of([&] { read_groups(groups("A 0 0.1\nB 110 0.2\n")); }).rfind(f + ":3: every group has the same nu_m", 0), 0u);
  EXPECT_EQ(error_of([&] { read_groups(groups("A 0 0.1\nA 110 0.1\n")); }), f + ":3: 'A' given twice (first on line 2)");
  EXPECT_EQ(error_of([&] { read_groups(groups("A zero 0.1\n")); }), f + ":2: G_Pa: 'zero' is not a number");
  EXPECT_EQ(error_of([&] { read_groups(groups("A 0 0.1\n", "label G nu_m")); }), f + ": no column 'G_Pa' (its columns: label G nu_m)");
  EXPECT_EQ(error_of([&] { read_groups(groups("")); }), f + ": no rows");
  { std::ofstream(f) << "A 0 0.1\n"; }
  EXPECT_EQ(error_of([&] { read_groups(f); }).rfind(f + ": no '# columns = ...' line in its header", 0), 0u);
}
