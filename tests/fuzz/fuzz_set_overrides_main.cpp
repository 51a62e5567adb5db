// libFuzzer target: railcar::fuzz::set_overrides (fuzz_entries.hpp). Built with -DRAILCAR_FUZZ=ON.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  railcar::fuzz::set_overrides(data, size);
  return 0;
}
