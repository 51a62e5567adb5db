// libFuzzer target: railcar::fuzz::track_params (fuzz_entries.hpp). Built with -DRAILCAR_FUZZ=ON.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  railcar::fuzz::track_params(data, size);
  return 0;
}
