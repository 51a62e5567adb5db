// libFuzzer target: railcar::fuzz::out_folder (fuzz_entries.hpp). Built with -DRAILCAR_FUZZ=ON.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  railcar::fuzz::out_folder(data, size);
  return 0;
}
