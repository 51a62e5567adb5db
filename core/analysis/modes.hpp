// Linear analysis about the static equilibrium (docs/model.md, "Static
// equilibrium and modes"): M qdd_i + C qd_i + K q_i = 0 in the independent
// DOFs, with K = -dQ_i/dq_i and C = -dQ_i/dqd_i by central differences of
// railcar::derivative and M the reduced mass of the Model (plus, for listing
// numerics, the lagged bounce/bending coupling). Contacts stay as they are at
// rest: elements open at rest are switched off in the copy that is
// differentiated. Friction wedges are either locked (the slider spring K_F
// acts, its memory giving the rest force) or sliding (a constant force, no
// stiffness). Eigenvalues of the first-order form give natural frequencies
// |lambda| / 2 pi, damping ratios -Re(lambda) / |lambda| and mode shapes.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "core/analysis/static_equilibrium.hpp"

namespace railcar {

enum class FrictionLinearisation { locked, sliding };

struct ModalOptions {
  // Sliding by default (issue #14): locked, the wedges' K_F = 1e9 N/m springs
  // stand in series with the nests and hide the suspension (a 30 % stiffer
  // nest leaves the modes as they were); sliding is the small-amplitude motion
  // of a car whose wedges slip, the suspension's own springs acting.
  FrictionLinearisation friction = FrictionLinearisation::sliding;
  bool damping = true;          // false: C = 0 (undamped modes)
  double position_step = 1e-8;  // [m or rad], central differences
  double rate_step = 1e-6;      // [m/s or rad/s]
  EquilibriumOptions equilibrium;
};

struct LinearModel {
  Eigen::MatrixXd M, C, K;              // on the independent DOFs
  std::vector<std::string> dof_names;   // independent DOFs
  std::vector<std::string> notes;       // e.g. elements switched off, Stucki dampers at v = 0
};

struct DofShare {
  std::string dof;
  double fraction;  // share of the mode's kinetic energy, sum M_jj |phi_j|^2
};

struct Mode {
  std::complex<double> eigenvalue;  // lambda [1/s]
  bool oscillatory = true;          // false: a real eigenvalue (overdamped or rigid)
  double frequency = 0.0;           // natural frequency |lambda| / 2 pi [Hz]
  double damped_frequency = 0.0;    // Im(lambda) / 2 pi [Hz]
  double damping_ratio = 0.0;       // -Re(lambda) / |lambda|
  std::string name;                 // "carbody bounce", "lower-centre roll", "bolster roll", ...
  std::vector<DofShare> dominant;   // fractions >= 5 %, largest first
  Eigen::VectorXcd shape;           // positions in the independent DOFs, largest entry 1
};

/// Linearises m about the rest state r (r.found must hold).
LinearModel linearise(const Model& m, const EquilibriumResult& r, const ModalOptions& o);

/// Modes of a linear model, oscillatory ones (one per conjugate pair) by
/// frequency, then the real eigenvalues.
std::vector<Mode> modes_of(const LinearModel& lin, const Model& m);

struct ModalResult {
  EquilibriumResult equilibrium;
  LinearModel linear;
  std::vector<Mode> modes;  // empty if there is no equilibrium
};

ModalResult modal_analysis(const Model& m, const ModalOptions& o = {});

/// The mode table: frequency, damping ratio, name, dominant DOFs with fractions.
std::string modes_report(const ModalResult& r);

}  // namespace railcar
