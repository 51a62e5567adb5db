// The truck's rigid bodies (thesis 3.7): bolster (vertical, lateral, roll),
// sideframe (vertical, pitch), wheelset (vertical, roll). `position` is the
// centre of gravity in the car frame.
#pragma once

#include "components/bodies/body_model.hpp"
#include "components/schema/parameter_spec.hpp"

namespace railcar {

const ComponentSchema& bolster_schema();
BodyModel build_bolster(const ParameterValues& v, const Eigen::Vector3d& position);

const ComponentSchema& sideframe_schema();
BodyModel build_sideframe(const ParameterValues& v, const Eigen::Vector3d& position);

const ComponentSchema& wheelset_schema();
BodyModel build_wheelset(const ParameterValues& v, const Eigen::Vector3d& position);

}  // namespace railcar
