// libFuzzer target for one reader (fuzz_readers.hpp), chosen at build time by FIBNET_FUZZ_READER
// (make fuzz builds fuzz_points, fuzz_network, fuzz_solution, fuzz_summary, fuzz_stats).
#include <cstddef>
#include <cstdint>

#include "fuzz_readers.hpp"

#ifndef FIBNET_FUZZ_READER
#error "FIBNET_FUZZ_READER must name a reader"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    fibnet::fuzz::FIBNET_FUZZ_READER("fuzz", std::string(reinterpret_cast<const char*>(data), size));
  } catch (const fibnet::InputError&) {
  }
  return 0;
}
