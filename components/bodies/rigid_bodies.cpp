#include "components/bodies/rigid_bodies.hpp"

#include "components/bodies/dof_shapes.hpp"
#include "components/bodies/body_role.hpp"
#include "components/schema/physical_bounds.hpp"

namespace railcar {

using namespace bounds;

namespace {
// A rigid body whose first DOF is "vertical" (mass m, pulled down by gravity)
// and whose other DOFs are translations (mass m) or rotations (inertia), as their kinds declare.
BodyModel rigid(std::vector<BodyDof> dofs, const Eigen::Vector3d& position, double mass, double inertia) {
  BodyModel b = make_body(std::move(dofs), position);
  for (int i = 0; i < b.size(); ++i) b.mass(i, i) = b.dofs[i].kind.motion == DofKind::Motion::rotation ? inertia : mass;
  b.gravity_mass(0) = mass;
  return b;
}
}  // namespace

const ComponentSchema& bolster_schema() {
  static const ComponentSchema s{"bolster",
                                 ComponentKind::body,
                                 "Truck bolster: vertical, lateral, roll (eqs. 3.7.7-3.7.12).",
                                 {required("mass", "kg", kMinPositive, kMaxMass, "bolster mass M_B (listing MB)"),
                                  required("roll_inertia", "kg m^2", kMinPositive, kMaxInertia, "roll inertia I_B (listing IB)")},
                                 ConnectorAxes::vertical_or_lateral,
                                 {role_choice("bolster")}};
  return s;
}
BodyModel build_bolster(const ParameterValues& v, const Eigen::Vector3d& position) {
  return rigid({dof_shapes::vertical(), dof_shapes::lateral(), dof_shapes::roll()}, position, v.at("mass"), v.at("roll_inertia"));
}

const ComponentSchema& sideframe_schema() {
  static const ComponentSchema s{
      "sideframe",
      ComponentKind::body,
      "Truck sideframe: vertical, pitch. In the listing it is tied to its wheelsets (constraint "
      "sideframe_on_wheelsets); with pedestal springs it moves on its own.",
      {required("mass", "kg", kMinPositive, kMaxMass, "sideframe mass M_S (listing MS)"),
       required("pitch_inertia", "kg m^2", kMinPositive, kMaxInertia, "pitch inertia I_S (listing IS)")},
      ConnectorAxes::vertical_or_lateral,
      {role_choice("sideframe")}};
  return s;
}
BodyModel build_sideframe(const ParameterValues& v, const Eigen::Vector3d& position) {
  return rigid({dof_shapes::vertical(), dof_shapes::pitch()}, position, v.at("mass"), v.at("pitch_inertia"));
}

const ComponentSchema& wheelset_schema() {
  static const ComponentSchema s{"wheelset",
                                 ComponentKind::body,
                                 "Wheelset: vertical, roll (eqs. 3.7.21-3.7.28).",
                                 {required("mass", "kg", kMinPositive, kMaxMass, "wheelset mass M_W (listing MW)"),
                                  required("roll_inertia", "kg m^2", kMinPositive, kMaxInertia, "roll inertia I_W (listing IW)")},
                                 ConnectorAxes::vertical_or_lateral,
                                 {role_choice("wheelset")}};
  return s;
}
BodyModel build_wheelset(const ParameterValues& v, const Eigen::Vector3d& position) {
  return rigid({dof_shapes::vertical(), dof_shapes::roll()}, position, v.at("mass"), v.at("roll_inertia"));
}

}  // namespace railcar
