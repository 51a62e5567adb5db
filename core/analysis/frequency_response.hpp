// Frequency response of the linear model about rest (docs/model.md, "Frequency
// response"): for a harmonic rail input z_rail = Re(u e^{i w t}) on the
// wheel/rail contacts, M q'' + C q' + K q = B_z z_rail + B_v z_rail', so
//   q(w) = H(i w) u,  H(i w) = (-w^2 M + i w C + K)^-1 (B_z + i w B_v) p,
// with M, C, K from linearise() (modes.hpp) and B_z = dQ_i/dz_rail,
// B_v = dQ_i/dzd_rail (central differences of the kernel's forces, exact: the
// contact force K_rail d + C_rail v is linear while the wheel is on the rail),
// p the pattern of the input over the rail channels. Every axle gets the input
// in phase (a car shaken in place); the travelling input's axle lags are left out.
//
// Patterns: `vertical`, both rails of every axle up by u [m] (bounce input);
// `crosslevel`, the left rail up by u/2 and the right rail down by u/2, a
// crosslevel u [m] (roll input; positive roll lowers the right side, so a
// positive crosslevel gives a positive roll at low frequency).
//
// Rock-and-roll: on jointed track with 39-ft (11.89 m) rails the crosslevel
// repeats every rail length, so the carbody roll resonance f_roll is excited at
// V = f_roll x 11.89 m (thesis ch. 1, "rock and roll").
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "core/analysis/modes.hpp"

namespace railcar {

enum class RailPattern { vertical, crosslevel };

/// B_z and B_v on the independent DOFs, one column per rail channel (2 per axle: right, left).
struct RailInputMap {
  Eigen::MatrixXd Bz, Bv;
};

RailInputMap rail_input_map(const Model& m, const EquilibriumResult& rest, double rail_step = 1e-8,
                            double rate_step = 1e-6);

/// The channel weights p of a pattern (length m.rail_channels).
Eigen::VectorXd rail_pattern(const Model& m, RailPattern pattern);

/// q(w) per unit input, on the independent DOFs, at angular frequency w [rad/s].
Eigen::VectorXcd frequency_response(const LinearModel& lin, const RailInputMap& B, const Eigen::VectorXd& p,
                                    double omega);

/// Rail length of 39-ft jointed track [m]: 39 x 0.3048.
inline constexpr double kJointedRailLength = 11.8872;

struct FrequencyResponseTable {
  ModalResult modal;
  std::vector<double> frequency;                     // [Hz]
  std::vector<std::complex<double>> roll_per_crosslevel;  // carbody.roll / crosslevel [rad/m]
  std::vector<std::complex<double>> bounce_per_vertical;  // carbody.vertical / vertical input [m/m]
  double roll_frequency = 0.0;  // lowest carbody roll mode (its name has "centre roll") [Hz], 0 if none
  double rock_and_roll_speed = 0.0;  // roll_frequency x kJointedRailLength [m/s]
};

/// The table for `roll_dof` and `bounce_dof` (default the carbody's) at the given frequencies [Hz].
/// modal.equilibrium.found is false (and the rest empty) when the car has no rest.
FrequencyResponseTable frequency_response_table(const Model& m, const std::vector<double>& frequencies_hz,
                                                const ModalOptions& o = {},
                                                const std::string& roll_dof = "carbody.roll",
                                                const std::string& bounce_dof = "carbody.vertical");

/// The printed table: f, |roll/crosslevel| in rad/m and as roll angle over the
/// crosslevel angle u / (contact spacing), its phase; |bounce/vertical| and phase.
std::string frequency_response_report(const Model& m, const FrequencyResponseTable& t);

}  // namespace railcar
