#include "core/studies/periodic/car_period_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/analysis/rest_start.hpp"
#include "core/integrator/rk4.hpp"
#include "core/plugins/periodic_generators.hpp"
#include "core/rail/reference_tracks.hpp"

namespace railcar::periodic {

namespace {
/// Scales of the state components: 1 mm or 1 mrad, 1 cm/s or 1 cram/s, a
/// slider memory 1 mm (it is a displacement), a lagged acceleration 1 m/s^2.
constexpr double kPosition = 1e-3, kRate = 1e-2, kMemory = 1e-3, kAcceleration = 1.0;

double number(const ParameterValues& v, const std::string& key) {
  const auto it = v.numbers.find(key);
  if (it == v.numbers.end()) throw std::invalid_argument("the harmonic track has no '" + key + "'");
  return it->second;
}
}  // namespace

double track_wavelength(const AssemblySpec& spec) {
  const RailSpec& r = spec.rail;
  if (!periodic_generator(r.generator))
    throw std::invalid_argument("the track is " + (r.generator.empty() ? "the built-in '" + r.type + "'" : "'" + r.generator + "'") +
                                ": periodic responses need the periodic track " + periodic_track_options());
  if (!r.overlays.empty())
    throw std::invalid_argument("the track has [[rail.overlay]] defects on top of it, so it does not repeat");
  const std::string input = r.generator_values.words.count("input") ? r.generator_values.words.at("input") : "twist_roll";
  if (input == "section_5_1") return 0.5 * number(r.generator_values, "period");  // |sin| repeats every half PERIOD
  return number(r.generator_values, "rail_length");
}

CarPeriodMap::CarPeriodMap(const AssemblySpec& spec, const Model& m, MetricsOptions metrics)
    : spec_(spec), m_(m), metrics_(std::move(metrics)), d_(m), rk4_(2 * m.nq), y_(2 * m.nq) {
  wavelength_ = track_wavelength(spec_);
  const ParameterValues& v = spec_.rail.generator_values;
  const std::string input = v.words.count("input") ? v.words.at("input") : "twist_roll";
  double stagger = 0.5 * number(v, "rail_length");  // twist_roll: the right rail half a rail behind
  if (input == "section_5_1") {
    stagger = number(v, "stagger");
    if (stagger < 0) stagger = 0.25 * number(v, "period");
  }
  // Both rails repeat from lead_in + ramp + stagger on; one more wavelength of margin.
  lead_distance_ = number(v, "lead_in") + number(v, "ramp_length") + stagger + wavelength_;
  metrics_.settle_time_s = 0;
  const int ni = m_.ni;
  n_ = 2 * ni + static_cast<int>(d_.slip.size()) + static_cast<int>(m_.kernel.lag_cols.size()) +
       static_cast<int>(d_.plugin_memory.size());
  scale_.assign(n_, kMemory);
  for (int j = 0; j < ni; ++j) scale_[j] = kPosition, scale_[ni + j] = kRate;
  for (size_t k = 0; k < m_.kernel.lag_cols.size(); ++k) scale_[2 * ni + d_.slip.size() + k] = kAcceleration;
}

std::vector<int> CarPeriodMap::memory_components() const {
  std::vector<int> k(d_.slip.size());
  for (size_t i = 0; i < k.size(); ++i) k[i] = 2 * m_.ni + static_cast<int>(i);
  return k;
}

std::string CarPeriodMap::component_name(int i) const {
  const int ni = m_.ni, ns = static_cast<int>(d_.slip.size()), nl = static_cast<int>(m_.kernel.lag_cols.size());
  if (i < ni) return m_.dof_names[m_.indep_full[i]];
  if (i < 2 * ni) return m_.dof_names[m_.indep_full[i - ni]] + " rate";
  if (i < 2 * ni + ns) return "slider " + std::to_string(i - 2 * ni) + " memory";
  if (i < 2 * ni + ns + nl) return "lagged acceleration " + std::to_string(i - 2 * ni - ns);
  return "plugin memory " + std::to_string(i - 2 * ni - ns - nl);
}

std::vector<int> CarPeriodMap::lateral_components() const {
  std::vector<int> k;
  for (int j = 0; j < m_.ni; ++j) {
    const DofKind& d = m_.dof_kinds[m_.indep_full[j]];
    if ((d.motion == DofKind::Motion::translation && d.axis == Axis::y) ||
        (d.motion == DofKind::Motion::rotation && d.axis == Axis::z))
      k.push_back(j), k.push_back(m_.ni + j);
  }
  std::sort(k.begin(), k.end());
  return k;
}

long CarPeriodMap::steps_per_period(double speed) const {
  return std::max(1L, static_cast<long>(std::ceil(1.02 * period(speed) / spec_.solver.step)));
}

void CarPeriodMap::use_speed(double speed) {
  const double T = period(speed);
  // The held discretisation, unless the speed has moved so far that its step
  // would exceed the file's (then the one of this speed, held from now on).
  if (held_steps_ == 0 || T / static_cast<double>(held_steps_) > spec_.solver.step) held_steps_ = steps_per_period(speed);
  steps_ = held_steps_;
  h_ = T / static_cast<double>(steps_);
  if (rail_ && speed == speed_) return;
  speed_ = speed;
  // The rear axle at s = (start distance - axle spread) + V t: t0 the first
  // whole period at which it is past lead_distance_.
  const double spread = m_.axle_x.front() - m_.axle_x.back();
  const double s0 = spec_.rail.start_distance ? *spec_.rail.start_distance : spread;
  const double rear0 = s0 - spread;
  t0_ = std::max(0.0, std::ceil((lead_distance_ - rear0) / wavelength_)) * T;
  AssemblySpec s = spec_;
  s.solver.speed = speed;
  s.solver.step = h_;
  s.solver.duration = t0_ + 2 * T;
  // Enough rails for the lead axle at t0 + 2T.
  const double lead_end = s0 + speed * s.solver.duration;
  double& cycles = s.rail.generator_values.numbers["cycles"];
  cycles = std::max(cycles, std::ceil(lead_end / wavelength_) + 2);
  rail_ = make_rail_input(s, m_, 0.0);
}

void CarPeriodMap::unpack(const std::vector<double>& x) {
  const int ni = m_.ni;
  for (int j = 0; j < ni; ++j) {
    y_[m_.indep_full[j]] = x[j];
    y_[m_.nq + m_.indep_full[j]] = x[ni + j];
  }
  for (size_t i = 0; i < m_.dep_full.size(); ++i) {
    double q = 0, qd = 0;
    for (int e = m_.dep_start[i]; e < m_.dep_start[i + 1]; ++e) {
      q += m_.dep_coef[e] * x[m_.dep_col[e]];
      qd += m_.dep_coef[e] * x[ni + m_.dep_col[e]];
    }
    y_[m_.dep_full[i]] = q, y_[m_.nq + m_.dep_full[i]] = qd;
  }
  size_t k = 2 * ni;
  for (double& s : d_.slip) s = x[k++];
  for (int c : m_.kernel.lag_cols) d_.qdd_prev[c] = x[k++];
  for (double& s : d_.plugin_memory) s = x[k++];
}

void CarPeriodMap::pack(std::vector<double>& x) const {
  const int ni = m_.ni;
  x.resize(n_);
  for (int j = 0; j < ni; ++j) x[j] = y_[m_.indep_full[j]], x[ni + j] = y_[m_.nq + m_.indep_full[j]];
  size_t k = 2 * ni;
  for (double s : d_.slip) x[k++] = s;
  for (int c : m_.kernel.lag_cols) x[k++] = d_.qdd_prev[c];
  for (double s : d_.plugin_memory) x[k++] = s;
}

bool CarPeriodMap::one_period(const StepObserver& observer) {
  double t = t0_;
  sample_rail(d_, *rail_, t, true);
  for (long k = 0; k < steps_; ++k) {
    rk4_.step(m_, d_, *rail_, t, y_.data(), h_, false);
    if (observer) observer((k + 1) * h_, y_, d_);
  }
  steps_taken_ += steps_;
  for (int i = 0; i < 2 * m_.nq; ++i)
    if (!std::isfinite(y_[i]) || std::abs(y_[i]) > 1e3) return false;  // far beyond any car: runaway
  return true;
}

bool CarPeriodMap::advance(double speed, int periods, std::vector<double>& x) {
  // A corrector step can overshoot to a speed the track cannot be run at: a failed integration, not an error.
  if (!(speed >= 0.1 * wavelength_ / 10.0 && speed <= 200.0)) return false;
  use_speed(speed);
  for (int p = 0; p < periods; ++p) {
    unpack(x);
    if (!one_period({})) return false;
    pack(x);
  }
  return true;
}

std::vector<double> CarPeriodMap::rest_state() const {
  const RestStart r = rest_initial_state(m_);
  std::vector<double> x(n_, 0.0);
  for (int j = 0; j < m_.ni; ++j) x[j] = r.y[m_.indep_full[j]];
  for (size_t k = 0; k < r.slip.size() && k < d_.slip.size(); ++k) x[2 * m_.ni + k] = r.slip[k];
  return x;
}

PeriodMeasures CarPeriodMap::measure(double speed, const std::vector<double>& x, int periods) {
  const long held = held_steps_;
  held_steps_ = steps_per_period(speed);
  use_speed(speed);
  held_steps_ = held;
  unpack(x);
  RunMetrics metrics(m_, metrics_);
  PeriodMeasures out;
  const double T = period(speed);
  for (int p = 0; p < periods; ++p) {
    // Each period is integrated from t0 (the track repeats); the metrics see one time line.
    if (p > 0) {
      std::vector<double> xp;
      pack(xp);
      unpack(xp);
    }
    if (!one_period([&](double t, const std::vector<double>& y, const Data& d) { metrics.record(p * T + t, y, d); })) {
      out.roll_p2p_deg = out.wheel_load_ratio_min = out.sidebearer_contact_fraction = NAN;
      return out;
    }
  }
  const MetricsSummary s = metrics.summary();
  out.roll_p2p_deg = s.roll_p2p_rad * 180.0 / std::numbers::pi;
  out.wheel_load_ratio_min = s.wheel_load_ratio_min;
  out.sidebearer_contact_fraction = s.sidebearer_contact_time_s / (periods * T);
  return out;
}

}  // namespace railcar::periodic
