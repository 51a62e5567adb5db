// libFuzzer target: railcar::fuzz::assembly_text (fuzz_entries.hpp). Built with -DRAILCAR_FUZZ=ON.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  railcar::fuzz::assembly_text(data, size);
  return 0;
}
