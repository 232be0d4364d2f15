// The command line every tool shares (app/cli): a value out of its range is refused with the
// flag or the config file's line and the one wording of the range (parameters.hpp), the
// command line overrides a config file, and the run's files are checked before any work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli.hpp"
#include "config.hpp"
#include "error.hpp"
#include "textio.hpp"

namespace fs = std::filesystem;
using namespace fibnet;

namespace {

struct Outcome {
  int code = -1;
  std::string err;
  double G = NAN, lambda1 = NAN;
  std::vector<std::pair<std::string, std::string>> header;  // the header's items
};

// A tool that takes G and lambda1 (fn-solve's parameters), --config and --run, run on args; named
// fn-solve, it takes the fields of a run's name that set fn-solve's options (run_key.cpp).
Outcome run(std::vector<std::string> args, const std::string& name = "fn-test") {
  Tool tool(name, name + " [options]", "a test tool");
  Outcome r;
  add_parameters(tool.options, {{"G", &r.G}, {"lambda1", &r.lambda1}});
  tool.enable_config();
  tool.enable_run();
  args.insert(args.begin(), name);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  r.code = tool.main(static_cast<int>(argv.size()), argv.data(), [&](const po::variables_map& vm) { r.header = tool.header("test", vm).items; });
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::to_string(getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST(Cli, DefaultsAreTheParameterTable) {
  const Outcome r = run({});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.G, parameter("G").value);
  EXPECT_EQ(r.lambda1, parameter("lambda1").value);
}

TEST(Cli, AValueOutOfRangeNamesTheFlagAndTheRange) {
  const Outcome r = run({"--lambda1", "1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("fn-test: --lambda1: " + parameter("lambda1").range.refusal("1"), 0), 0u) << r.err;
  EXPECT_NE(r.err.find("except 1"), std::string::npos) << r.err;
  const Outcome g = run({"--G", "-1"});
  EXPECT_EQ(g.code, 2);
  EXPECT_EQ(g.err.rfind("fn-test: --G: must be in [0, ", 0), 0u) << g.err;
  for (const char* bad : {"0x10", "nan", "1e999", "abc"}) EXPECT_EQ(run({"--G", bad}).code, 2) << bad;
}

TEST(Cli, AConfigFileErrorNamesItsLineInTheSameWords) {
  const std::string f = write("range.cfg", "# a comment\nG = 110\nlambda1 = 1\n");
  const Outcome r = run({"--config", f});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "fn-test: " + f + ":3: lambda1: " + parameter("lambda1").range.refusal("1") + "\n");
  const std::string unknown = write("unknown.cfg", "G = 110\nshear = 3\n");
  EXPECT_EQ(run({"--config", unknown}).err.rfind("fn-test: " + unknown + ":2: unknown parameter 'shear'", 0), 0u);
  const std::string twice = write("twice.cfg", "G = 110\nG = 720\n");
  EXPECT_EQ(run({"--config", twice}).err.rfind("fn-test: " + twice + ":2: ", 0), 0u);
  fs::remove(f), fs::remove(unknown), fs::remove(twice);
}

TEST(Cli, TheCommandLineOverridesTheConfigFile) {
  const std::string f = write("override.cfg", "G = 720\nlambda1 = 1.2\nconcentration = 2\n");  // another tool's too
  const Outcome fromfile = run({"--config", f});
  EXPECT_EQ(fromfile.code, 0) << fromfile.err;
  EXPECT_EQ(fromfile.G, 720);
  EXPECT_EQ(fromfile.lambda1, 1.2);
  const Outcome given = run({"--config", f, "--G", "110"});
  EXPECT_EQ(given.G, 110);
  EXPECT_EQ(given.lambda1, 1.2);
  fs::remove(f);
}

// A run's name (run_key.hpp) sets the options of its fields that are this tool's, over the config
// file and under the command line (where both set one, refused); another tool's fields are
// skipped, and the header records the options set, not the name.
TEST(Cli, ARunsNameSetsTheOptionsItsFieldsName) {
  const Outcome r = run({"--run", "s1_d120_p2.5_G110_L1.2_T1"}, "fn-solve");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.G, 110);
  EXPECT_EQ(r.lambda1, 1.2);
  auto item = [&](const Outcome& o, const std::string& key) {
    for (const auto& [k, v] : o.header)
      if (k == key) return v;
    return std::string("(absent)");
  };
  EXPECT_EQ(item(r, "param.G"), "110");
  EXPECT_EQ(item(r, "param.lambda1"), "1.2");
  EXPECT_EQ(item(r, "param.run"), "(absent)");
  // The same values given as options make the same header.
  EXPECT_EQ(run({"--G", "110", "--lambda1", "1.2"}, "fn-solve").header, r.header);
  // Another tool takes none of fn-solve's fields.
  const Outcome other = run({"--run", "s1_G110"});
  EXPECT_EQ(other.code, 0) << other.err;
  EXPECT_EQ(other.G, parameter("G").value);

  const std::string f = write("run.cfg", "G = 720\nlambda1 = 1.5\n");
  const Outcome over = run({"--config", f, "--run", "s1_G110"}, "fn-solve");
  EXPECT_EQ(over.code, 0) << over.err;
  EXPECT_EQ(over.G, 110);
  EXPECT_EQ(over.lambda1, 1.5);
  fs::remove(f);
  const Outcome both = run({"--run", "s1_G110", "--G", "5"}, "fn-solve");
  EXPECT_EQ(both.code, 2);
  EXPECT_EQ(both.err, "fn-solve: --run: the run 's1_G110' sets --G (110), which is given as well\n");
}

TEST(Cli, ARunsNameWithABadFieldIsRefused) {
  const Outcome unknown = run({"--run", "s1_q7"}, "fn-solve");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(unknown.err, "fn-solve: --run: run 's1_q7': 'q7' is no field of a run (fn-solve --help lists them)\n");
  const Outcome range = run({"--run", "s1_G-1"}, "fn-solve");
  EXPECT_EQ(range.code, 2);
  EXPECT_EQ(range.err.rfind("fn-solve: --G: must be in [0, ", 0), 0u) << range.err;
  const Outcome word = run({"--run", "s1_Gabc"}, "fn-solve");
  EXPECT_EQ(word.code, 2);
  EXPECT_EQ(word.err.rfind("fn-solve: --run: the run 's1_Gabc': ", 0), 0u) << word.err;
  const Outcome twice = run({"--run", "s1_G1_G2"}, "fn-solve");
  EXPECT_EQ(twice.code, 2);
  EXPECT_EQ(twice.err, "fn-solve: --run: run 's1_G1_G2': the field G given twice\n");
  // A field of fn-solve's whose option the tool has not: the table and the tool disagree, and
  // every solve with that field fails (exit 1) instead of running at the default.
  const Outcome missing = run({"--run", "s1_G110_t1e-6"}, "fn-solve");
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(missing.err, "fn-solve: error: run_key.cpp's field t sets fn-solve --tol, which fn-solve has not\n");
}

TEST(Cli, AnOutputThatIsAnInputIsRefusedBeforeAnyWork) {
  const std::string in = write("in.txt", "x\n");
  auto error_of = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of([&] { check_run_files({{"input", in}}, {{"output", in}}); }).rfind("--output: ", 0), 0u);
  const std::string via = (fs::path(in).parent_path() / "." / fs::path(in).filename()).string();
  EXPECT_NE(error_of([&] { check_run_files({{"input", in}}, {{"output", via}}); }), "");
  EXPECT_NE(error_of([&] { check_run_files({}, {{"output", "/dev/null"}}); }), "");
  EXPECT_EQ(error_of([&] { check_run_files({{"input", in}}, {{"output", in + ".out"}}); }), "");
  fs::remove(in);
}

// data/model.txt is the parameter table's defaults (fn-report model-config writes it): a value
// changed in one and not the other fails here, with the text it should be.
TEST(Cli, TheStudysModelFileIsTheParameterTable) {
  std::ifstream in(FIBNET_DATA_DIR "/model.txt");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), config_text()) << "data/model.txt is not the parameter table's defaults: the committed study must be the table's. "
                                        "To run the study with other values, use a variant (make variant VARIANT=NAME SET='KEY=VALUE', "
                                        "doc/variants.md); restore the file with build/bin/fn-report model-config --output data/model.txt";
  // ... and it is a config every tool reads: each value in its range.
  const Config c = read_config(FIBNET_DATA_DIR "/model.txt");
  for (const auto& e : c.entries) EXPECT_TRUE(parameter(e.name).range.contains(c.number(e))) << e.name;
  EXPECT_EQ(c.entries.size(), parameters().size() - 1);  // all but G
}

