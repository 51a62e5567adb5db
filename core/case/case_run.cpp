#include "core/case/case_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>

#include "core/case/case_options.hpp"
#include "core/case/case_result.hpp"
#include "core/util/exit_codes.hpp"
#include "core/case/static_reference.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/run/acceleration.hpp"
#include "core/assembler/wheel_forces.hpp"
#include "core/output/csv_header.hpp"
#include "core/util/exact_number.hpp"

namespace railcar {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

MetricsOptions case_metrics_options(const AssemblySpec& spec, const Model& m, AarCase aar, double settle_time_s) {
  MetricsOptions o;
  o.carbodies = carbody_names(spec);
  o.aar_case = aar;
  o.settle_time_s = settle_time_s;
  // The equilibrium solver evaluates on its own generic-kernel copy (force_evaluation.hpp).
  try {
    o.statics = static_reference(m);
  } catch (const std::exception& e) {  // plugin code that throws (named by the force kernel)
    throw BadInput(std::string("the static equilibrium (before the run): ") + e.what());
  }
  return o;
}

int ride_sample_every(double step) {
  // The small margin keeps 0.0025 / 1e-4 at 25 despite its rounding.
  return std::max(1, static_cast<int>(std::floor(1.0 / (400.0 * step) * (1.0 + 1e-9))));
}

/// The carbody points' accelerations over t > settle, every `every` steps.
struct RideRecorder {
  const Model& m;
  int every;
  double settle;
  std::vector<int> points;  // indices into m.points
  std::vector<std::vector<double>> vertical, lateral;
  AccelerationProbe probe;
  RideRecorder(const Model& model, double step, double settle_time) : m(model), every(ride_sample_every(step)), settle(settle_time) {
    for (size_t p = 0; p < m.points.size(); ++p)
      if (m.points[p].carbody) points.push_back(static_cast<int>(p));
    vertical.resize(points.size());
    lateral.resize(points.size());
  }
  bool samples(long step, double t) const { return !points.empty() && t > settle && step % every == 0; }
  void record(long step, double t, const std::vector<double>& y, const Data& d) {
    if (!samples(step, t)) return;
    const std::vector<double>& ydot = probe(m, d, y);
    for (size_t i = 0; i < points.size(); ++i) {
      const BodyPoint& p = m.points[static_cast<size_t>(points[i])];
      vertical[i].push_back(p.along(false, ydot.data(), m.nq));
      lateral[i].push_back(p.along(true, ydot.data(), m.nq));
    }
  }
  std::vector<PointRide> result(double step) const {
    std::vector<PointRide> out;
    const double dt = every * step;
    for (size_t i = 0; i < points.size(); ++i) {
      const BodyPoint& p = m.points[static_cast<size_t>(points[i])];
      out.push_back({p.body, p.name, p.position.x(), ride_indices(vertical[i], dt, RideAxis::vertical),
                     ride_indices(lateral[i], dt, RideAxis::lateral), dt});
    }
    return out;
  }
};

/// The lateral accelerations of every body with a lateral DOF, on a car whose
/// wheelsets have lateral wheel/rail laws (wheelset_sources: role axle_lateral,
/// or a per-wheel law's wheel_side); nothing otherwise,
/// so that a vertical car's outputs are unchanged.
struct LateralRecorder {
  const Model& m;
  int every;
  double settle, speed;  // speed: for Chapter XI's window in distance
  std::vector<int> dofs;  // each body's lateral translation
  std::vector<std::vector<double>> a;
  double t_first = 0;  // the first sample's time from the run's start (after the settling time)
  AccelerationProbe probe;
  LateralRecorder(const Model& model, double step, double settle_time, double running_speed)
      : m(model), every(ride_sample_every(step)), settle(settle_time), speed(running_speed) {
    if (wheelset_sources(m).empty()) return;
    for (const std::string& b : m.body_names) {
      const int k = m.body_dof(b, DofKind::translation(Axis::y));
      if (k >= 0) dofs.push_back(k);
    }
    a.resize(dofs.size());
  }
  bool samples(long step, double t) const { return !dofs.empty() && t > settle && step % every == 0; }
  void record(long step, double t, const std::vector<double>& y, const Data& d) {
    if (!samples(step, t)) return;
    if (a[0].empty()) t_first = t;
    const std::vector<double>& ydot = probe(m, d, y);
    for (size_t i = 0; i < dofs.size(); ++i) a[i].push_back(ydot[static_cast<size_t>(m.nq + dofs[i])]);
  }
  std::vector<BodyLateral> result(double step) const {
    std::vector<BodyLateral> out;
    const double dt = every * step;
    for (size_t i = 0; i < dofs.size(); ++i)
      out.push_back({m.body_names[static_cast<size_t>(m.body_of(dofs[i]))], lateral_acceleration_metrics(a[i], dt, speed, t_first), dt});
    return out;
  }
};

/// Each wheel's L and V (core/assembler/wheel_forces.hpp) on a car whose
/// lateral wheel/rail laws declare their wheels, sampled like the ride records
/// over t > the settle time, for the derailment quotients; and whether each
/// wheel is past its law's contact table, at every step from the run's start
/// (a wheel climb in the settling time, or shorter than a sample interval, is
/// one too: the law's beyond_table hook, its placement without its forces);
/// nothing otherwise.
struct DerailmentRecorder {
  const Model& m;
  int every;
  double settle, speed;
  std::vector<WheelsetSource> sets;
  std::vector<MetricSource> contacts;
  std::vector<WheelRecord> wheels;  // two per wheelset, left then right
  // Per wheelset: its law's beyond_table, prepared (asked every step where the
  // law declares it and has a flange).
  std::vector<BeyondTableProbe> beyond;
  std::vector<char> every_step;
  bool any_every_step = false;
  std::string first_every_step;  // the first such law, "'name' (type)"
  double t_step = 0, t_sample = 0;  // the end of the last step and of the last sampled step seen
  DerailmentRecorder(const Model& model, double step, double settle_time, double running_speed)
      : m(model), every(ride_sample_every(step)), settle(settle_time), speed(running_speed), sets(wheelset_sources(model)),
        contacts(metric_sources(model, MetricRole::wheel_load)) {
    for (const WheelsetSource& w : sets) {
      const ConnectorTypeInfo& info = connector_info(w.law.type);
      const WheelPairForces rest = wheelset_rest(m, w);
      // Only a judged wheel (a flange) needs its flag at every step.
      beyond.emplace_back(m, w);
      every_step.push_back(beyond.back().declared() && !std::isnan(rest.flange_angle));
      if (every_step.back() && !any_every_step) first_every_step = "'" + w.name + "' (" + info.name + ")";
      any_every_step = any_every_step || every_step.back();
      for (int side = 0; side < 2; ++side) {
        WheelRecord r;
        r.flange_angle = rest.flange_angle;
        r.friction = rest.friction;
        r.static_load_N = rest.vertical[side];  // the law's own load at rest (replaced by the contact's where V is one)
        r.name = w.name + (side == 0 ? ".left" : ".right");
        r.axle = w.name;
        // The truck: the suffix the truck expansion appends ("creep_front_lead" -> "lead"), plot's one rule.
        r.truck = truck_suffix(w.name.substr(std::min(w.name.find('_'), w.name.size())));
        r.side = side;
        r.vertical_source = w.contact[side] >= 0 ? std::string(connector_info(contacts[static_cast<size_t>(w.contact[side])].type).name) +
                                                       " " + contacts[static_cast<size_t>(w.contact[side])].name
                                                 : "the law's own vertical load";
        wheels.push_back(r);
      }
    }
  }
  bool samples(long step, double) const { return !sets.empty() && (any_every_step || step % every == 0); }
  /// The running speed of wheelset k's law at this step (its speed slot, which
  /// set_running_speed writes), else the run's.
  double speed_of(size_t k) const {
    const double v = beyond[k].speed();
    return std::isnan(v) ? speed : v;
  }
  void record(long step, double t, const std::vector<double>& y, const Data& d) {
    if (!samples(step, t)) return;
    const double t_prev = t_step;
    t_step = t;
    for (size_t k = 0; k < sets.size(); ++k) {
      if (!every_step[k]) continue;
      bool past[2] = {false, false};
      beyond[k](y.data(), &d, past);
      for (int side = 0; side < 2; ++side) wheels[2 * k + static_cast<size_t>(side)].wheel_climb.add(t_prev, t, speed_of(k), past[side]);
    }
    if (step % every != 0) return;
    const double t_prev_sample = t_sample;
    t_sample = t;
    const bool forces = t > settle;
    for (size_t k = 0; k < sets.size(); ++k) {
      const WheelsetForces f = wheelset_forces(m, sets[k], contacts, y.data(), d);
      for (int side = 0; side < 2; ++side) {
        WheelRecord& r = wheels[2 * k + static_cast<size_t>(side)];
        // A law without beyond_table: its wheels() flag at the sampled steps, each for its interval.
        if (!every_step[k]) r.wheel_climb.add(t_prev_sample, t, speed_of(k), f.beyond_table[side]);
        if (!forces) continue;
        r.lateral.push_back(f.lateral[side]);
        r.vertical.push_back(f.vertical[side]);
        r.contact_angle.push_back(f.contact_angle[side]);
      }
    }
  }
  /// The static vertical loads: the metrics' (static equilibrium, else the weight
  /// shared) where V is a contact's, else the law's own load at rest.
  std::optional<DerailmentMetrics> result(double step, const MetricsSummary& metrics) {
    if (sets.empty()) return std::nullopt;
    std::vector<WheelRecord> rs = wheels;
    for (size_t k = 0; k < sets.size(); ++k)
      for (int side = 0; side < 2; ++side) {
        WheelRecord& r = rs[2 * k + static_cast<size_t>(side)];
        const int c = sets[k].contact[side];
        if (c >= 0 && static_cast<size_t>(c) < metrics.wheels.size())
          r.static_load_N = metrics.wheels[static_cast<size_t>(c)].static_load_N;
      }
    return derailment_metrics(rs, every * step, speed);
  }
};

CaseRun unrun_case(const Model& m, const MetricsOptions& o, RunStatus status, const std::string& reason) {
  CaseRun c;
  c.output.status = status;
  c.output.reason = reason;
  c.metrics = RunMetrics(m, o).summary();  // nothing recorded: NaN
  c.results = case_results(m, c.output, c.metrics);
  c.aar = aar_verdict(c.metrics, o);
  c.aar_carbodies = aar_verdicts_per_carbody(c.metrics, o);
  c.ride = RideRecorder(m, 1.0, 0.0).result(1.0);  // nothing recorded: NaN
  c.lateral = LateralRecorder(m, 1.0, 0.0, std::numeric_limits<double>::quiet_NaN()).result(1.0);
  c.derailment = DerailmentRecorder(m, 1.0, 0.0, 0.0).result(1.0, c.metrics);
  c.result = case_result(c);
  return c;
}

CaseRunner::CaseRunner(const AssemblySpec& spec, const Model& m, const CaseIo& io)
    : m_(m), io_(io), metrics_(m, *io.metrics), ride_(std::make_unique<RideRecorder>(m, spec.solver.step, io.metrics->settle_time_s)),
      lateral_(std::make_unique<LateralRecorder>(m, spec.solver.step, io.metrics->settle_time_s, spec.solver.speed)),
      derailment_(std::make_unique<DerailmentRecorder>(m, spec.solver.step, io.metrics->settle_time_s, spec.solver.speed)) {
  RunSettings& s = settings_;
  s.step = spec.solver.step;
  s.duration = spec.solver.duration;
  s.every = io.every;
  s.stop = io.stop;
  // The progress is looked at every 256 steps: a clock read per step would cost ~1 %.
  const double expected_steps = std::floor(s.duration / s.step);
  // The metrics every step from the step's values (RunSettings::metrics); the
  // recorders, which need the whole y and Data, at the steps they sample
  // (RunSettings::on_values).
  s.metrics = &metrics_;
  s.count = &count_;  // the step count the recorders and finish() read, kept by the run
  // A quiet progress (Mode::none) shows nothing, so it is no reason for a call a step.
  const bool shows_progress = io.progress && io.progress->mode() != Progress::Mode::none;
  if (shows_progress || io.report) {
    // A run that reports its progress (every 256 steps) decides in a call.
    s.on_values = [this, expected_steps](double t, const StepValues&) {
      const long k = count_.steps;
      if ((k & 255) == 0) {
        if (io_.progress) io_.progress->update(static_cast<double>(k) / expected_steps);
        if (io_.report) io_.report(static_cast<double>(k) / expected_steps);
      }
      return ride_->samples(k, t) || lateral_->samples(k, t) || derailment_->samples(k, t);
    };
  } else {
    // Without one (a sweep's cases, a quiet run), the recorders' samples() declared
    // (RunSettings::state_every, state_after), so no call a step: every
    // recorder samples every `every` steps (one period, from the run's
    // step), the ride and lateral ones after the settling time, the
    // derailment one from the start; a wheel-climb flag at every step (the
    // derailment recorder's samples(): a law with beyond_table and a flange)
    // makes it every step, the others keeping their own period in record().
    const bool ride = !ride_->points.empty() || !lateral_->dofs.empty(), derail = !derailment_->sets.empty();
    if (ride || derail) s.state_every = derail && derailment_->any_every_step ? 1 : ride_->every;
    if (!derail) s.state_after = ride_->settle;
  }
  s.on_state = [this](double t, const std::vector<double>& y, const Data& d) {
    ride_->record(count_.steps, t, y, d);
    lateral_->record(count_.steps, t, y, d);
    derailment_->record(count_.steps, t, y, d);
  };
  if (io.history) {
    std::ostream& h = *io.history;
    h << csv_header("t", "s");
    for (const auto& c : *io.channels) h << ',' << csv_header(c.name, c.unit);
    h << '\n';
    const bool accelerations = needs_acceleration(*io.channels);
    // A row is made in one buffer and written at once: exact_number's text
    // (write_csv_number), without a string per number or a stream insertion each.
    std::vector<char> row(static_cast<size_t>(kCsvNumberChars + 1) * (io.channels->size() + 1));
    observer_ = [&h, &io, &m, accelerations, probe = AccelerationProbe(), row = std::move(row)](
                    double t, const std::vector<double>& y, const Data& d) mutable {
      const double* ydot = accelerations ? probe(m, d, y).data() : nullptr;
      char* p = write_csv_number(row.data(), t);
      for (const auto& c : *io.channels) *p++ = ',', p = write_csv_number(p, c.value(y, d, ydot));
      *p++ = '\n';
      h.write(row.data(), p - row.data());
      if (io.sample) io.sample(t, y, d);
    };
  } else if (io.sample) {
    observer_ = io.sample;
  }
}

CaseRunner::~CaseRunner() = default;

std::string CaseRunner::every_step_state() const {
  if (settings_.state_every != 1 || !derailment_->any_every_step) return "";
  return "the wheel-climb flag of law " + derailment_->first_every_step +
         " is read at every step (its beyond_table hook, docs/metrics.md \"Wheel climb\")";
}

CaseRun CaseRunner::finish(RunOutput output) {
  CaseRun c;
  c.output = std::move(output);
  return finish(std::move(c));
}

CaseRun CaseRunner::finish(const std::exception& e) {
  // A plugin connector law or track profile that throws mid-run (its message names it).
  CaseRun c;
  c.output.status = RunStatus::failed;
  c.output.reason = e.what();
  c.output.steps = count_.steps;
  c.output.t_end = count_.t;
  return finish(std::move(c));
}

CaseRun CaseRunner::finish(CaseRun c) {
  const Model& m = m_;
  const CaseIo& io = io_;
  // Until the run loop detects it itself (the robust branch): a non-finite end state is a failure.
  if (c.output.status == RunStatus::completed)
    for (size_t i = 0; i < c.output.y.size(); ++i)
      if (!std::isfinite(c.output.y[i])) {
        c.output.status = RunStatus::failed;
        c.output.failed_state = static_cast<int>(i);
        c.output.reason = "the state became non-finite (NaN or Inf; " + state_names(m)[i] +
                          " at the end); the step may be too large for the stiffest connector";
        break;
      }
  if (io.progress) {
    if (c.output.status == RunStatus::completed) io.progress->update(1.0);
    io.progress->finish();
  }
  if (io.report && c.output.status == RunStatus::completed) io.report(1.0);
  if (io.history) io.history->flush();
  c.metrics = metrics_.summary();
  c.results = case_results(m, c.output, c.metrics);
  c.aar = aar_verdict(c.metrics, *io.metrics);
  c.aar_carbodies = aar_verdicts_per_carbody(c.metrics, *io.metrics);
  c.ride = ride_->result(settings_.step);
  c.lateral = lateral_->result(settings_.step);
  c.derailment = derailment_->result(settings_.step, c.metrics);
  c.result = case_result(c);  // the document every view reads (core/case/case_result.hpp)
  return c;
}

CaseRun CaseRunner::run(RailInput& rail) {
  try {
    return finish(railcar::run(m_, rail, settings_, observer_));
  } catch (const std::exception& e) {
    return finish(e);
  }
}

CaseRun run_case(const AssemblySpec& spec, const Model& m, RailInput& rail, const CaseIo& io) {
  return CaseRunner(spec, m, io).run(rail);
}

namespace {

// The results' names and units, in case_results() order: one definition.
constexpr std::pair<const char*, const char*> kResults[] = {
    {"carbody_roll_max_rad", "rad"},       {"carbody_roll_time_s", "s"},     {"carbody_bounce_max_m", "m"},
    {"carbody_bounce_time_s", "s"},        {"wheel_force_max_N", "N"},       {"wheel_force_max_over_static", "1"},
    {"wheel_force_min_N", "N"},            {"wheel_force_min_over_static", "1"}};

}  // namespace

const char* result_unit(size_t i) { return i < std::size(kResults) ? kResults[i].second : ""; }

Scalars case_results(const Model& m, const RunOutput& out, const MetricsSummary& metrics) {
  const bool have = !out.ymax.empty();
  const std::string carbody = metrics.carbodies.empty() ? std::string() : metrics.carbodies.front().name;
  auto extreme = [&](const DofKind& kind, bool time) {
    const int k = carbody.empty() ? -1 : m.body_dof(carbody, kind);
    if (!have || k < 0) return kNaN;
    return time ? out.tmax[static_cast<size_t>(k)] : out.ymax[static_cast<size_t>(k)];
  };
  // Each wheel over its own static load (the metrics': from the equilibrium).
  double fmax = kNaN, fmin = kNaN, rmax = kNaN, rmin = kNaN;
  for (size_t w = 0; w < out.wheel_force_max.size() && w < metrics.wheels.size(); ++w) {
    const double load = metrics.wheels[w].static_load_N;
    fmax = w == 0 ? out.wheel_force_max[w] : std::fmax(fmax, out.wheel_force_max[w]);
    fmin = w == 0 ? out.wheel_force_min[w] : std::fmin(fmin, out.wheel_force_min[w]);
    rmax = w == 0 ? out.wheel_force_max[w] / load : std::fmax(rmax, out.wheel_force_max[w] / load);
    rmin = w == 0 ? out.wheel_force_min[w] / load : std::fmin(rmin, out.wheel_force_min[w] / load);
  }
  const DofKind roll = DofKind::rotation(Axis::x), bounce = DofKind::translation(Axis::z);
  const double values[] = {extreme(roll, false), extreme(roll, true), extreme(bounce, false), extreme(bounce, true),
                           fmax, rmax, fmin, rmin};
  static_assert(std::size(values) == std::size(kResults));
  Scalars r;
  for (size_t i = 0; i < std::size(kResults); ++i) r.emplace_back(kResults[i].first, values[i]);
  return r;
}

std::string ymax_csv(const Model& m, const RunOutput& out) {
  std::ostringstream s;
  // ymax is in each row's own unit (its state's, from the channel definitions).
  s << "index,name,unit,ymax," << csv_header("tmax", "s") << "\n";
  const std::vector<HistoryChannel> states = all_history_channels(m);  // the 2 nq states come first
  const std::vector<std::string> names = state_names(m);
  if (out.ymax.size() != names.size()) return s.str();  // the run threw before it finished
  for (size_t i = 0; i < names.size(); ++i)
    s << (i + 1) << ',' << names[i] << ',' << states[i].unit << ',' << exact_number(out.ymax[i]) << ','
      << exact_number(out.tmax[i]) << '\n';
  return s.str();
}

}  // namespace railcar
