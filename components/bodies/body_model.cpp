#include "components/bodies/body_model.hpp"

#include <cmath>
#include <numbers>

namespace railcar {

BodyModel make_body(const std::vector<std::string>& dof_names, const Eigen::Vector3d& origin) {
  BodyModel b;
  const int n = static_cast<int>(dof_names.size());
  b.dof_names = dof_names;
  b.origin = origin;
  b.mass = Eigen::MatrixXd::Zero(n, n);
  b.lagged_mass = Eigen::MatrixXd::Zero(n, n);
  b.stiffness = Eigen::VectorXd::Zero(n);
  b.damping = Eigen::VectorXd::Zero(n);
  b.gravity_mass = Eigen::VectorXd::Zero(n);
  b.gravity_stiffness = Eigen::VectorXd::Zero(n);
  b.load_scale = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i) {
    if (dof_names[i] == "vertical") b.vertical = i;
    if (dof_names[i] == "lateral") b.lateral = i;
    if (dof_names[i] == "pitch") b.pitch = i;
    if (dof_names[i] == "roll") b.roll = i;
    if (dof_names[i] == "bending") b.bending = i;
    if (dof_names[i] == "torsion") b.torsion = i;
  }
  return b;
}

PointKinematics BodyModel::point(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d r = p - origin;
  PointKinematics k;
  // Zero coefficients are left out: they cost kernel time and add nothing.
  if (vertical >= 0) k.vertical.add(vertical, 1.0);
  if (pitch >= 0 && r.x() != 0.0) k.vertical.add(pitch, -r.x());
  if (roll >= 0 && r.y() != 0.0) k.vertical.add(roll, r.y());
  if (bending >= 0) {
    // cos(pi/2) is 6e-17, not 0: a point over a centreplate (the mode's node)
    // is given an exact zero, as the listing's equations have.
    const double shape = std::cos(std::numbers::pi * r.x() / mode_length);
    if (std::abs(shape) > 1e-12) k.vertical.add(bending, shape);
  }
  if (torsion >= 0 && r.y() != 0.0 && r.x() != 0.0) k.vertical.add(torsion, r.y() * (r.x() / mode_length));
  if (lateral >= 0) k.lateral.add(lateral, 1.0);
  if (roll >= 0 && r.z() != 0.0) k.lateral.add(roll, -r.z());
  if (torsion >= 0 && r.z() != 0.0 && r.x() != 0.0) k.lateral.add(torsion, -r.z() * (r.x() / mode_length));
  return k;
}

}  // namespace railcar
