// Replays the fuzzer's corpus and crashers (tests/fuzz/) through the network parser: each input
// is accepted or rejected with InputError, never anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "error.hpp"
#include "network.hpp"

#ifndef FIBNET_FUZZ_DIR
#error "FIBNET_FUZZ_DIR must name tests/fuzz"
#endif

namespace {

TEST(FuzzCorpus, EveryInputIsAcceptedOrRejectedCleanly) {
  int inputs = 0, rejected = 0;
  for (const char* sub : {"corpus", "crashers"}) {
    const std::filesystem::path dir = std::filesystem::path(FIBNET_FUZZ_DIR) / sub;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      ++inputs;
      try {
        fibnet::validate_rve(fibnet::parse_network(entry.path().string(), text.str()));
      } catch (const fibnet::InputError& e) {
        ++rejected;
        EXPECT_NE(std::string(e.what()).find(entry.path().string()), std::string::npos) << "message names the input: " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": " << e.what();
      }
    }
  }
  EXPECT_GT(inputs, 10) << "the corpus is missing";
  EXPECT_GT(rejected, 0);
}

}  // namespace
