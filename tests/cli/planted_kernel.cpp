// A library another user plants in a kernel cache (kernel_cache_test.cpp):
// loading it runs this constructor, which creates the file named by
// RAILCAR_TEST_PLANTED_MARKER. railcar must never load it; the test looks for the file.
#include <cstdio>
#include <cstdlib>

__attribute__((constructor)) static void planted_code_runs() {
  if (const char* marker = std::getenv("RAILCAR_TEST_PLANTED_MARKER"))
    if (std::FILE* f = std::fopen(marker, "w")) std::fclose(f);
}
