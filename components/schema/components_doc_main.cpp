// Prints docs/components.md: railcar_components_doc > docs/components.md;
// with --metric-roles, docs/metrics.md's generated role tables (the text between its markers).
#include <cstdio>
#include <cstring>

#include "components/schema/components_doc.hpp"

int main(int argc, char** argv) {
  const bool roles = argc == 2 && std::strcmp(argv[1], "--metric-roles") == 0;
  std::fputs((roles ? railcar::metric_roles_markdown() : railcar::components_markdown()).c_str(), stdout);
  return 0;
}
