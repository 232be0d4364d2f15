// libFuzzer target: the network parser and the RVE checks must, on any input, either accept it
// or throw InputError; anything else (a crash, another exception, a sanitizer report) is a bug.
// Built by `make fuzz` (clang, -fsanitize=fuzzer,address); its corpus and any crashers are
// replayed by test_fuzz_corpus in every `make test`.
#include <cstddef>
#include <cstdint>
#include <string>

#include "error.hpp"
#include "network.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const fibnet::Network net = fibnet::parse_network("fuzz", std::string(reinterpret_cast<const char*>(data), size));
    fibnet::validate_rve(net);
  } catch (const fibnet::InputError&) {
  }
  return 0;
}
