#include "core/studies/periodic/car_period_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <typeinfo>

#include "core/analysis/rest_start.hpp"
#include "core/integrator/lane_rk4.hpp"
#include "core/integrator/rk4.hpp"
#include "core/kernel/lane_batch.hpp"
#include "core/plugins/periodic_generators.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/rail/profile_rail.hpp"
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
/// A lane's rail input in a batch of the period map: its own input for its
/// first call and its own updates, and in a lane update (LaneRk4's stages)
/// the lanes at one speed and one time sampled once, the values written into
/// each of them. The lanes of a monodromy are all at the same speed, t0 and
/// step, so at the same times on the same track: one profile sample a stage
/// instead of one a lane. Only where the lanes' inputs are of one type whose
/// updates are a function of t alone (RailInput::stateless_updates: a
/// ProfileRail without the listing's index pattern); else each lane on its
/// own, as without it. Each lane gets its own update()'s bits (the same
/// input type, speed and t: the same values; RailInput::update_lanes).
///
/// Across speeds (`across`: the map's shared rail samples, CarPeriodMap's
/// `shared_samples`): the lanes of one step count N per period and one t0
/// (t0 = n0 T, n0 the same at every speed) are at one distance along the
/// track at every stage of a batch step, whatever their speeds (lane l at
/// step k is at s_0 + V_l (n0 + (k + c) / N) T_l = s_0 + (n0 + (k + c) / N) L),
/// so their inputs, ProfileRails on one profile, are sampled once, at the
/// first such lane's distances, and each lane's rates scaled by its own speed
/// (ProfileRail::update_lanes_at_distance): each lane's own values up to the
/// rounding of its distance (the first lane's and any lane's at its speed
/// and time bit for bit).
class SharedRail : public RailInput {
 public:
  SharedRail(RailInput* inner, const double* speed, int channels, const long* steps = nullptr,
             const long* t0_periods = nullptr, bool across = false)
      : inner_(inner), speed_(speed), channels_(channels), steps_(steps), t0_periods_(t0_periods),
        profile_(across && steps && t0_periods ? dynamic_cast<ProfileRail*>(inner) : nullptr) {}
  void update(double t, bool first_call, double* z, double* zd) override { inner_->update(t, first_call, z, zd); }
  void update_with_lateral(double t, bool first_call, double* z, double* zd, double* y, double* yd,
                           int channels) override {
    inner_->update_with_lateral(t, first_call, z, zd, y, yd, channels);
  }
  bool update_lanes(RailInput* const* inputs, const double* t, unsigned& active, const LaneRails& out,
                    std::exception_ptr* error) override {
    const int W = out.lanes;
    auto lane = [&](int l) { return static_cast<SharedRail*>(inputs[l]); };
    const RailInput* first = nullptr;  // the first active lane's input: every other of its type
    for (int l = 0; l < W; ++l) {
      if (!(active >> l & 1u)) continue;
      const RailInput& p = *lane(l)->inner_;
      if (!first) first = &p;
      if (!p.stateless_updates() || typeid(p) != typeid(*first)) return false;
    }
    unsigned left = active;
    for (int l0 = 0; l0 < W; ++l0) {
      if (!(left >> l0 & 1u)) continue;
      SharedRail& r = *lane(l0);
      if (r.profile_) {
        // Every lane left at l0's step count and t0: at l0's distances.
        unsigned group = 0;
        const ProfileRail* rails[8] = {};
        for (int l = l0; l < W && l < 8; ++l) {
          const SharedRail& q = *lane(l);
          if (!(left >> l & 1u) || !q.profile_ || *q.steps_ != *r.steps_ || *q.t0_periods_ != *r.t0_periods_) continue;
          group |= 1u << l;
          rails[l] = q.profile_;
        }
        if (r.profile_->update_lanes_at_distance(t[l0], rails, group, active, out, error)) {
          left &= ~group;
          continue;
        }
      }
      z_.resize(r.channels_), zd_.resize(r.channels_), y_.resize(r.channels_), yd_.resize(r.channels_);
      std::exception_ptr failed;
      try {
        if (out.y) r.inner_->update_with_lateral(t[l0], false, z_.data(), zd_.data(), y_.data(), yd_.data(), r.channels_);
        else r.inner_->update(t[l0], false, z_.data(), zd_.data());
      } catch (...) {
        failed = std::current_exception();
      }
      // Every lane left at l0's speed and time (bit for bit) takes these values.
      for (int l = l0; l < W; ++l) {
        if (!(left >> l & 1u) || *lane(l)->speed_ != *r.speed_ || t[l] != t[l0]) continue;
        left &= ~(1u << l);
        if (failed) {
          error[l] = failed;
          active &= ~(1u << l);
          continue;
        }
        for (int c = 0; c < r.channels_; ++c) {
          const int j = c * W + l;
          out.z[j] = z_[c], out.zd[j] = zd_[c];
          if (out.y) out.y[j] = y_[c], out.yd[j] = yd_[c];
        }
      }
    }
    return true;
  }

