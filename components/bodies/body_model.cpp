#include "components/bodies/body_model.hpp"

namespace railcar {

BodyModel make_body(std::vector<BodyDof> dofs, const Eigen::Vector3d& origin) {
  BodyModel b;
  const int n = static_cast<int>(dofs.size());
  for (const auto& d : dofs) b.dof_names.push_back(d.name);
  b.dofs = std::move(dofs);
  b.origin = origin;
  b.mass = Eigen::MatrixXd::Zero(n, n);
  b.lagged_mass = Eigen::MatrixXd::Zero(n, n);
  b.stiffness = Eigen::VectorXd::Zero(n);
  b.damping = Eigen::VectorXd::Zero(n);
  b.gravity_mass = Eigen::VectorXd::Zero(n);
  b.gravity_stiffness = Eigen::VectorXd::Zero(n);
  b.load_scale = Eigen::VectorXd::Ones(n);
  return b;
}

int BodyModel::dof_index(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (dofs[i].name == name) return i;
  return -1;
}

PointKinematics BodyModel::point(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d r = p - origin;
  PointKinematics k;
  for (int i = 0; i < size(); ++i)
    if (dofs[i].vertical)
      if (const double c = dofs[i].vertical(r); c != 0.0) k.vertical.add(i, c);
  for (int i = 0; i < size(); ++i)
    if (dofs[i].lateral)
      if (const double c = dofs[i].lateral(r); c != 0.0) k.lateral.add(i, c);
  return k;
}

}  // namespace railcar
