// The track as a function of distance (issue 4): a RailInput that samples one
// RailProfile for every axle at its own position along the track,
//
//   s_i(t) = s_0 + V t - x_i,   x_i = x_lead - axle_x[i]   (>= 0),
//
// Model::axle_x being car-frame x (forward positive, front axle first): x_i is
// axle i's distance behind the lead axle and s_0 is the lead axle's distance at
// t = 0 (default x_lead - x_rear: the rear axle starts at s = 0, where
// profiles begin). Channel 2i is axle i's right rail, 2i + 1 its left:
// z = the profile's height, zd = V * slope (a wheel running at V sees the rail
// move at V dz/ds); laterally (update_with_lateral) y = the rail's lateral
// position, yd = V dy/ds, the same channels. The transport lag between axles follows from the geometry,
// for any layout.
//
// `listing` numerics with a sampled profile (RailProfile::sample_count() > 0,
// term_random): the listing's four shape filters are one sequence seen with
// index offsets, so instead of at(s) the rail reproduces the listing's pattern
// by index: at the first call axle i takes sample
//   k_i = max(1, INT((axle_x[i] - x_rear) / V / DT)),  DT = H / 2
// (the listing's NUM1 = INT(TLAG1/DT) for the lead axle, ..., and one call for
// the rear axle, RAILR2), and every later update (RK stages 2 and 4) advances
// every k_i by one. Sample k is the rail at s = (k - 1) V DT, so this is the
// same s_i(t) as above up to the truncation of the lags, with s_0 = x_lead -
// x_rear. The profile must be sampled at V DT (term_random made by the run).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rail/rail_input.hpp"
#include "core/spec/assembly_spec.hpp"
#include "railcar/plugin.hpp"

namespace railcar {

class ProfileRail : public RailInput {
 public:
  /// `label` names the profile's source in error messages. `listing_indices`:
  /// the listing's index pattern (requires a sampled profile with spacing V H / 2).
  /// Throws std::invalid_argument for an empty axle list, V <= 0 or a sample spacing that
  /// does not fit the listing pattern.
  ProfileRail(std::shared_ptr<const RailProfile> profile, std::vector<double> axle_x, double speed, double step,
              double start_distance, bool listing_indices, std::string label);
  void update(double t, bool first_call, double* z, double* zd) override;
  /// With each rail's lateral position y (RailPoint::*_y) and rate yd = V dy/ds.
  void update_with_lateral(double t, bool first_call, double* z, double* zd, double* y, double* yd,
                           int channels) override;

  /// Every lane's axle positions in one pass, every lane's profile sampled in
  /// one call where the lanes' profiles are of one type (as rows of lanes
  /// straight into the lane batch, RailProfile::sample_lane_rows, each
  /// lane's slopes times its V; where the profile has no row form,
  /// RailProfile::sample_lanes and the samples put into the batch; else each
  /// lane's once for all its axles): fill()'s arithmetic on each lane, so its
  /// bits. Not for the listing pattern (false: each lane on its own).
  bool update_lanes(RailInput* const* inputs, const double* t, unsigned& active, const LaneRails& out,
                    std::exception_ptr* error) override;

  /// A lane form for lanes that are at one distance along the track though
  /// at their own speeds (the period map's lanes of one step count per
  /// period: core/studies/periodic/car_period_map.cpp, "shared rail
  /// samples"): this input, lane `lead` of out, at t; and every lane l with
  /// bit l set in `lanes`, rails[l] a ProfileRail on this one's profile (the
  /// same object), axles and s_0. The profile is sampled once, at this
  /// input's axle distances s_i(t), and each lane's rails written from those
  /// samples with its own speed (z the sample, zd = V_l times its slope: the
  /// law of update()). So lane l gets its own update()'s values up to the
  /// rounding of its distance s_0 + V_l t_l against this one's (this one's
  /// own bits, and any lane's at this speed and t). Where the profile throws,
  /// every lane of `lanes` gets that error in error[l] and leaves `active`.
  /// False, having done nothing, where a lane's input is not of this profile,
  /// axles and s_0, or either uses the listing's index pattern. Added for the
  /// period map; update_lanes is unchanged.
  bool update_lanes_at_distance(double t, const ProfileRail* const* rails, unsigned lanes, unsigned& active,
                                const LaneRails& out, std::exception_ptr* error);
  bool listing_indices() const { return listing_; }
  /// The listing's index pattern advances from call to call; otherwise a sample at s_i(t).
  bool stateless_updates() const override { return !listing_; }
  /// Listing pattern: each axle's current sample index.
  const std::vector<long>& indices() const { return k_; }
  /// Listing pattern: the largest index a run of `duration` reaches (for sizing checks).
  long last_index(double duration) const;

