// libFuzzer target: railcar::fuzz::plot_inputs (fuzz_entries.hpp). Built with -DRAILCAR_FUZZ=ON.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  railcar::fuzz::plot_inputs(data, size);
  return 0;
}
