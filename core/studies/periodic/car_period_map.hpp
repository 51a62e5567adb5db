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
//
// Lanes (advance_all, docs/periodic.md "Lanes"): a batch of integrations of
// this one car (the monodromy's columns, a perturbation check's runs) is run
// W = 4 or 8 at a time in the lanes of the car's lane kernel
// (core/kernel/lane_batch.hpp, core/integrator/lane_rk4.hpp), each lane with
// its own state, slider memories, speed and rail input, and each lane's
// result advance()'s bit for bit.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/studies/periodic/periodic_system.hpp"
#include "core/assembler/model.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/rail/rail_input.hpp"
#include "core/integrator/rk4.hpp"
#include "core/run/run.hpp"
#include "core/run/run_metrics.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {
class LaneBatch;
class RailProfile;
struct LaneRk4;
}  // namespace railcar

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
  /// std::invalid_argument as track_wavelength. `lanes`: how advance_all
  /// runs its integrations: 1 one at a time, 4 or 8 that many at once in the
  /// lanes of m's lane kernel, 0 auto (auto_lanes: the CPU's width where the
  /// lanes pay, else 1). Where the lane kernel cannot be had (the generic
  /// kernel, RAILCAR_COMPILED_KERNEL=0, a compiler failure) one at a time,
  /// and lanes_note() says why.
  ///
  /// `shared_samples` (docs/periodic.md, "Shared rail samples"; off: every
  /// result as before, bit for bit): the steps per period are rounded up to a
  /// multiple of kSharedStepQuantum (steps_per_period), so that integrations
  /// at neighbouring speeds (a block's) take the same N and their lanes are at
  /// the same distances along the track at every stage; those lanes' rails
  /// are then sampled once a stage and each lane's rates scaled by its speed
  /// (every leg's rail on one profile object). A lane's result is then
  /// advance()'s up to the rounding of its distances, not bit for bit, where
  /// a lane at another speed leads its group.
  CarPeriodMap(const AssemblySpec& spec, const Model& m, MetricsOptions metrics, int lanes = 1,
               bool shared_samples = false);
  ~CarPeriodMap() override;
  int dimension() const override { return n_; }
  double period(double speed) const override { return wavelength_ / speed; }
  bool advance(double speed, int periods, std::vector<double>& x) override;
  /// advance() of each xs[i] at speeds[i] in turn, up to the first that fails
  /// (periodic_system.hpp), run in lanes where lanes() > 1: chunks of up to
  /// lanes() integrations in the lane kernel (a chunk of one on its own, of
  /// up to 4 in 4 lanes where the kernel is 8 wide), each lane's state
  /// advance()'s bit for bit, and the held discretisation and the step count
  /// after it what advance() in turn leaves.
  void advance_all(const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                   std::vector<char>& ok) override;
  /// advance() of each xs[i] at speeds[i] with the discretisation fixed at
  /// speeds[i], every one of them (periodic_system.hpp; block shooting): in
  /// lanes as advance_all, each lane at its own speed, step count, t0 and
  /// rail, each lane's state fix_discretisation(speeds[i]) then advance()'s
  /// bit for bit. The lanes at one speed share their rail samples
  /// (SharedRail); lanes at different speeds sample each their own.
  void advance_each(const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                    std::vector<char>& ok) override;
  /// The step quantum of shared rail samples: 128 steps, 1.5 % of the corrected
  /// car's period at 15.5 m/s with the file's step of 1e-4 s (its N changes
  /// by 128 over about 0.25 m/s there).
  static constexpr long kSharedStepQuantum = 128;
  bool shared_samples() const { return shared_samples_; }
  /// The lanes advance_all runs in (1, 4 or 8; auto resolved).
  int lanes() const { return lanes_; }
  /// Why lanes() is 1 where more were asked for or auto chose 1 ("" if it is not).
  const std::string& lanes_note() const { return lanes_note_; }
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
  /// to 2 % below (a continuation step's corrector moves p by less); with
  /// shared samples that rounded up to a multiple of kSharedStepQuantum.
  long steps_per_period(double speed) const;
  double wavelength() const { return wavelength_; }
  /// RK4 steps taken so far (cost accounting, bench/), in lanes or not.
  long steps_taken() const { return steps_taken_; }
  /// Of those, the steps taken in lanes, and the lane-batch steps that took
  /// them (each advances up to lanes() lanes; its cost is what a lane step
  /// saves, docs/performance.md "The lane kernel").
  long lane_steps_taken() const { return lane_steps_taken_; }
  long batch_steps_taken() const { return batch_steps_taken_; }

 private:
  /// One integration's setting at a speed: t0, the step, the steps per
  /// period, and the rail (remade when the speed changes).
  struct Leg {
    double speed = 0, t0 = 0, h = 0;
    long steps = 0, t0_periods = 0;  // t0 = t0_periods T
    std::unique_ptr<RailInput> rail;
  };
  /// W lanes of the lane kernel, with each lane's leg, Data and state.
  struct Lanes {
    std::shared_ptr<const LaneKernel> kernel;
    std::unique_ptr<LaneBatch> batch;
    std::unique_ptr<LaneRk4> rk4;
    std::vector<Leg> legs;
    std::vector<Data> data;
    std::vector<std::vector<double>> y;
  };
  /// The held discretisation at `speed` (held_steps_, as fix_discretisation
  /// documents) into `leg`, its rail remade if the speed changed.
  void use_speed(double speed, Leg& leg);
  void unpack(const std::vector<double>& x, std::vector<double>& y, Data& d) const;
  void pack(const std::vector<double>& y, const Data& d, std::vector<double>& x) const;
  bool one_period(const StepObserver& observer);
  /// |y| within the runaway bound and finite (a period's end).
  bool sane(const std::vector<double>& y) const;
  /// advance() of xs[first + i], i < count (at most lanes.batch's width), in the lanes of `lanes`; ok as advance()
  /// in turn, up to the first that fails. With `own_discretisation` each lane's discretisation is fixed at its
  /// own speed (fix_discretisation(speeds[first + i]) then advance()), and every lane's ok is its own.
  void advance_lanes(Lanes& lanes, const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                     size_t first, size_t count, std::vector<char>& ok, bool own_discretisation = false);
  /// advance_all (own_speeds false) and advance_each (true), chunk by chunk.
  void advance_chunks(const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                      std::vector<char>& ok, bool own_speeds);
  /// The lanes a chunk of `left` integrations runs in (advance_all, advance_each); nullptr: one on its own.
  Lanes* chunk_lanes(size_t left);
  /// The lanes of width w (4 or 8), made when first asked for; nullptr where the lane kernel cannot be had.
  Lanes* lanes_of(int w);

  AssemblySpec spec_;
  const Model& m_;
  MetricsOptions metrics_;
  double wavelength_ = 0, lead_distance_ = 0;  // start of the repeating part for every axle and rail [m]
  int n_ = 0;
  std::vector<double> scale_;
  Data d_;
  Rk4 rk4_;
  std::vector<double> y_;
  Leg leg_;  // the scalar integration's
  long steps_taken_ = 0, held_steps_ = 0, lane_steps_taken_ = 0, batch_steps_taken_ = 0;
  int lanes_ = 1;
  bool shared_samples_ = false;
  std::shared_ptr<const RailProfile> one_profile_;  // shared samples: every leg's profile
  double one_profile_cycles_ = 0;                   // the cycles it was made for
  std::string lanes_note_;
  std::unique_ptr<Lanes> lanes_by_width_[2];  // 4 and 8 lanes
  bool lanes_tried_[2] = {false, false};
};

}  // namespace railcar::periodic
