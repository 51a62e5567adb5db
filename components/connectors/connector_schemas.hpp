// Parameter schemas of the connector types (one declaration per type; the
// force laws are the inline functions in the neighbouring headers).
#pragma once

#include "components/schema/parameter_spec.hpp"

namespace railcar {

const ComponentSchema& linear_spring_schema();
const ComponentSchema& viscous_damper_schema();
const ComponentSchema& clearance_spring_schema();
const ComponentSchema& slider_friction_schema();
const ComponentSchema& stucki_damper_schema();
const ComponentSchema& wheel_rail_contact_schema();
const ComponentSchema& centreplate_schema();
const ComponentSchema& sidebearer_schema();
const ComponentSchema& constant_contact_sidebearer_schema();

}  // namespace railcar
