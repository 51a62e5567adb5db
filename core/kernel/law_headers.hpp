// The connector law headers (components/connectors/*.hpp), embedded in the
// library at build time (cmake/embed_law_headers.cmake): the compiled kernel
// writes them into its cache folder and compiles its generated unit against
// them, so the generated kernel calls the same law functions as the generic
// one without needing the source tree at run time.
#pragma once

#include <string>
#include <vector>

namespace railcar {

struct EmbeddedHeader {
  const char* path;  // relative to the source root, e.g. "components/connectors/linear_spring.hpp"
  const char* text;
};

const std::vector<EmbeddedHeader>& law_headers();

}  // namespace railcar
