// Flexible carbody (thesis 3.3, eqs. 3.3.1-3.3.13, 3.7.1-3.7.6): rigid
// vertical, lateral, pitch and roll, plus the first bending mode q (vertical
// shape cos(pi x / L_cen)) and the first torsion mode r (roll angle r x / L_cen).
// Its `position` is the car centre on the centreplate plane; the centre of
// gravity is cg_height above it (listing LCGCAR).
#pragma once

#include "components/bodies/body_model.hpp"
#include "components/schema/parameter_spec.hpp"

namespace railcar {

const ComponentSchema& flexible_carbody_schema();
BodyModel build_flexible_carbody(const ParameterValues& v, const Eigen::Vector3d& position);

namespace carbody {
/// The flexible carbody's DOFs (vertical, lateral, pitch, roll, bending,
/// torsion: local 0..5) followed by `modes`, everything of the six filled in.
BodyModel flexible_part(const ParameterValues& v, const Eigen::Vector3d& position, std::vector<BodyDof> modes);
}  // namespace carbody

}  // namespace railcar
