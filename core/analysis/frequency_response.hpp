// Frequency response of the linear model about rest (docs/model.md, "Frequency
// response"): for a harmonic rail input z_rail = Re(u e^{i w t}) on the
// wheel/rail contacts, M q'' + C q' + K q = B_z z_rail + B_v z_rail', so
//   q(w) = H(i w) u,  H(i w) = (-w^2 M + i w C + K)^-1 (B_z + i w B_v) p,
// with M, C, K from linearise() (modes.hpp) and B_z = dQ_i/dz_rail,
// B_v = dQ_i/dzd_rail (central differences of the kernel's forces, exact: the
// contact force K_rail d + C_rail v is linear while the wheel is on the rail),
// p the pattern of the input over the rail channels.
//
// Travelling input (TrackInput::travelling, the command's default): the car runs
// at V over a fixed track, so the axle at x_i, (x_lead - x_i) behind the lead
// axle, meets the same track lag_i = (x_lead - x_i) / V later: its channels get
// p_ch e^{-i w lag_i}. A symmetric car's bounce and roll then carry the
// geometric filter e^{-i w x_lead / V} cos(w b / 2V) cos(w L_c / 2V) (wheelbase b,
// truck centres L_c): zeros at f = V / (2 L_c), 3 V / (2 L_c), ... and
// f = V / (2 b). Common input: every axle in phase (a car shaken in place).
//
// Patterns: `vertical`, both rails of every axle up by u [m] (bounce input);
// `crosslevel`, the left rail up by u/2 and the right rail down by u/2, a
// crosslevel u [m] (roll input; positive roll lowers the right side, so a
// positive crosslevel gives a positive roll at low frequency).
//
// Staggered joints (thesis ch. 1): the right rail's profile is the left's half
// a rail length L/2 further on, so the right channels also lag by L / (2V). At
// the rail-length frequency f = V / L the rails are in anti-phase (a crosslevel
// 2u per rail amplitude u); at f = 2V / L in phase (bounce).
//
// Rock-and-roll: on jointed track with 39-ft (11.89 m) rails the crosslevel
// repeats every rail length, so the carbody roll resonance f_roll is excited at
// V = f_roll x 11.89 m (thesis ch. 1, "rock and roll"). The staggered-joint
// response at its fundamental f = V / L, swept over V, peaks near that speed;
// the axle phases there, 2 pi (x_lead - x_i) / L, do not depend on V.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "core/analysis/modes.hpp"

namespace railcar {

enum class RailPattern { vertical, crosslevel, staggered_joints };

/// How the track reaches the axles.
struct TrackInput {
  bool travelling = false;  // true: each axle lags the lead by (x_lead - x_i) / speed
  double speed = 0.0;       // [m/s] V; > 0 needed by travelling and by the staggered-joint column
  double rail_length = 0.0; // [m] L for the staggered joints (set below to 39 ft when 0)
};

/// B_z and B_v on the independent DOFs, one column per rail channel (2 per axle: right, left).
struct RailInputMap {
  Eigen::MatrixXd Bz, Bv;
};

RailInputMap rail_input_map(const Model& m, const EquilibriumResult& rest, double rail_step = 1e-8,
                            double rate_step = 1e-6);

/// The channel weights p of a pattern (length m.rail_channels), all axles in phase
/// (staggered_joints: the right rail's lag needs the speed, see rail_phasors).
Eigen::VectorXd rail_pattern(const Model& m, RailPattern pattern);

/// The complex channel weights at angular frequency w [rad/s]: the pattern times
/// e^{-i w lag}, lag the axle's (travelling) plus, for staggered joints, the right
/// rail's L / (2V).
Eigen::VectorXcd rail_phasors(const Model& m, RailPattern pattern, const TrackInput& in, double omega);

/// q(w) per unit input, on the independent DOFs, at angular frequency w [rad/s].
Eigen::VectorXcd frequency_response(const LinearModel& lin, const RailInputMap& B, const Eigen::VectorXcd& p,
                                    double omega);
Eigen::VectorXcd frequency_response(const LinearModel& lin, const RailInputMap& B, const Eigen::VectorXd& p,
                                    double omega);

/// Rail length of 39-ft jointed track [m]: 39 x 0.3048.
inline constexpr double kJointedRailLength = 11.8872;

struct FrequencyResponseTable {
  ModalResult modal;
  std::vector<double> frequency;                     // [Hz]
  std::vector<std::complex<double>> roll_per_crosslevel;  // carbody.roll / crosslevel [rad/m]
  std::vector<std::complex<double>> bounce_per_vertical;  // carbody.vertical / vertical input [m/m]
  // carbody.roll per rail amplitude u of staggered joints at the table's speed [rad/m]; empty without a speed
  std::vector<std::complex<double>> roll_per_staggered;
  TrackInput input;
  // Rock and roll from the response: the speed V = f L at which |roll| per rail
  // amplitude of staggered joints at their fundamental f = V / L (axles
  // travelling) is largest over the table's frequencies f, refined between the grid neighbours of the largest.
  double response_rock_and_roll_speed = 0.0;
  bool response_peak_at_grid_end = false;  // the largest is the first or last frequency: no peak found
  double roll_frequency = 0.0;  // lowest carbody roll mode (its name has "centre roll") [Hz], 0 if none
  double rock_and_roll_speed = 0.0;  // roll_frequency x kJointedRailLength [m/s]
};

/// The table for `roll_dof` and `bounce_dof` (default the carbody's) at the given frequencies [Hz].
/// modal.equilibrium.found is false (and the rest empty) when the car has no rest.
FrequencyResponseTable frequency_response_table(const Model& m, const std::vector<double>& frequencies_hz,
                                                const ModalOptions& o = {},
                                                const std::string& roll_dof = "carbody.roll",
                                                const std::string& bounce_dof = "carbody.vertical",
                                                const TrackInput& input = {});

/// The printed table: f, |roll/crosslevel| in rad/m and as roll angle over the
/// crosslevel angle u / (contact spacing), its phase; |bounce/vertical| and phase.
std::string frequency_response_report(const Model& m, const FrequencyResponseTable& t);

}  // namespace railcar
