// Prints docs/components.md: railcar_components_doc > docs/components.md
#include <cstdio>

#include "components/schema/components_doc.hpp"

int main() {
  std::fputs(railcar::components_markdown().c_str(), stdout);
  return 0;
}
