#include "core/studies/periodic/speed_response.hpp"

#include <algorithm>
#include <cmath>

namespace railcar::periodic {

SpeedResponse speed_response(CarPeriodMap& map, const SpeedResponseOptions& o) {
  SpeedResponse out;
  const long before = period_integrations(), steps_before = map.steps_taken();
  const long lane_before = map.lane_steps_taken(), batch_before = map.batch_steps_taken();
  auto count_lanes = [&] {
    out.lane_steps = map.lane_steps_taken() - lane_before;
    out.batch_steps = map.batch_steps_taken() - batch_before;
  };
  // A part's cost: what the counters moved by since `from`, added to `part`.
  struct Mark {
    long integrations, steps, lane_steps;
  };
  auto mark = [&] { return Mark{period_integrations(), map.steps_taken(), map.lane_steps_taken()}; };
  auto add_since = [&](const Mark& from, SpeedResponse::CostPart& part) {
    const Mark now = mark();
    part.integrations += now.integrations - from.integrations;
    part.steps += now.steps - from.steps;
    part.lane_steps += now.lane_steps - from.lane_steps;
  };
  ShootingOptions so;
  so.periods = o.periods;
  so.tolerance = o.tolerance;
  so.fd_step = o.fd_step;
  so.settle_periods = o.settle_periods;
  so.central_differences = o.central_differences;
  const Mark start_mark = mark();
  const Orbit start = shoot(map, o.first, map.rest_state(), so);
  add_since(start_mark, out.cost_start);
  if (!start.converged) {
    out.failed_speed = o.first;
    out.failed_from = map.rest_state();
    out.reason = "no periodic response found at " + std::to_string(o.first) + " m/s: " + start.reason;
    out.integrations = period_integrations() - before;
    out.steps = map.steps_taken() - steps_before;
    count_lanes();
    return out;
  }
  out.converged = true;
  ContinuationOptions co;
  co.p_first = o.first, co.p_last = o.last;
  co.max_parameter_step = std::abs(o.last - o.first) / std::max(1, o.points - 1);
  // The speed's scale in the arclength: one speed step. The car's state
  // changes by tens of scales (mm, mrad, cm/s) per m/s, so with 1 m/s the
  // arclength would be nearly all state and a step would barely move the
  // speed; with one speed step per unit, a step of 1 is one speed step on a
  // flat branch and still turns round a fold, where the state moves alone.
  co.parameter_scale = co.max_parameter_step;
  // The smallest arclength step: a quarter of a speed step. On the cars the
  // corrector does not converge at any step (the rough map, docs/periodic.md)
  // and each halving costs a fresh Jacobian (n integrations); halving down to
  // 1e-3 cost hundreds of period integrations before the sequential shooting
  // took over, and the steps of 1e-3 to 1e-2 it sometimes accepted (0.011
  // m/s in 30 points at 6 mm) cost a Jacobian and a stability check each.
  co.step = 1.0, co.max_step = 1.0, co.min_step = 0.25;
  co.max_points = o.max_points;
  co.scale_from_slope = o.scale_from_slope;
  co.secant_tangent = o.secant_tangent;
  co.shooting = so;
  co.shooting.settle_periods = 0;
  const Mark arclength_mark = mark();
  ContinuationResult c = continue_branch(map, start, co);
  add_since(arclength_mark, out.cost_arclength);
  const Mark sequential_mark = mark();
  const long monodromies_before = monodromy_integrations();
  const size_t arclength_points = c.points.size();
  out.stop = c.stop;
  out.arclength_points = static_cast<int>(c.points.size());
  // Where the arclength corrector gives up before the end of the range (on
  // the cars: stuck wedges leave multipliers at exactly 1 and the `listing`
  // numerics a rough map, docs/periodic.md), the branch goes on by sequential
  // shooting: Newton at the next speed from the last orbit (its monodromy as
  // the first Jacobian), falling back to time integration where Newton does
  // not contract, so that past a fold it lands on the stable response a sweep
  // would. A speed where the shooting fails is tried again from the last
  // orbit at half the speed step, down to an eighth (the step grows back after
  // each success). Full steps land on the grid first + k (last - first) /
  // (points - 1). Unstable branches are then not followed.
  const double step = co.max_parameter_step * (o.last >= o.first ? 1.0 : -1.0);
  const BranchPoint* tail = c.points.empty() ? nullptr : &c.points.back();
  std::vector<double> stability_speed;  // per point where it is not its own speed (0: its own)
  // Only where the corrector gave up: a branch that reached either end of the
  // range (p_last, or p_first again after two folds) is whole.
  if (tail && !c.reached_end) {
    out.stop += "; then sequential shooting";
    std::vector<double> x = tail->x, x_before;  // the last two orbits, for the secant predictor
    double p_before = 0;
    std::vector<int> held_last;  // the memories held at the last orbit
    Eigen::MatrixXd M;
    DominantSubspace sub;  // Newton-Picard: the last orbit's basis
    Floquet judged = tail->floquet;  // the last judged verdict, and where
    double judged_speed = tail->p;
    int since_judged = 0;
    if (c.points.size() == 1) M = start.monodromy;  // the corrector gave up at once: the first orbit's
    double done = tail->p, h = step;  // h: the speed step, halved where shooting fails (down to step / 8)
    // The next speed after `at` with the step h: a full step goes to the next
    // speed of the grid first + k step (where a sweep of the same resolution
    // runs: points comparable speed by speed, whatever speed the corrector
    // stopped at); a halved one h further; never past the last.
    auto next_speed = [&](double at, double h_at) {
      double p = at + h_at;
      if (std::abs(h_at) >= std::abs(step) * (1 - 1e-9)) p = o.first + (std::floor((at - o.first) / step + 1e-9) + 1) * step;
      if ((o.last - p) * step < 0) p = o.last;
      return p;
    };
    auto is_last = [&](double p) { return std::abs(p - o.last) <= 1e-12 * std::max(1.0, std::abs(o.last)); };
    auto judged_at = [&](double p, int since) { return o.stability_every <= 1 || is_last(p) || since + 1 >= o.stability_every; };
    ShootingOptions ss = so;
    // Periods of time integration from the predicted orbit before Newton
    // (predictor_periods; 0: none, the default).
    ss.settle_periods = o.predictor_periods;
    ss.broyden = true;
    ss.method = o.shooting;
    // A converged orbit at p: judged (or carrying the last verdict), put on
    // the branch, and the one the next prediction starts from. False where
    // judging it failed (the branch stops there).
    long judged_monodromies = 0;  // monodromy() integrations made while judging (Newton-Picard's)
    auto count_shot = [&](const Orbit& b) {
      ++out.shots;
      if (!b.converged) ++out.failed_shots;
      out.newton_steps += b.iterations;
      out.settles += b.settles;
    };
    auto accept = [&](double p, const Orbit& orbit, bool judge) {
      x_before = x, p_before = done;
      done = p;
      h = std::abs(2 * h) >= std::abs(step) ? step : 2 * h;
      BranchPoint b;
      const double judged_before = judged_speed;
      if (judge) {
        // The discretisation the orbit was shot with (a block leaves another one held).
        map.fix_discretisation(p);
        const Mark judging_mark = mark();
        const long judging_monodromies = monodromy_integrations();
        try {
          b.floquet = o.shooting == ShootingMethod::newton_picard
                          ? judged_dominant(map, p, o.periods, orbit.x, orbit.subspace, orbit.held, co.growth)
                          : judged_floquet(map, p, o.periods, orbit.x, orbit.monodromy, orbit.held, co.growth);
        } catch (const std::runtime_error& e) {
          add_since(judging_mark, out.cost_judging);
          judged_monodromies += monodromy_integrations() - judging_monodromies;
          out.stop += "; stopped at " + std::to_string(p) + " m/s: " + e.what();
          return false;
        }
        add_since(judging_mark, out.cost_judging);
        judged_monodromies += monodromy_integrations() - judging_monodromies;
        judged = b.floquet, judged_speed = p, since_judged = 0;
      } else {
        b.floquet = judged;
        b.floquet.excluded = static_cast<int>(orbit.held.size());  // this point's own held memories
        ++since_judged;
      }
      stability_speed.resize(c.points.size(), 0.0);
      stability_speed.push_back(judged_speed);
      b.p = p, b.x = orbit.x, b.dp_ds = h;
      const BranchPoint& prev = c.points.back();
      if (prev.floquet.stable != b.floquet.stable) {
        b.event = prev.floquet.sign_plus_one != b.floquet.sign_plus_one ? Event::period_doubling
                  : prev.floquet.sign_minus_one != b.floquet.sign_minus_one ? Event::fold
                                                                             : Event::torus;
        b.event_p = 0.5 * (judged_before + p);  // between the two judged points
      }
      c.points.push_back(b);
      x = orbit.x;
      held_last = orbit.held;
      if (orbit.monodromy.size()) M = orbit.monodromy;
      if (orbit.subspace.dimension() > 0) sub = orbit.subspace;
      return true;
    };
    bool stopped = false, one_next = false;
    while (!stopped && (o.last - done) * step > 1e-12) {
      // Block shooting (o.block > 1): the next o.block speeds of the grid at
      // once, each predicted on the secant through the last two orbits, their
      // Newton steps together (shoot_block; the car's lanes, each at its own
      // speed). Only with full steps and a secant to predict from; the
      // converged points up to the first that is not are kept, and that one is
      // shot again on its own from the last of them (with the halving below).
      if (o.block > 1 && o.shooting == ShootingMethod::newton && h == step && !x_before.empty() && !one_next) {
        std::vector<double> ps;
        for (double at = done; static_cast<int>(ps.size()) < o.block && (o.last - at) * step > 1e-12;)
          ps.push_back(at = next_speed(at, step));
        if (ps.size() >= 2) {
          std::vector<std::vector<double>> guesses;
          std::vector<char> judge(ps.size());
          for (size_t j = 0, since = since_judged; j < ps.size(); ++j) {
            guesses.push_back(secant_guess(x, done, x_before, p_before, ps[j], held_last));
            judge[j] = judged_at(ps[j], static_cast<int>(since));
            since = judge[j] ? 0 : since + 1;
          }
          ShootingOptions sb = ss;
          if (M.size()) sb.initial_monodromy = &M;  // every point's first chord
          const std::vector<Orbit> orbits = shoot_block(map, ps, guesses, sb, judge);
          for (const Orbit& b : orbits) count_shot(b);
          size_t kept = 0;
          for (; !stopped && kept < orbits.size() && orbits[kept].converged; ++kept)
            stopped = !accept(ps[kept], orbits[kept], judge[kept]);
          out.block_points += static_cast<int>(kept) - (stopped ? 1 : 0);
          ++out.blocks;
          one_next = kept < orbits.size();  // the first that did not converge: on its own next
          continue;
        }
      }
      one_next = false;
      const double p = next_speed(done, h);
      if (M.size()) ss.initial_monodromy = &M;
      if (o.shooting == ShootingMethod::newton_picard && sub.dimension() > 0) ss.initial_subspace = &sub;
      const bool judge = judged_at(p, since_judged);
      ss.monodromy_at_solution = judge;
      // Secant predictor: the guess at p on the line through the last two
      // orbits (Newton then starts within the step's curvature, not its
      // slope), except the memories held at the last orbit, which keep their
      // value (a stuck wedge keeps its force, as in a sweep).
      const Orbit orbit = shoot(map, p, secant_guess(x, done, x_before, p_before, p, held_last), ss);
      count_shot(orbit);
      if (!orbit.converged) {
        if (std::abs(h) > std::abs(step) / 8 * 1.0001) {
          h *= 0.5;  // from the last orbit again, half as far
          continue;
        }
        out.stop += "; stopped at " + std::to_string(p) + " m/s: " + orbit.reason;
        out.failed_speed = p, out.failed_from = x;
        break;
      }
      if (!accept(p, orbit, judge)) break;
    }
    // The sequential part: everything since the corrector, less the judging.
    add_since(sequential_mark, out.cost_sequential);
    out.cost_sequential.integrations -= out.cost_judging.integrations;
    out.cost_sequential.steps -= out.cost_judging.steps;
    out.cost_sequential.lane_steps -= out.cost_judging.lane_steps;
    out.sequential_monodromy_integrations = monodromy_integrations() - monodromies_before - judged_monodromies;
    out.sequential_points = static_cast<int>(c.points.size() - arclength_points);
  }
  const Mark measures_mark = mark();
  int branch = 0;
  for (size_t i = 0; i < c.points.size(); ++i) {
    const BranchPoint& b = c.points[i];
    ResponsePoint r;
    r.speed = b.p;
    r.stable = b.floquet.stable;
    r.max_multiplier = b.floquet.max_modulus;
    r.perturbation_growth = b.floquet.growth;
    r.stability_speed = i < stability_speed.size() && stability_speed[i] != 0.0 ? stability_speed[i] : b.p;
    r.held_memories = b.floquet.excluded;
    r.measures = map.measure(b.p, b.x, o.periods);
    r.event = to_string(b.event);
    r.event_speed = b.event_p;
    if (i > 0 && (r.stable != out.points.back().stable)) ++branch;
    r.branch = branch;
    // At a fold the branch turns: the stable side's own direction of travel
    // (the sign of its dp/ds) says which sweep runs into the fold; elsewhere
    // the step between the two points.
    const bool at_fold = b.event == Event::fold && i > 0;
    if (i > 0 && out.points.back().stable && !r.stable) {
      // Leaving a stable branch: the sweep in the continuation's direction of travel there jumps.
      const bool rising = at_fold ? c.points[i - 1].dp_ds > 0 : b.p > out.points.back().speed;
      Jump j;
      j.kind = r.event.empty() ? "stability_loss" : r.event;
      j.speed = r.event.empty() ? 0.5 * (b.p + out.points.back().speed) : b.event_p;
      j.sweep = rising ? "up" : "down";
      out.jumps.push_back(j);
    } else if (i > 0 && !out.points.back().stable && r.stable) {
      // Entering a stable branch: a sweep run against the direction of travel leaves it here.
      const bool rising = at_fold ? b.dp_ds > 0 : b.p > out.points.back().speed;
      Jump j;
      j.kind = r.event.empty() ? "stability_loss" : r.event;
      j.speed = r.event.empty() ? 0.5 * (b.p + out.points.back().speed) : b.event_p;
      j.sweep = rising ? "down" : "up";
      out.jumps.push_back(j);
    }
    if (r.stable && r.measures.roll_p2p_deg > out.peak_roll_p2p_deg)
      out.peak_roll_p2p_deg = r.measures.roll_p2p_deg, out.peak_speed = r.speed;
    out.points.push_back(r);
  }
  add_since(measures_mark, out.cost_measures);
  out.cost_measures.integrations = static_cast<long>(c.points.size()) * o.periods;  // measure() is not counted there
  out.integrations = period_integrations() - before + static_cast<long>(c.points.size()) * o.periods;  // + the measures
  out.steps = map.steps_taken() - steps_before;
  count_lanes();
  return out;
}

}  // namespace railcar::periodic
