// A run's name (io/run_key): each field the key of the table that begins it (no key begins
// another, so that a name reads one way), a flag's value exactly its own, and a name with a field
// that is no key's, an empty value or a key given twice refused with the run and the field.
#include <gtest/gtest.h>

#include "error.hpp"
#include "run_key.hpp"

using namespace fibnet;

TEST(RunKey, ReadsEachFieldByItsKey) {
  const RunKey k("s1_d120_p2.5_bcper_T1_N2_G0_nu0.1_t1e-6_k4_a0.5_r3");
  EXPECT_EQ(k.value("s"), "1");
  EXPECT_EQ(k.value("d"), "120");
  EXPECT_EQ(k.number("p"), 2.5);
  EXPECT_EQ(k.value("bc"), "per");
  EXPECT_EQ(k.value("T"), "1");
  EXPECT_EQ(k.value("N"), "2");  // N (renumber) and nu (the matrix): keys by case
  EXPECT_EQ(k.value("nu"), "0.1");
  EXPECT_EQ(k.number("t"), 1e-6);
  EXPECT_EQ(k.value("k"), "4");
  EXPECT_EQ(k.number("a"), 0.5);
  EXPECT_EQ(k.value("r"), "3");
  EXPECT_FALSE(k.has("E"));
  EXPECT_EQ(k.value("E"), std::nullopt);
  EXPECT_EQ(k.number("E"), std::nullopt);
  ASSERT_EQ(k.fields().size(), 12u);
  EXPECT_EQ(k.fields()[8].field->option, "tol");
  EXPECT_EQ(k.fields()[7].field->option, "nu-m");
}

TEST(RunKey, FlagsAndWords) {
  const RunKey k("s1_d120_p2.5_G10_nu0.1_cont");
  EXPECT_TRUE(k.has("cont"));
  EXPECT_EQ(k.value("cont"), "");
  EXPECT_EQ(RunKey("s1_d120_Cdelaunay").value("C"), "delaunay");
  EXPECT_THROW(RunKey("s1_bcfree"), InputError);  // bc is per or absent
  EXPECT_THROW(RunKey("s1_contx"), InputError);
}

TEST(RunKey, WithoutAFieldIsTheRestInOrder) {
  EXPECT_EQ(RunKey("s1_B30_L2_G100").without("G"), "s1_B30_L2");
  EXPECT_EQ(RunKey("s1_G100_B30").without("G"), "s1_B30");
  EXPECT_EQ(RunKey("s1_B30").without("G"), "s1_B30");
}

std::string number_message(const std::string& name) {
  try {
    RunKey(name, "").number("a");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(RunKey, RefusesWhatIsNoRun) {
  auto message = [](const std::string& name) {
    try {
      RunKey k(name);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("c1_B30_G100"), "run 'c1_B30_G100': 'c1' is no field of a run (fn-solve --help lists them)");
  EXPECT_EQ(message("s1__G1"), "run 's1__G1': '' is no field of a run (fn-solve --help lists them)");
  EXPECT_EQ(message("s1_G"), "run 's1_G': 'G' is no field of a run (fn-solve --help lists them)");
  EXPECT_EQ(message("s1_G1_s2"), "run 's1_G1_s2': the field s given twice");
  EXPECT_EQ(message(""), "run '': an empty name");
  EXPECT_THROW(RunKey("s1_ax").number("a"), InputError);
  EXPECT_THROW(RunKey("s1_anan").number("a"), InputError);
  EXPECT_EQ(number_message("s1_a0x10").rfind("run 's1_a0x10': the field a ('0x10') ", 0), 0u);  // decimals only, as the config files'
  EXPECT_EQ(message("s1_G1_q2").rfind("run 's1_G1_q2': 'q2'", 0), 0u);
  try {
    run_key("runs.tsv:4", "s1_q2");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "runs.tsv:4: run 's1_q2': 'q2' is no field of a run (fn-solve --help lists them)");
  }
}

TEST(RunKey, NoKeyBeginsAnotherAndEachNamesItsToolsOption) {
  const auto& fields = run_fields();
  for (const auto& a : fields) {
    for (const auto& b : fields) {
      if (&a != &b) {
        EXPECT_NE(b.key.rfind(a.key, 0), 0u) << a.key << " begins " << b.key;
      }
    }
    // A field sets one tool's option, or none.
    EXPECT_EQ(a.tool.empty(), a.option.empty()) << a.key;
    if (!a.tool.empty()) {
      EXPECT_TRUE(a.tool == "fn-generate" || a.tool == "fn-prestretch" || a.tool == "fn-solve") << a.key;
    }
  }
}

TEST(RunKey, EveryKeyIsReadBackAndHasAMeaning) {
  // Each field of the table, given alone with a value it takes, is read as itself: no key is
  // hidden by a longer one that begins the same.
  for (const auto& f : run_fields()) {
    EXPECT_FALSE(f.meaning.empty()) << f.key;
    const std::string v = f.values.empty() ? "7" : f.values[0];
    const RunKey k(f.key + v);
    ASSERT_EQ(k.fields().size(), 1u) << f.key;
    EXPECT_EQ(k.fields()[0].field, &f) << f.key;
    EXPECT_EQ(k.value(f.key), v);
  }
  EXPECT_NE(run_fields_help().find("fn-solve --tol"), std::string::npos);
}