 private:
  RailInput* inner_;
  const double* speed_;  // the lane's leg's speed
  int channels_;
  const long *steps_, *t0_periods_;  // the lane's leg's steps per period and t0 / T
  ProfileRail* profile_;             // inner_ where the lanes share samples across speeds, else null
  std::vector<double> z_, zd_, y_, yd_;  // update_lanes' scratch (on the first active lane's input)
};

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

CarPeriodMap::CarPeriodMap(const AssemblySpec& spec, const Model& m, MetricsOptions metrics, int lanes,
                           bool shared_samples)
    : spec_(spec), m_(m), metrics_(std::move(metrics)), d_(m), rk4_(2 * m.nq), y_(2 * m.nq),
      shared_samples_(shared_samples) {
  if (lanes != 0 && lanes != 1 && lanes != 4 && lanes != 8)
    throw std::invalid_argument("lanes: expected 0 (auto), 1, 4 or 8, not " + std::to_string(lanes));
  lanes_ = lanes == 0 ? auto_lanes(m_, &lanes_note_) : lanes;
  if (lanes_ > 1 && !lanes_of(lanes_)) lanes_ = 1;  // lanes_note_ says why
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

CarPeriodMap::~CarPeriodMap() = default;

long CarPeriodMap::steps_per_period(double speed) const {
  const long n = std::max(1L, static_cast<long>(std::ceil(1.02 * period(speed) / spec_.solver.step)));
  if (!shared_samples_) return n;
  // Shared rail samples: the next multiple of kSharedStepQuantum, one step
  // count over a band of speeds (docs/periodic.md, "Shared rail samples").
  return (n + kSharedStepQuantum - 1) / kSharedStepQuantum * kSharedStepQuantum;
}

void CarPeriodMap::use_speed(double speed, Leg& leg) {
  const double T = period(speed);
  // The held discretisation, unless the speed has moved so far that its step
  // would exceed the file's (then the one of this speed, held from now on).
  if (held_steps_ == 0 || T / static_cast<double>(held_steps_) > spec_.solver.step) held_steps_ = steps_per_period(speed);
  leg.steps = held_steps_;
  leg.h = T / static_cast<double>(leg.steps);
  if (leg.rail && speed == leg.speed) return;
  leg.speed = speed;
  // The rear axle at s = (start distance - axle spread) + V t: t0 the first
  // whole period at which it is past lead_distance_.
  const double spread = m_.axle_x.front() - m_.axle_x.back();
  const double s0 = spec_.rail.start_distance ? *spec_.rail.start_distance : spread;
  const double rear0 = s0 - spread;
  leg.t0_periods = static_cast<long>(std::max(0.0, std::ceil((lead_distance_ - rear0) / wavelength_)));
  leg.t0 = static_cast<double>(leg.t0_periods) * T;
  AssemblySpec s = spec_;
  s.solver.speed = speed;
  s.solver.step = leg.h;
  s.solver.duration = leg.t0 + 2 * T;
  // Enough rails for the lead axle at t0 + 2T.
  const double lead_end = s0 + speed * s.solver.duration;
  double& cycles = s.rail.generator_values.numbers["cycles"];
  cycles = std::max(cycles, std::ceil(lead_end / wavelength_) + 2);
  leg.rail = make_rail_input(s, m_, 0.0);
  if (!shared_samples_) return;
  // Shared rail samples: every leg's ProfileRail on one profile object (a
  // periodic track is a function of distance alone: the harmonic generator
  // reads no speed), made again only if the rails it must cover change.
  const auto* own = dynamic_cast<const ProfileRail*>(leg.rail.get());
  if (!own || own->listing_indices() || !s.rail.generator_entry) return;
  if (!one_profile_ || one_profile_cycles_ != cycles) {
    one_profile_ = make_generator_profile(s.rail, s.solver, m_.axle_x);
    one_profile_cycles_ = cycles;
  }
  leg.rail = std::make_unique<ProfileRail>(one_profile_, m_.axle_x, speed, leg.h, start_distance(s.rail, m_.axle_x),
                                           false, s.rail.generator_entry->label());
}

void CarPeriodMap::unpack(const std::vector<double>& x, std::vector<double>& y, Data& d) const {
  const int ni = m_.ni;
  for (int j = 0; j < ni; ++j) {
    y[m_.indep_full[j]] = x[j];
    y[m_.nq + m_.indep_full[j]] = x[ni + j];
  }
  for (size_t i = 0; i < m_.dep_full.size(); ++i) {
    double q = 0, qd = 0;
    for (int e = m_.dep_start[i]; e < m_.dep_start[i + 1]; ++e) {
      q += m_.dep_coef[e] * x[m_.dep_col[e]];
      qd += m_.dep_coef[e] * x[ni + m_.dep_col[e]];
    }
    y[m_.dep_full[i]] = q, y[m_.nq + m_.dep_full[i]] = qd;
  }
  size_t k = 2 * ni;
  for (double& s : d.slip) s = x[k++];
  for (int c : m_.kernel.lag_cols) d.qdd_prev[c] = x[k++];
  for (double& s : d.plugin_memory) s = x[k++];
}

void CarPeriodMap::pack(const std::vector<double>& y, const Data& d, std::vector<double>& x) const {
  const int ni = m_.ni;
  x.resize(n_);
  for (int j = 0; j < ni; ++j) x[j] = y[m_.indep_full[j]], x[ni + j] = y[m_.nq + m_.indep_full[j]];
  size_t k = 2 * ni;
  for (double s : d.slip) x[k++] = s;
  for (int c : m_.kernel.lag_cols) x[k++] = d.qdd_prev[c];
  for (double s : d.plugin_memory) x[k++] = s;
}

bool CarPeriodMap::sane(const std::vector<double>& y) const {
  for (int i = 0; i < 2 * m_.nq; ++i)
    if (!std::isfinite(y[i]) || std::abs(y[i]) > 1e3) return false;  // far beyond any car: runaway
  return true;
}

bool CarPeriodMap::one_period(const StepObserver& observer) {
  double t = leg_.t0;
  sample_rail(d_, *leg_.rail, t, true);
  for (long k = 0; k < leg_.steps; ++k) {
    rk4_.step(m_, d_, *leg_.rail, t, y_.data(), leg_.h, false);
    if (observer) observer((k + 1) * leg_.h, y_, d_);
  }
  steps_taken_ += leg_.steps;
  return sane(y_);
}

/// A speed the track cannot be run at (a corrector step can overshoot to one): a failed integration, not an error.
static bool runnable(double speed, double wavelength) { return speed >= 0.1 * wavelength / 10.0 && speed <= 200.0; }

bool CarPeriodMap::advance(double speed, int periods, std::vector<double>& x) {
  if (!runnable(speed, wavelength_)) return false;
  use_speed(speed, leg_);
  for (int p = 0; p < periods; ++p) {
    unpack(x, y_, d_);
    if (!one_period({})) return false;
    pack(y_, d_, x);
  }
  return true;
}

CarPeriodMap::Lanes* CarPeriodMap::lanes_of(int w) {
  const int i = w == 8 ? 1 : 0;
  if (!lanes_tried_[i]) {
    lanes_tried_[i] = true;
    std::string why;
    std::shared_ptr<const LaneKernel> kernel;
    if (!m_.compiled_kernel) why = "the generic kernel has no lanes";
    else kernel = compile_lane_kernel(m_, w, &why, LaneConstants::shared);  // every lane is this one car
    if (!kernel) {
      if (lanes_note_.empty()) lanes_note_ = "no lane kernel of " + std::to_string(w) + " lanes: " + why;
      return nullptr;
    }
    auto l = std::make_unique<Lanes>();
    l->kernel = kernel;
    l->batch = std::make_unique<LaneBatch>(kernel, std::vector<const Model*>(static_cast<size_t>(w), &m_));
    l->rk4 = std::make_unique<LaneRk4>(*l->batch);
    l->legs.resize(w);
    l->data.assign(w, Data(m_));
    l->y.assign(w, std::vector<double>(2 * m_.nq, 0.0));
    lanes_by_width_[i] = std::move(l);
  }
  return lanes_by_width_[i].get();
}

void CarPeriodMap::advance_all(const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                               std::vector<char>& ok) {
  advance_chunks(speeds, periods, xs, ok, false);
}

void CarPeriodMap::advance_each(const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                                std::vector<char>& ok) {
  advance_chunks(speeds, periods, xs, ok, true);
}

void CarPeriodMap::advance_chunks(const std::vector<double>& speeds, int periods, std::vector<std::vector<double>>& xs,
                                  std::vector<char>& ok, bool own_speeds) {
  const size_t C = xs.size();
  ok.assign(C, 0);
  // Chunk by chunk (each chunk's lanes in turn: their use_speed calls in
  // advance()'s order). advance_all stops at the first that fails;
  // advance_each (own_speeds) runs every integration at its own speed and
  // discretisation, and a failure is only its own.
  for (size_t first = 0; first < C;) {
    Lanes* lanes = chunk_lanes(C - first);
    const size_t count = lanes ? std::min(C - first, static_cast<size_t>(lanes->batch->lanes())) : 1;
    if (lanes) {
      advance_lanes(*lanes, speeds, periods, xs, first, count, ok, own_speeds);
    } else {
      if (own_speeds) fix_discretisation(speeds[first]);
      ok[first] = advance(speeds[first], periods, xs[first]);
    }
    if (!own_speeds)
      for (size_t i = first; i < first + count; ++i)
        if (!ok[i]) return;
    first += count;
  }
}

CarPeriodMap::Lanes* CarPeriodMap::chunk_lanes(size_t left) {
  // A chunk in W lanes costs about as much as a full one: W x 0.31 (8
  // lanes) or W x 0.49 (4 lanes) of a period integration on its own
  // (bench/periodic_lanes_bench.cpp, the corrected car, docs/periodic.md
  // "Lanes"). So 8 lanes take a chunk of at least 5, 4 lanes one of 3 or
  // 4, and 1 or 2 run one at a time.
  Lanes* lanes = nullptr;
  if (lanes_ == 8 && left >= 5) lanes = lanes_of(8);
  if (!lanes && lanes_ >= 4 && left >= 3) lanes = lanes_of(4);
  if (!lanes && lanes_ == 8 && left >= 3) lanes = lanes_of(8);  // no 4-lane kernel: 8 lanes, part empty
  return lanes;
}


void CarPeriodMap::advance_lanes(Lanes& L, const std::vector<double>& speeds, int periods,
                                 std::vector<std::vector<double>>& xs, size_t first, size_t count,
                                 std::vector<char>& ok, bool own_discretisation) {
  LaneBatch& b = *L.batch;
  const int W = b.lanes(), n = 2 * m_.nq, C = static_cast<int>(count);
  // The discretisation and rail of each lane, as advance() would set them in
  // turn: a lane whose speed cannot be run ends the turn there (advance()
  // returns false before its use_speed); with own_discretisation each lane's
  // is fixed at its own speed, and a lane that cannot be run fails alone.
  int runs = C;
  std::vector<long> held_after(C);
  std::vector<char> can(C, 1);
  for (int l = 0; l < C; ++l) {
    if (!runnable(speeds[first + l], wavelength_)) {
      can[l] = 0;
      if (own_discretisation) continue;
      runs = l;
      break;
    }
    if (own_discretisation) fix_discretisation(speeds[first + l]);
    use_speed(speeds[first + l], L.legs[l]);
    held_after[l] = held_steps_;
  }
  std::vector<double> Y(static_cast<size_t>(n) * W, 0.0), t(W, 0.0), h(W, 0.0);
  std::vector<RailInput*> rails(W, nullptr);
  std::vector<Data*> data(W, nullptr);
  std::vector<std::exception_ptr> error(W);
  std::vector<char> alive(W, 0);
  std::vector<std::unique_ptr<SharedRail>> shared(runs);
  for (int l = 0; l < runs; ++l) {
    if (!can[l]) continue;
    shared[l] = std::make_unique<SharedRail>(L.legs[l].rail.get(), &L.legs[l].speed,
                                             static_cast<int>(L.data[l].rail_z.size()), &L.legs[l].steps,
                                             &L.legs[l].t0_periods, shared_samples_);
    alive[l] = 1, rails[l] = shared[l].get(), data[l] = &L.data[l];
  }
  std::vector<long> taken(W, 0);  // each lane's steps (cost accounting)
  for (int p = 0; p < periods; ++p) {
    // Each lane from its packed state at t0, as advance() starts a period.
    b.active = 0;
    long steps = 0;
    for (int l = 0; l < runs; ++l) {
      if (!alive[l]) continue;
      Leg& g = L.legs[l];
      unpack(xs[first + l], L.y[l], L.data[l]);
      t[l] = g.t0;
      h[l] = g.h;
      try {
        sample_rail(L.data[l], *g.rail, t[l], true);
      } catch (...) {
        error[l] = std::current_exception();
        alive[l] = 0;
        continue;
      }
      b.gather(l, L.data[l]);
      for (int i = 0; i < n; ++i) Y[static_cast<size_t>(i) * W + l] = L.y[l][i];
      b.active |= 1u << l;
      steps = std::max(steps, g.steps);
    }
    // The lanes without an integration carry a live lane's state and step:
    // finite values, never read.
    int donor = -1;
    for (int l = 0; l < W && donor < 0; ++l)
      if (b.active >> l & 1u) donor = l;
    if (donor < 0) break;
    for (int l = 0; l < W; ++l) {
      if (b.active >> l & 1u) continue;
      for (int i = 0; i < n; ++i) Y[static_cast<size_t>(i) * W + l] = Y[static_cast<size_t>(i) * W + donor];
      t[l] = t[donor], h[l] = h[donor];
    }
    // A lane leaves the batch after its own steps (the held discretisation
    // makes them the same for every lane of one speed); its state is taken
    // out then, since the stages go on updating every lane's values.
    auto take_out = [&](int l) {
      for (int i = 0; i < n; ++i) L.y[l][i] = Y[static_cast<size_t>(i) * W + l];
      b.scatter(l, L.data[l]);
      b.active &= ~(1u << l);
      taken[l] += L.legs[l].steps;
      if (!sane(L.y[l])) {
        alive[l] = 0;
        return;
      }
      pack(L.y[l], L.data[l], xs[first + l]);
    };
    for (long k = 0; k < steps && b.active; ++k) {
      L.rk4->step(b, t.data(), Y.data(), h.data(), rails, data, error);
      ++batch_steps_taken_;
      for (int l = 0; l < runs; ++l) {
        if (error[l]) alive[l] = 0;  // its rail input or plugin law threw: it left the batch
        else if ((b.active >> l & 1u) && k + 1 == L.legs[l].steps) take_out(l);
      }
    }
  }
  // Per lane in turn, as advance() would have ended: an exception thrown is
  // advance()'s; else each lane's verdict, up to the first that fails.
  for (int l = 0; l < runs; ++l) {
    steps_taken_ += taken[l];
    lane_steps_taken_ += taken[l];
    if (error[l]) std::rethrow_exception(error[l]);
    ok[first + l] = alive[l];
    if (!alive[l] && !own_discretisation) {
      held_steps_ = held_after[l];  // advance() in turn stops here
      break;
    }
  }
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
  use_speed(speed, leg_);
  held_steps_ = held;
  unpack(x, y_, d_);
  RunMetrics metrics(m_, metrics_);
  PeriodMeasures out;
  const double T = period(speed);
  for (int p = 0; p < periods; ++p) {
    // Each period is integrated from t0 (the track repeats); the metrics see one time line.
    if (p > 0) {
      std::vector<double> xp;
      pack(y_, d_, xp);
      unpack(xp, y_, d_);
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
