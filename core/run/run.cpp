#include "core/run/run.hpp"

#include <chrono>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "components/schema/number_format.hpp"
#include "core/analysis/step_stability.hpp"
#include "core/assembler/metric_sources.hpp"
#include "core/integrator/rk4.hpp"
#include "core/integrator/wide_loop.hpp"
#include "core/run/derailment_cause.hpp"
#include "core/run/run_metrics.hpp"

namespace railcar {

std::vector<std::string> state_names(const Model& m) {
  std::vector<std::string> names = m.dof_names;
  for (const auto& n : m.dof_names) names.push_back(n + ".rate");
  return names;
}

std::vector<double> initial_state(const Model& m) {
  std::vector<double> y(2 * m.nq, 0.0);
  for (int k = 0; k < m.nq; ++k) y[k] = m.q0(k);
  return y;
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

namespace {

std::string fmt(double v) { return significant(v, 6); }

/// True if some connector coordinate or body stiffness acts on full DOF k.
bool restored(const Model& m, int k) {
  if (m.stiffness[k] != 0.0) return true;
  for (size_t i = 0; i < m.coords.dof.size(); ++i)
    if (m.coords.dof[i] == k && m.coords.coeff[i] != 0.0) return true;
  // A constrained DOF moves with the DOFs it depends on.
  return std::find(m.dep_full.begin(), m.dep_full.end(), k) != m.dep_full.end();
}

/// One pass over the states after a step: is every |y - y0| within its bound
/// (and no state NaN), and does some |y - y0| reach its |YMAX| so far? The
/// comparisons are done on the bit patterns, so that the loop vectorises (GCC
/// 12 does not vectorise a reduction over a double comparison): for doubles
/// >= 0, and NaN with its sign cleared, the order of the bit patterns as signed
/// 64-bit integers is the order of the values, with NaN above +infinity, and
/// every pattern is below 2^63, so a difference of two of them does not
/// overflow. bits(bound) - bits(|dy|) is negative exactly when |dy| > bound or
/// dy is NaN; bits(|YMAX|) - bits(|dy|) - 1 is negative exactly when |dy| >=
/// |YMAX|; the OR of the differences keeps any sign bit. (The bounds are > 0:
/// RunSettings.) The update pass below runs only on the steps where some state
/// reaches its YMAX (83 % of the listing car's first 2 s from Y0, fewer once a
/// run has settled: tests/framework/run_step_checks_test.cpp).
struct StepCheck {
  bool within_bounds, new_ymax;
};
RAILCAR_WIDE_LOOP StepCheck check_step(const double* __restrict y, const double* __restrict y0,
                                       const double* __restrict bound, const double* __restrict ymax_abs, int n) {
  std::int64_t out_of_bounds = 0, reaches_ymax = 0;
  for (int i = 0; i < n; ++i) {
    const std::int64_t magnitude = std::bit_cast<std::int64_t>(y[i] - y0[i]) & INT64_MAX;  // |dy|
    out_of_bounds |= std::bit_cast<std::int64_t>(bound[i]) - magnitude;
    reaches_ymax |= std::bit_cast<std::int64_t>(ymax_abs[i]) - magnitude - 1;
  }
  return {out_of_bounds >= 0, reaches_ymax < 0};
}

/// The listing's YMAX/TMAX: the deviation from Y0 of largest magnitude and its
/// time, the later one on a tie (`>=`, as the listing's MAIN). Selects instead
/// of branching, so that it vectorises; ymax_abs[i] = |ymax[i]|.
RAILCAR_WIDE_LOOP void update_ymax(const double* __restrict y, const double* __restrict y0, double t, int n,
                                   double* __restrict ymax, double* __restrict ymax_abs, double* __restrict tmax) {
  for (int i = 0; i < n; ++i) {
    const double dy = y[i] - y0[i], e = std::abs(dy);
    const double old = ymax[i], old_abs = ymax_abs[i], old_t = tmax[i];  // loaded first: if-converted
    const bool larger = __builtin_isgreaterequal(e, old_abs);  // `>=` without the trap on NaN: vectorises
    ymax[i] = larger ? dy : old;
    ymax_abs[i] = larger ? e : old_abs;
    tmax[i] = larger ? t : old_t;
  }
}

/// Why a state ran away when no input and no derailment explain it: the step, a
/// DOF with no restoring force, or a runaway the model lets happen.
std::string runaway_cause(const Model& m, double step, int dof) {
  const StepStability st = step_stability(m);
  if (const StiffElement* e = st.limiting(); e && step > st.stable_step) {
    return "likely cause: the step " + fmt(step) + " s is above the RK4 stability limit " + fmt(st.stable_step) +
           " s of " + e->name + " (" + e->type + ", |lambda| = " + fmt(e->eigenvalue) +
           " 1/s); use a step of at most " + fmt(st.recommended_step) + " s";
  }
  if (!restored(m, dof)) {
    return "likely cause: a runaway with no restoring force: no connector or body stiffness acts on '" +
           m.dof_names[dof] + "'";
  }
  return "likely cause: a runaway (the step " + fmt(step) + " s is within the stable-step estimate " +
         fmt(st.stable_step) + " s): nothing holds '" + m.dof_names[dof] +
         "' enough (a missing support, a negative effective stiffness or an input beyond the model)";
}

}  // namespace

std::string failure_reason(const Model& m, double t, double step, int state, double value, double initial,
                           double bound) {
  const std::vector<std::string> names = state_names(m);
  const bool rate = state >= m.nq;
  const int dof = rate ? state - m.nq : state;
  std::string what = "state '" + names[state] + "' ";
  if (!std::isfinite(value))
    what += "became " + fmt(value);
  else if (rate)
    what += "reached " + fmt(value) + " " + m.dof_unit(dof) + "/s (bound |rate| <= " + fmt(bound) + ")";
  else
    what += "moved " + fmt(value - initial) + " from its initial value (bound " + fmt(bound) + " m or rad)";
  // A flanged wheelset off its rails is a derailment in the model, not "nothing holds it".
  std::string cause = derailment_cause(m, state);
  if (cause.empty()) cause = runaway_cause(m, step, dof);
  return "failed at t = " + fmt(t) + " s: " + what + "; " + cause;
}

std::string failed_input(const Model& m, const Data& d) {
  for (size_t c = 0; c < d.rail_z.size(); ++c)
    if (!(std::abs(d.rail_z[c]) <= kMaxRailHeight))
      return "the rail input 'rail." + std::to_string(c / 2 + 1) + (c % 2 == 0 ? ".right" : ".left") + "' is " +
             fmt(d.rail_z[c]) + " m (" + (std::isfinite(d.rail_z[c]) ? "beyond " + fmt(kMaxRailHeight) + " m" : "not a number") +
             "): the track generator or measured profile gives an impossible height";
  const PluginConnectorBatch& pb = m.plugin_connectors;
  for (int i = 0; i < pb.count && static_cast<size_t>(i) < d.plugin_force.size(); ++i)
    if (!std::isfinite(d.plugin_force[static_cast<size_t>(i)]))
      return "connector '" + pb.names[i] + "' (" + pb.label[i] + ") returned the force " +
             fmt(d.plugin_force[static_cast<size_t>(i)]) + " N";
  return "";
}

RunState::RunState(const Model& m) : y(initial_state(m)), data(m) {}

RunOutput run(const Model& m, RailInput& rail, const RunSettings& s, const StepObserver& observer) {
  RunState state(m);
  return run_from(m, rail, s, state, observer);
}

RunLoop::RunLoop(const Model& m, RailInput& rail, const RunSettings& s, RunState& state, const StepObserver& observer)
    : m_(m),
      s_(s),
      observer_(observer),
      d_(state.data),
      start_(std::chrono::steady_clock::now()),
      n_(2 * m.nq),
      fresh_(!state.started),
      y0_(initial_state(m)) {
  out.ymax.assign(n_, 0.0);
  out.tmax.assign(n_, 0.0);
  // A continued run keeps its memories and lag; only the new rail input is
  // sampled at its own start (its pre-run), where a fresh first step would.
  if (!fresh_) sample_rail(d_, rail, 0.0, true);
  state.started = true;
  // The wheels: the laws with the wheel_load metric role, row 0's force of each.
  for (const MetricSource& w : metric_sources(m, MetricRole::wheel_load)) wheel_.push_back(w.flat);
  out.wheel_force_max.assign(wheel_.size(), -std::numeric_limits<double>::infinity());
  out.wheel_force_min.assign(wheel_.size(), std::numeric_limits<double>::infinity());
  // Per-state bound on |y - y0| (rates start at 0): one branch-free pass over
  // the 2 nq states after each step, then the YMAX pass, both written so that
  // they vectorise (no early exit, no branch per state: with a branch, the two
  // passes cost a fifth of a 5 s run on a profile). NaN fails the `<=` and is
  // caught by the same test.
  bound_.assign(n_, s.max_displacement);
  for (int i = m.nq; i < n_; ++i) bound_[i] = s.max_rate;
  // |YMAX| per state, kept beside YMAX so the pass does not recompute it.
  ymax_abs_.assign(n_, 0.0);
  t_new_ = t_ + s.step;
  more_ = t_new_ <= s.duration;
  state_next_ = s.state_every;
}

bool RunLoop::after_step(const std::vector<double>& y) {
  const int n = n_;
  const StepCheck check = check_step(y.data(), y0_.data(), bound_.data(), ymax_abs_.data(), n);
  if (!check.within_bounds) {
    // Name the worst state: a non-finite one, else the largest excess over its bound.
    int worst = 0;
    double excess = -1.0;
    for (int i = 0; i < n; ++i) {
      const double e = std::isfinite(y[i]) ? std::abs(y[i] - y0_[i]) / bound_[i] : kInf;
      if (e > excess) excess = e, worst = i;
    }
    out.status = RunStatus::failed;
    out.failed_state = worst;
    out.reason = failure_reason(m_, t_new_, s_.step, worst, y[worst], y0_[worst], bound_[worst]);
    // A bad input is the cause, whatever the model would suggest.
    if (const std::string input = failed_input(m_, d_); !input.empty())
      out.reason = out.reason.substr(0, out.reason.find("; likely cause: ")) + "; cause: " + input;
    // t_end: the last step that completed (t_ is still its time)
    return more_ = false;
  }
  if (check.new_ymax) update_ymax(y.data(), y0_.data(), t_new_, n, out.ymax.data(), ymax_abs_.data(), out.tmax.data());
  return after_checked(StepValues::of(y, d_), [&y]() -> const std::vector<double>& { return y; }, false, false);
}

bool RunLoop::after_lane_step(const StepValues& v, const std::function<const std::vector<double>&()>& fetch,
                              bool metrics_recorded, bool wheels_recorded) {
  return after_checked(v, fetch, metrics_recorded, wheels_recorded);
}

template <class Fetch>
bool RunLoop::after_checked(const StepValues& v, const Fetch& fetch, bool metrics_recorded, bool wheels_recorded) {
  ++out.steps;
  if (!wheels_recorded)
    for (size_t w = 0; w < wheel_.size(); ++w) {
      const double F = v.force_row(wheel_[w]);
      out.wheel_force_max[w] = std::max(out.wheel_force_max[w], F);
      out.wheel_force_min[w] = std::min(out.wheel_force_min[w], F);
    }
  if (s_.metrics && !metrics_recorded) s_.metrics->record(t_new_, v);
  if (s_.count) s_.count->steps = out.steps, s_.count->t = t_new_;
  if (s_.on_values) {
    if (s_.on_values(t_new_, v) && s_.on_state) s_.on_state(t_new_, fetch(), d_);
  } else if (s_.state_every > 0) {
    // out.steps % state_every == 0, counted (out.steps goes 1, 2, ...): no division a step.
    if (out.steps == state_next_) {
      state_next_ += s_.state_every;
      if (t_new_ > s_.state_after && s_.on_state) s_.on_state(t_new_, fetch(), d_);
    }
  } else if (s_.on_step) {
    s_.on_step(t_new_, fetch(), d_);
  }
  if (observer_ && out.steps % s_.every == 0) observer_(t_new_, fetch(), d_);
  t_ = t_new_;  // the listing's XNEW = XTNEW
  t_new_ = t_ + s_.step;
  if (s_.stop && s_.stop->load(std::memory_order_relaxed)) {
    out.status = RunStatus::interrupted;
    out.reason = "interrupted at t = " + std::to_string(t_) + " s";
    return more_ = false;
  }
  return more_ = t_new_ <= s_.duration;
}

RunOutput RunLoop::finish(const std::vector<double>& y) {
  out.t_end = t_;
  out.y = y;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return std::move(out);
}

RunOutput run_from(const Model& m, RailInput& rail, const RunSettings& s, RunState& state,
                   const StepObserver& observer) {
  RunLoop loop(m, rail, s, state, observer);
  Rk4 rk4(2 * m.nq);
  std::vector<double>& y = state.y;
  while (loop.more()) {
    double t = loop.t();  // rk4.step advances it (to loop.t_new(), the same sum)
    rk4.step(m, state.data, rail, t, y.data(), s.step, loop.first_step());
    loop.after_step(y);
  }
  return loop.finish(y);
}

}  // namespace railcar
