// The car as a PeriodicSystem (periodic_system.hpp): the state after whole
// periods of a periodic track at forward speed V, by the model's own RK4
// integrator (core/integrator/rk4.hpp) and force kernel, the parameter p = V.
//
// The track is the `harmonic` generator (docs/track-inputs.md): twist_roll and
// pitch_bounce repeat every rail_length L, section_5_1 (|sin(2 pi x / P)|)
// every P / 2, so the input at speed V has the period T = L / V (or P / 2V)
// once every axle is on the repeating part. Each period is integrated from
// the same time t0 (the rear axle a whole number of periods past the lead-in,
// the ramp and the first rail, so that every axle of every rail is on it),
// with the step T / N, N = ceil(T / step): a whole number of steps per period,
// no larger than the file's step. The generator's `cycles` are set to cover
// t0 + T for the lead axle.
//
// The state is everything that carries over from one step to the next: the
// independent DOFs and their rates (the kinematically tied ones follow from
// them, q_full = T q_indep), every friction slider's memory (Data::slip: a
// stuck wedge's force lives there), the accelerations the `listing` numerics
// lag by one evaluation (Model::kernel.lag_cols) and the plugin connectors'
// memories.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/studies/periodic/periodic_system.hpp"
#include "core/assembler/model.hpp"
#include "core/rail/rail_input.hpp"
#include "core/integrator/rk4.hpp"
#include "core/run/run.hpp"
#include "core/run/run_metrics.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar::periodic {

/// The forcing wavelength [m] of spec's track, or throws std::invalid_argument
/// saying why it is not a periodic track this map can follow (not the
/// `harmonic` generator, an overlay on it, a ramp).
double track_wavelength(const AssemblySpec& spec);

/// What one period of a response measures (the branch tables of `railcar periodic`).
struct PeriodMeasures {
  double roll_p2p_deg = 0;                // the largest carbody roll peak to peak over the period
  double wheel_load_ratio_min = 0;        // the lowest wheel load over its static value
  double sidebearer_contact_fraction = 0; // the fraction of the period with some sidebearer in contact
};

class CarPeriodMap : public PeriodicSystem {
 public:
  /// `m`: the assembled car (its kernel attached); `metrics`: the static
  /// reference and carbodies for the measures (case_metrics_options). Throws
  /// std::invalid_argument as track_wavelength.
  CarPeriodMap(const AssemblySpec& spec, const Model& m, MetricsOptions metrics);
  int dimension() const override { return n_; }
  double period(double speed) const override { return wavelength_ / speed; }
  bool advance(double speed, int periods, std::vector<double>& x) override;
  std::vector<double> scale() const override { return scale_; }
  /// The friction sliders' memories (Data::slip): a stuck wedge's comes back bit for bit.
  std::vector<int> memory_components() const override;
  /// "carbody.lateral", "bolster_lead.yaw rate", "slider 3 memory", "lagged acceleration 2", "plugin memory 0".
  std::string component_name(int i) const override;
  /// The independent DOFs whose DofKind is a lateral translation or a yaw (rigid or modal), and their rates.
  std::vector<int> lateral_components() const override;
  /// Holds N = steps_per_period(p) steps per period (step T(p') / N at p').
  void fix_discretisation(double p) override { held_steps_ = steps_per_period(p); }

  /// The car at rest (static equilibrium on level track, its slider memories), as a state.
  std::vector<double> rest_state() const;
  /// `periods` periods from x at `speed` (the response's k), measured over all of them.
  PeriodMeasures measure(double speed, const std::vector<double>& x, int periods = 1);
  /// The RK4 steps per period chosen at `speed`: ceil(1.02 T / step), so
  /// that the step T(p') / N stays within the file's step for speeds p' down
  /// to 2 % below (a continuation step's corrector moves p by less).
  long steps_per_period(double speed) const;
  double wavelength() const { return wavelength_; }
  /// RK4 steps taken so far (cost accounting, bench/).
  long steps_taken() const { return steps_taken_; }

 private:
  void use_speed(double speed);
  void unpack(const std::vector<double>& x);
  void pack(std::vector<double>& x) const;
  bool one_period(const StepObserver& observer);

  AssemblySpec spec_;
  const Model& m_;
  MetricsOptions metrics_;
  double wavelength_ = 0, lead_distance_ = 0;  // start of the repeating part for every axle and rail [m]
  int n_ = 0;
  std::vector<double> scale_;
  Data d_;
  Rk4 rk4_;
  std::vector<double> y_;
  // The rail of the current speed, t0 and the step.
  double speed_ = 0, t0_ = 0, h_ = 0;
  long steps_ = 0, steps_taken_ = 0, held_steps_ = 0;
  std::unique_ptr<RailInput> rail_;
};

}  // namespace railcar::periodic