// make variant's model file: the table's text with the changed values marked, each with the
// table's default beside it; every other line the table's.
TEST(Cli, AVariantModelMarksWhatChanged) {
  const std::string v = config_text({{"B", 5}});
  EXPECT_NE(v.find("\nB                = 5       # changed (the table's: 3.8; "), std::string::npos) << v;
  std::istringstream a(config_text()), b(v);
  std::string la, lb;
  int differ = 0;
  while (std::getline(b, lb)) {
    if (lb.rfind("# A variant", 0) == 0) continue;
    ASSERT_TRUE(std::getline(a, la));
    differ += la != lb;
  }
  EXPECT_EQ(differ, 1);
  const Config c = parse_config("variant", v);
  EXPECT_EQ(c.number(*c.find("B")), 5);
  EXPECT_THROW(config_text({{"G", 1}}), std::out_of_range);
  EXPECT_THROW(config_text({{"no-such", 1}}), std::out_of_range);
}

// One check for a parameter's value wherever it is given: its name in the table, a number, in
// its range, each refusal naming where.
TEST(Cli, AParameterIsCheckedWhereverItIsGiven) {
  EXPECT_EQ(checked_parameter("--set B=5", "B", "5"), 5);
  auto error_of = [](const std::string& name, const std::string& text) {
    try {
      checked_parameter("--set x", name, text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("no-such", "1").rfind("--set x: unknown parameter 'no-such' (parameters: ", 0), 0u) << error_of("no-such", "1");
  EXPECT_EQ(error_of("B", "five").rfind("--set x: B ", 0), 0u) << error_of("B", "five");
  EXPECT_EQ(error_of("B", "-1").rfind("--set x: B: must be in ", 0), 0u) << error_of("B", "-1");
  EXPECT_EQ(error_of("B", "nan").rfind("--set x: B", 0), 0u);
}
