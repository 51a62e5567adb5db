// What a body contributes to an assembly: its DOFs, its constant mass matrix,
// its internal (modal) stiffness and damping, gravity, and the small-angle
// kinematics of any point on it. Built once at assembly from ParameterValues;
// the force kernel never sees this type (it reads the compiled flat arrays).
//
// Car frame (docs/assembly-format.md): x forward (toward the lead truck), y to
// the left, z up, origin at the car centre on top of rail. Rotations follow the
// right-hand rule: pitch about +y (positive lowers the front), roll about +x
// (positive lowers the right side). The listing's pitch and roll have the
// opposite signs (front up, right side up); tests/framework maps them.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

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

struct BodyModel {
  std::vector<std::string> dof_names;  // e.g. {"vertical", "lateral", "roll"}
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
  /// Local index of the DOF used for the kinematic quantity: -1 if absent.
  int vertical = -1, lateral = -1, pitch = -1, roll = -1;
  /// Carbody modes: first bending (shape cos(pi x / mode_length)) and first
  /// torsion (roll angle r x / mode_length), x measured from `origin`.
  int bending = -1, torsion = -1;
  double mode_length = 0.0;

  int size() const { return static_cast<int>(dof_names.size()); }

  /// Small-angle kinematics of the point p (car frame), offsets
  /// (dx, dy, dz) = p - origin, roll angle at dx: phi + r dx / L (torsion r):
  ///   vertical: u_z = z - dx theta + dy (phi + r dx / L) + cos(pi dx / L) q
  ///   lateral:  u_y = y - dz (phi + r dx / L)
  /// with theta pitch about +y, phi roll about +x, q bending; terms of DOFs the
  /// body lacks are absent.
  PointKinematics point(const Eigen::Vector3d& p) const;
};

/// A body with the given DOF names, zero matrices of the right size, load_scale 1.
BodyModel make_body(const std::vector<std::string>& dof_names, const Eigen::Vector3d& origin);

}  // namespace railcar
