// Replays every reader's fuzzing corpus and crashers (tests/fuzz/<reader>/): each input is
// accepted or rejected with an InputError that names it, never anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fuzz_readers.hpp"

#ifndef FIBNET_FUZZ_DIR
#error "FIBNET_FUZZ_DIR must name tests/fuzz"
#endif

namespace {

class FuzzCorpus : public ::testing::TestWithParam<fibnet::fuzz::Reader> {};

TEST_P(FuzzCorpus, EveryInputIsAcceptedOrRejectedCleanly) {
  const fibnet::fuzz::Reader reader = GetParam();
  int inputs = 0, accepted = 0, rejected = 0;
  for (const char* sub : {"corpus", "crashers"}) {
    const std::filesystem::path dir = std::filesystem::path(FIBNET_FUZZ_DIR) / reader.name / sub;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      ++inputs;
      try {
        reader.read(entry.path().string(), text.str());
        ++accepted;
      } catch (const fibnet::InputError& e) {
        ++rejected;
        EXPECT_NE(std::string(e.what()).find(entry.path().string()), std::string::npos) << "message names the input: " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": " << e.what();
      }
    }
  }
  EXPECT_GE(inputs, 5) << "the corpus of " << reader.name << " is missing";
  EXPECT_GT(accepted, 0) << "no valid input in the corpus of " << reader.name;
  EXPECT_GT(rejected, 0) << "no invalid input in the corpus of " << reader.name;
}

// The folders are the readers (CMake and make fuzz take the list from the folders).
TEST(FuzzCorpus, AFolderPerReader) {
  std::set<std::string> folders, names;
  for (const auto& entry : std::filesystem::directory_iterator(FIBNET_FUZZ_DIR))
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  for (const auto& r : fibnet::fuzz::readers()) names.insert(r.name);
  EXPECT_EQ(folders, names);
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzCorpus, ::testing::ValuesIn(fibnet::fuzz::readers()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
