// docs/components.md, generated from the registration table (the schema is the
// single source: tests/components/components_doc_test.cpp checks the file).
#pragma once

#include <string>

namespace railcar {

std::string components_markdown();

/// docs/metrics.md's tables of the metric roles and report groups and the laws
/// that declare each (connector_law.hpp, declared_meaning.hpp): the text between
/// the page's two `metric roles` markers (railcar_components_doc --metric-roles).
std::string metric_roles_markdown();

}  // namespace railcar
