// What a body contributes to an assembly: its DOFs, its constant mass matrix,
// its internal (modal) stiffness and damping, gravity, and the small-angle
// kinematics of any point on it. Built once at assembly from ParameterValues;
// the force kernel never sees this type (it reads the compiled flat arrays).
//
// A body declares its freedoms (BodyDof): a name, a kind (dof_kind.hpp: a
// translation along an axis, a rotation about one, or a modal coordinate with
// its shape reference; the unit follows from it) and a mode shape, i.e.
// how a unit value of the DOF moves a point along +z and +y as a function of the
// point's offset from the body origin. BodyModel::point only sums those shapes,
// so a body with new mode shapes is a new component (components/bodies/), with
// no change here or in core/. The rigid-body shapes shared by the built-in
// bodies are in components/bodies/dof_shapes.hpp.
//
// Car frame (docs/assembly-format.md): x forward (toward the lead truck), y to
// the left, z up, origin at the car centre on top of rail. Rotations follow the
// right-hand rule: pitch about +y (positive lowers the front), roll about +x
// (positive lowers the right side). The listing's pitch and roll have the
// opposite signs (front up, right side up); tests/framework maps them.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "components/bodies/dof_kind.hpp"

namespace railcar {

/// A point's displacement along one axis as coefficients on the body's DOFs:
/// u = sum_k coeff[k] * q[dof[k]] (dof = index local to the body).
struct AxisCoefficients {
  std::vector<int> dof;
  std::vector<double> coeff;
  void add(int local_dof, double c) {
    dof.push_back(local_dof);
    coeff.push_back(c);
  }
};

struct PointKinematics {
  AxisCoefficients vertical;  // along +z
  AxisCoefficients lateral;   // along +y
};

/// Displacement of a point per unit DOF along one axis, given the point's offset
/// (dx, dy, dz) = p - origin [m]. An exact 0 means the DOF does not move the
/// point along that axis (no term is emitted).
using ModeShape = std::function<double(const Eigen::Vector3d& offset)>;

/// One freedom of a body, as the body component declares it.
struct BodyDof {
  std::string name;   // "vertical", "roll", "bending_2": the DOF is `<body>.<name>` (a label only)
  DofKind kind;       // what the DOF is; every meaning is read from here, not from the name
  ModeShape vertical; // u_z per unit DOF; empty: none
  ModeShape lateral;  // u_y per unit DOF; empty: none
  const char* unit() const { return kind.unit(); }
};

struct BodyModel {
  std::vector<BodyDof> dofs;           // declared freedoms, in the body's DOF order
  std::vector<std::string> dof_names;  // dofs[i].name (kept for the assembler's DOF names)
  Eigen::Vector3d origin;              // reference point in the car frame [m]
  Eigen::MatrixXd mass;                // consistent mass matrix on the body's DOFs
  /// Entries of `mass` that `listing` numerics moves to the right-hand side with
  /// the previous evaluation's accelerations (bounce/bending coupling, eq. 3.3.13).
  Eigen::MatrixXd lagged_mass;
  Eigen::VectorXd stiffness;          // internal modal stiffness per DOF (diagonal)
  Eigen::VectorXd damping;            // internal modal damping per DOF (diagonal)
  Eigen::VectorXd gravity_mass;       // m on each DOF that gravity pulls down (-m g)
  /// Stiffness per unit gravity on each DOF: the assembler adds g times this to
  /// `stiffness` (the carbody's -M_C h in roll and pitch, gravity_stiffness option).
  Eigen::VectorXd gravity_stiffness;
  /// Factor on connector generalised forces per DOF (1 except the listing's
  /// torsion equation, which lacks the 1/2 of its kinematics: see carbody).
  Eigen::VectorXd load_scale;

  int size() const { return static_cast<int>(dofs.size()); }
  /// Local index of the DOF declared as `name`, -1 if the body has none.
  int dof_index(const std::string& name) const;

  /// Small-angle kinematics of the point p (car frame): along each axis, the
  /// sum over the declared DOFs of shape(p - origin) q, in DOF order; DOFs whose
  /// shape is absent or exactly 0 at p are left out (they cost kernel time and
  /// add nothing).
  PointKinematics point(const Eigen::Vector3d& p) const;
};

/// A body with the given DOFs, zero matrices of the right size, load_scale 1.
BodyModel make_body(std::vector<BodyDof> dofs, const Eigen::Vector3d& origin);

}  // namespace railcar
