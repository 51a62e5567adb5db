// The car's periodic response on periodic track, continued in speed: from
// rest at the first speed, time integration onto the response, shooting, then
// pseudo-arclength continuation to the last speed (continuation.hpp), each
// branch point measured over one period (roll peak to peak, lowest wheel load
// ratio, sidebearer contact fraction) with its Floquet stability. What
// `railcar periodic` prints and writes and what Python's railcar.periodic returns.
#pragma once

#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/studies/periodic/car_period_map.hpp"
#include "core/studies/periodic/continuation.hpp"

namespace railcar::periodic {

struct SpeedResponseOptions {
  double first = 0, last = 0;  // the speed range [m/s]; followed from first towards last
  int points = 60;             // the resolution: steps in speed of at most |last - first| / (points - 1)
  int periods = 1;             // k: responses of period k T (subharmonics)
  int settle_periods = 30;     // time integration from rest before the first shooting
  // Shooting and corrector: max |phi(x) - x| / scale, 2e-3 = 2 um, 2 urad,
  // 20 um/s on the car: the `listing` numerics commit the friction memories at
  // every RK4 stage, and their state after a period is not smooth below about
  // 1e-3 of the scales (found on listing_car_corrected at 13 m/s: Newton stalls
  // there); 2 urad is 1e-4 of a 1 degree roll peak to peak.
  double tolerance = 2e-3;
  // The finite-difference step, relative to the scales: ten times that floor,
  // so the differences see the slope and not the roughness.
  double fd_step = 1e-2;
  int max_points = 400;        // a bound on the branch points (folds add points)
  /// Along the sequential shooting, the monodromy and the checked stability
  /// (n period integrations, and up to 5 x 24 for the perturbation check) are
  /// made at every this many points and at the last one; the points between
  /// carry the verdict of the last judged point (ResponsePoint::stability_speed)
  /// and are solved with its monodromy as Newton's chord. 1: every point judged.
  int stability_every = 1;
  /// The sequential shooting's method (shooting.hpp): Newton with the Broyden
  /// chord and full monodromies, or Newton-Picard with the dominant subspace
  /// carried from point to point and the stability judged on its multipliers
  /// (newton_picard.hpp). The first shooting from rest and the arclength
  /// corrector are Newton either way.
  ShootingMethod shooting = ShootingMethod::newton;
  /// Along the sequential shooting, this many periods of time integration
  /// from the secant predictor's guess before Newton (docs/periodic.md,
  /// "Between the points"): the fast components the predictor leaves decay
  /// by themselves. 0 (the default): Newton from the guess.
  int predictor_periods = 0;

  /// Block shooting (docs/periodic.md, "Block shooting"): along the
  /// sequential shooting with Newton, this many speeds of the grid at once,
  /// each predicted on the secant through the last two orbits, their Newton
  /// steps together (shoot_block: in the car's lanes, each at its own speed).
  /// 1 (the default): one speed at a time.
  int block = 1;
  /// The arclength continuation's options (continuation.hpp; docs/periodic.md,
  /// "Passing the fold on the car"): the speed's weight from the branch's own
  /// slope instead of one speed step, the secant predictor instead of the null
  /// vector, and central differences for every monodromy (the shooting's too).
  bool scale_from_slope = false;
  bool secant_tangent = false;
  bool central_differences = false;
};

struct ResponsePoint {
  double speed = 0;
  int branch = 0;       // numbered from 0; a new branch at every change of stability
  bool stable = false;
  double max_multiplier = 0;  // the largest |mu| of the multipliers judged (the held memories' excluded)
  /// Where the differences put a multiplier outside the unit circle: the
  /// largest growth per period of finite perturbations along it, which
  /// decides `stable` (perturbation_growth.hpp); < 0 where not checked.
  double perturbation_growth = -1;
  /// The speed of the point whose monodromy gave `stable`, `max_multiplier`
  /// and `perturbation_growth`: this point's, or with stability_every > 1 the
  /// last judged point's before it.
  double stability_speed = 0;
  int held_memories = 0;      // friction memories stuck all period: held, their multipliers (exactly 1) excluded
  PeriodMeasures measures;
  std::string event;          // "", "fold", "period_doubling", "torus": between the previous point and this one
  double event_speed = 0;
};

/// A speed where the response must jump: a stable branch ends (a fold, or a
/// period doubling or torus bifurcation where it loses stability).
struct Jump {
  double speed = 0;
  std::string kind;   // the event
  std::string sweep;  // "up" if a sweep run up in speed leaves the stable branch here, "down" if run down
};

struct SpeedResponse {
  std::vector<ResponsePoint> points;  // in the order of the continuation (along the curve, not sorted by speed)
  std::vector<Jump> jumps;
  double peak_speed = 0, peak_roll_p2p_deg = 0;  // the largest roll peak to peak of a stable point
  std::string stop;     // how the continuation ended
  int arclength_points = 0;  // the first points, by pseudo-arclength; the rest by sequential shooting
  long integrations = 0, steps = 0;  // period integrations, and RK4 steps, spent
  /// Of the RK4 steps, those taken in lanes (CarPeriodMap::advance_all), and
  /// the lane-batch steps that took them (each up to map.lanes() lanes).
  long lane_steps = 0, batch_steps = 0;
  /// Block shooting: the blocks shot, and the points of the branch they gave.
  int blocks = 0, block_points = 0;
  /// Where the cost went (the console's "cost by part"; docs/periodic.md
  /// "Where a point's cost goes"): period integrations, RK4 steps and those
  /// in lanes of each part. start: the settle and the first shooting (its
  /// monodromies); arclength: the corrector's attempts; sequential: the
  /// sequential and block shooting (predictor periods, Newton's trial
  /// steps, the settles between them, fresh monodromies, the monodromies at
  /// the judged orbits); judging: the judged points' stability (the
  /// perturbation checks); measures: one response's periods per point.
  struct CostPart {
    long integrations = 0, steps = 0, lane_steps = 0;
  };
  CostPart cost_start, cost_arclength, cost_sequential, cost_judging, cost_measures;
  long sequential_monodromy_integrations = 0;  // of cost_sequential's, those of monodromies
  int sequential_points = 0;                   // the points the sequential and block shooting gave
  /// The sequential and block shooting's shots (every point shot, converged
  /// or not: a block's points after its first failure are shot again), of
  /// them those that did not converge, and their Newton steps and settles
  /// between steps (o.fallback_periods + 1 integrations each), summed.
  int shots = 0, failed_shots = 0;
  long newton_steps = 0, settles = 0;
  bool converged = false;  // the first shooting converged
  std::string reason;      // why not
  /// Where the shooting stopped short of `last` (the first speed if the first
  /// shooting failed; NaN if the branch reached the end), and the state it
  /// was tried from there (the last orbit, or the settled start): where the
  /// caller may classify the motion (poincare_section.hpp).
  double failed_speed = NAN;
  std::vector<double> failed_from;
};

SpeedResponse speed_response(CarPeriodMap& map, const SpeedResponseOptions& o);

}  // namespace railcar::periodic
