// The one explicit registration table of component types (no self-registration,
// no if/else chain of names elsewhere). The loader validates against it, the
// assembler builds from it, tools/docs generate docs/components.md from it.
#pragma once

#include <string>
#include <vector>

#include "components/bodies/body_model.hpp"
#include "components/connectors/connector_types.hpp"
#include "components/constraints/sideframe_on_wheelsets.hpp"
#include "components/schema/parameter_spec.hpp"

namespace railcar {

/// Constraint types: sideframe_on_wheelsets (listing V(26)..V(40)).
enum class ConstraintType : int { sideframe_on_wheelsets };

using BodyBuilder = BodyModel (*)(const ParameterValues&, const Eigen::Vector3d&);
/// A constraint's rows of T: the subject body's DOFs over the full DOFs of the
/// bodies it is tied to (components/constraints/).
using ConstraintBuilder = ConstraintRows (*)(const PlacedBody& subject, const std::vector<PlacedBody>& on, int nq);

struct RegistryEntry {
  const ComponentSchema* schema;
  BodyBuilder build_body = nullptr;                    // bodies
  ConnectorType connector = ConnectorType::count;      // connectors
  ConstraintType constraint = ConstraintType::sideframe_on_wheelsets;  // constraints
  ConstraintBuilder build_constraint = nullptr;                        // constraints
  // Constraints: the body role (components/bodies/body_role.hpp) its subject and
  // each body it is tied to must have; the loader refuses any other body.
  const char* subject_role = nullptr;
  const char* on_role = nullptr;
};

/// All registered types, bodies first, then connectors, then constraints.
const std::vector<RegistryEntry>& component_registry();
/// nullptr if `type` is not registered.
const RegistryEntry* find_component(const std::string& type);
/// Schema of a connector type (for messages and docs).
const ComponentSchema& connector_schema(ConnectorType t);

}  // namespace railcar