 private:
  void fill(double t, bool first_call, double* z, double* zd, double* y, double* yd);  // y = nullptr: vertical only
  /// Axle i's distance along the track at t: s_i(t) = s_0 + V t - (x_lead - x_i).
  double axle_distance(double t, int i) const { return s0_ + speed_ * t - behind_[static_cast<size_t>(i)]; }
  /// What fill() throws when the profile throws at t: the label, t and the message.
  std::runtime_error failure(double t, const std::exception& e) const;

  std::shared_ptr<const RailProfile> profile_;
  std::vector<double> axle_x_, behind_;  // behind_[i] = x_lead - axle_x[i]
  double speed_, step_, s0_;
  bool listing_;
  std::string label_;
  std::vector<long> k_, k0_;
  std::vector<double> s_;         // update's scratch: each axle's distance s_i(t)
  std::vector<RailPoint> points_; // and its rails
  std::vector<double> lane_s_;         // update_lanes' scratch: [axle][lane] distances (rows), else [lane][axle]
  std::vector<RailPoint> lane_points_; // and rails
  /// What update_lanes needs of each lane's input besides t, made once for a
  /// set of lanes (the lanes' inputs, by address and serial, and `active`)
  /// and reused while the call's set is that one: a lane run calls it twice
  /// a step with the same lanes (the inputs never change: a ProfileRail's
  /// profile, axles, speed and s_0 are fixed at construction).
  struct LanePlan {
    std::vector<const ProfileRail*> inputs;  // null: not active
    std::vector<unsigned long> serials;
    int lanes = 0;  // W
    unsigned active = 0;
    bool lane_form = false;  // every active input has n axles and is not the listing pattern
    const RailProfile* first = nullptr;  // the first active lane's profile
    bool one_type = true;                // every active lane's profile of first's type
    bool rows = true;  // first's sample_lane_rows has not declined (RailProfile: false, no row form)
    std::vector<double> s0, speed;       // per lane
    std::vector<double> behind;          // [lane][axle], each lane's behind_
    std::vector<double> behind_rows;     // the same [axle][lane] (sample_lane_rows' distances)
    std::vector<const RailProfile*> profiles;  // per lane (null: not active)
  };
  /// Whether plan_ is these lanes' (the same inputs, serials and active lanes).
  bool plan_is_for(RailInput* const* inputs, int W, unsigned active) const;
  /// plan_ made for these lanes.
  const LanePlan& lane_plan(RailInput* const* inputs, int W, unsigned active);
  LanePlan plan_;
  unsigned long serial_;  // unique in the process: a plan's key, so that an input made at a freed one's address is not taken for it
};

/// s_0 for a rail spec and axle layout: spec.start_distance or x_lead - x_rear.
double start_distance(const RailSpec& rail, const std::vector<double>& axle_x);

/// The rail input of a `[rail] generator`: makes the profile through the
/// plugin with the run's context and checks that it covers the run (every
/// axle, t in [0, duration]); throws std::runtime_error (PluginError or
/// std::invalid_argument) whose message starts with the generator key's
/// position, e.g. `car.toml:40:13: error: rail: track generator 'measured' (...): ...`.
std::unique_ptr<RailInput> make_generator_rail(const RailSpec& rail, const SolverSpec& solver,
                                               const std::vector<double>& axle_x);

/// The profile of a `[rail] generator` alone, made through the plugin with the
/// run's context as make_generator_rail makes it, without the coverage check
/// (a caller that repeats one period of it: core/studies/periodic_track.hpp).
/// Throws as make_generator_rail.
std::shared_ptr<const RailProfile> make_generator_profile(const RailSpec& rail, const SolverSpec& solver,
                                                          const std::vector<double>& axle_x);

}  // namespace railcar
