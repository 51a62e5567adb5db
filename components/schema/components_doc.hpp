// docs/components.md, generated from the registration table (the schema is the
// single source: tests/components/components_doc_test.cpp checks the file).
#pragma once

#include <string>

namespace railcar {

std::string components_markdown();

}  // namespace railcar
