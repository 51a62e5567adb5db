#include "components/registry.hpp"

#include "components/bodies/flexible_carbody.hpp"
#include "components/bodies/flexible_carbody_2b.hpp"
#include "components/bodies/rigid_carbody.hpp"
#include "components/bodies/rigid_bodies.hpp"
#include "components/connectors/connector_schemas.hpp"

namespace railcar {

const std::vector<RegistryEntry>& component_registry() {
  static const std::vector<RegistryEntry> table = {
      {&flexible_carbody_schema(), &build_flexible_carbody},
      {&flexible_carbody_2b_schema(), &build_flexible_carbody_2b},
      {&rigid_carbody_schema(), &build_rigid_carbody},
      {&bolster_schema(), &build_bolster},
      {&sideframe_schema(), &build_sideframe},
      {&wheelset_schema(), &build_wheelset},
      {&linear_spring_schema(), nullptr, ConnectorType::linear_spring},
      {&viscous_damper_schema(), nullptr, ConnectorType::viscous_damper},
      {&clearance_spring_schema(), nullptr, ConnectorType::clearance_spring},
      {&slider_friction_schema(), nullptr, ConnectorType::slider_friction},
      {&stucki_damper_schema(), nullptr, ConnectorType::stucki_damper},
      {&wheel_rail_contact_schema(), nullptr, ConnectorType::wheel_rail_contact},
      {&centreplate_schema(), nullptr, ConnectorType::centreplate},
      {&sidebearer_schema(), nullptr, ConnectorType::sidebearer},
      {&constant_contact_sidebearer_schema(), nullptr, ConnectorType::constant_contact_sidebearer},
      {&sideframe_on_wheelsets_schema(), nullptr, ConnectorType::count, ConstraintType::sideframe_on_wheelsets,
       &sideframe_on_wheelsets},
  };
  return table;
}

const RegistryEntry* find_component(const std::string& type) {
  for (const auto& e : component_registry())
    if (e.schema->type == type) return &e;
  return nullptr;
}

const ComponentSchema& connector_schema(ConnectorType t) {
  for (const auto& e : component_registry())
    if (e.schema->kind == ComponentKind::connector && e.connector == t) return *e.schema;
  static const ComponentSchema none{"?", ComponentKind::connector, "", {}};
  return none;
}

}  // namespace railcar
