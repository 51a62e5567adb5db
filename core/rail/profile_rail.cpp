#include "core/rail/profile_rail.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <list>
#include <mutex>
#include <stdexcept>
#include <typeinfo>

#include "components/schema/number_format.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {

namespace {
// Where a profile ends and what a run needs may differ in the last digit: every digit.
std::string num(double v) { return exact(v); }

/// The profiles made last, by generator, parameter values and run context: a
/// run checks its rail at load (core/rail/rail_check.hpp), a sweep once more
/// per grid point, and then each case makes it; with the same inputs a
/// generator makes the same profile (a RailProfile is immutable and sampled
/// through const calls, so threads may share one), and a large one (fra_psd's
/// default 10 km period is a 2^18-cell, 16 MB table) costs more to make than a
/// short run to integrate. Kept: the last kProfileCacheSize, least recently used first out.
constexpr std::size_t kProfileCacheSize = 4;

struct ProfileKey {
  const PluginTrackGenerator* generator;
  ParameterValues values;
  double speed, step, duration, start_distance;
  std::vector<double> axle_x;
  bool operator==(const ProfileKey& o) const {
    return generator == o.generator && values.numbers == o.values.numbers && values.words == o.values.words &&
           speed == o.speed && step == o.step && duration == o.duration && start_distance == o.start_distance &&
           axle_x == o.axle_x;
  }
};

std::shared_ptr<const RailProfile> made_profile(const PluginTrackGenerator& g, const ParameterValues& values,
                                                const plugin::RunContext& ctx) {
  static std::mutex mutex;
  static std::list<std::pair<ProfileKey, std::shared_ptr<const RailProfile>>> cache;  // most recent first
  const ProfileKey key{&g, values, ctx.speed, ctx.step, ctx.duration, ctx.start_distance, ctx.axle_x};
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it)
      if (it->first == key) {
        cache.splice(cache.begin(), cache, it);
        return cache.front().second;
      }
  }
  std::shared_ptr<const RailProfile> p = g.make(values, ctx);  // outside the lock: it may take a while
  std::lock_guard<std::mutex> lock(mutex);
  cache.emplace_front(key, p);
  if (cache.size() > kProfileCacheSize) cache.pop_back();
  return p;
}
}  // namespace

namespace {
std::atomic<unsigned long> next_serial{0};
}  // namespace

ProfileRail::ProfileRail(std::shared_ptr<const RailProfile> profile, std::vector<double> axle_x, double speed,
                         double step, double start_distance, bool listing_indices, std::string label)
    : profile_(std::move(profile)), axle_x_(std::move(axle_x)), speed_(speed), step_(step), s0_(start_distance),
      listing_(listing_indices && profile_->sample_count() > 0), label_(std::move(label)),
      serial_(next_serial.fetch_add(1, std::memory_order_relaxed)) {
  // Construction errors carry no label: make_generator_rail puts the
  // generator's position and label in front of them (label_ is for run time).
  if (axle_x_.empty()) throw std::invalid_argument("the car has no axle on the rails (no wheel_rail_contact)");
  if (!(speed_ > 0)) throw std::invalid_argument("speed must be > 0 m/s");
  for (double x : axle_x_) behind_.push_back(axle_x_.front() - x);
  s_.resize(axle_x_.size());
  points_.resize(axle_x_.size());
  if (!listing_) return;
  // The listing samples every DT = H/2; its NUMs are INT(TLAG / DT), TLAG = lag / VEL.
  const double DT = step_ / 2.0;
  const double ds = speed_ * DT;
  if (!(std::abs(profile_->sample_spacing() - ds) <= 1e-12 * ds))  // the same product, up to rounding
    throw std::invalid_argument("listing numerics need samples every V H / 2 = " + num(ds) +
                                " m, the profile's are " + num(profile_->sample_spacing()) + " m apart");
  for (double x : axle_x_) {
    const double TLAG = (x - axle_x_.back()) / speed_;
    k0_.push_back(std::max(1L, static_cast<long>(TLAG / DT)));
  }
  k_ = k0_;
}

long ProfileRail::last_index(double duration) const {
  // Two updates per step; steps <= duration / H (time by repeated addition may add one).
  const long steps = static_cast<long>(duration / step_) + 1;
  return *std::max_element(k0_.begin(), k0_.end()) + 2 * steps;
}

void ProfileRail::update(double t, bool first_call, double* z, double* zd) {
  fill(t, first_call, z, zd, nullptr, nullptr);
}

void ProfileRail::update_with_lateral(double t, bool first_call, double* z, double* zd, double* y, double* yd,
                                      int channels) {
  (void)channels;  // 2 per axle, as z
  fill(t, first_call, z, zd, y, yd);
}

namespace {
/// One axle's rails from its sample: channels `right` and `left` of z, zd
/// (and y, yd where y is given), each rate V times its slope along s.
inline void put_axle(const RailPoint& __restrict p, double V, size_t right, size_t left, double* __restrict z,
                     double* __restrict zd, double* __restrict y, double* __restrict yd) {
  z[right] = p.right_z, zd[right] = V * p.right_slope;
  z[left] = p.left_z, zd[left] = V * p.left_slope;
  if (y) {
    y[right] = p.right_y, yd[right] = V * p.right_y_slope;
    y[left] = p.left_y, yd[left] = V * p.left_y_slope;
  }
}

/// put_axle for axles 0 .. n - 1 (channels 2i, 2i + 1), in a function of its
/// own so that the compiler knows its outputs overlap neither the samples nor
/// each other: inlined into fill(), whose z and zd could be its members, the
/// loop was versioned on run-time overlap tests (docs/performance.md,
/// 2026-12-25).
[[gnu::noinline]] void put_axles(const RailPoint* __restrict p, int n, double V, double* __restrict z,
                                 double* __restrict zd, double* __restrict y, double* __restrict yd) {
  for (int i = 0; i < n; ++i) put_axle(p[i], V, 2 * static_cast<size_t>(i), 2 * static_cast<size_t>(i) + 1, z, zd, y, yd);
}
}  // namespace

void ProfileRail::fill(double t, bool first_call, double* z, double* zd, double* y, double* yd) {
  const int n = static_cast<int>(axle_x_.size());
  try {
    if (listing_) {
      if (first_call) k_ = k0_;
      else
        for (long& k : k_) ++k;
      for (int i = 0; i < n; ++i) {
        const RailPoint p = profile_->listing_sample(k_[i]);  // *_slope hold the time rates
        z[2 * i] = p.right_z, zd[2 * i] = p.right_slope;
        z[2 * i + 1] = p.left_z, zd[2 * i + 1] = p.left_slope;
        if (y) {
          y[2 * i] = p.right_y, yd[2 * i] = p.right_y_slope;
          y[2 * i + 1] = p.left_y, yd[2 * i + 1] = p.left_y_slope;
        }
      }
      return;
    }
    // Every axle in one call (RailProfile::sample): one virtual call per update.
    for (int i = 0; i < n; ++i) s_[i] = axle_distance(t, i);
    profile_->sample(s_.data(), n, points_.data());
    put_axles(points_.data(), n, speed_, z, zd, y, yd);
  } catch (const std::exception& e) {
    throw failure(t, e);
  }
}

std::runtime_error ProfileRail::failure(double t, const std::exception& e) const {
  // Profile code runs in the plugin (still loaded: profile_ holds it).
  return std::runtime_error(label_ + " at t = " + num(t) + " s: " + e.what());
}

bool ProfileRail::plan_is_for(RailInput* const* inputs, int W, unsigned active) const {
  const LanePlan& p = plan_;
  if (p.active != active || p.lanes != W) return false;
  const ProfileRail* const* key = p.inputs.data();
  const unsigned long* serial = p.serials.data();
  for (int l = 0; l < W; ++l) {
    if (!(active >> l & 1u)) continue;
    // Every active input is a ProfileRail (the caller's contract: this one's type).
    const auto* r = static_cast<const ProfileRail*>(inputs[l]);
    if (key[l] != r || serial[l] != r->serial_) return false;
  }
  return true;
}

const ProfileRail::LanePlan& ProfileRail::lane_plan(RailInput* const* inputs, int W, unsigned active) {
  auto rail = [&](int l) { return static_cast<const ProfileRail*>(inputs[l]); };
  LanePlan& p = plan_;
  p.lanes = W;
  const int n = static_cast<int>(axle_x_.size());
  p.active = active;
  p.inputs.assign(static_cast<size_t>(W), nullptr);
  p.serials.assign(static_cast<size_t>(W), 0);
  p.s0.assign(static_cast<size_t>(W), 0.0);
  p.speed.assign(static_cast<size_t>(W), 0.0);
  p.behind.assign(static_cast<size_t>(W) * n, 0.0);
  p.behind_rows.assign(p.behind.size(), 0.0);
  p.profiles.assign(static_cast<size_t>(W), nullptr);
  p.lane_form = true;
  p.rows = true;
  p.first = nullptr;
  p.one_type = true;
  for (int l = 0; l < W; ++l) {
    if (!(active >> l & 1u)) continue;
    const ProfileRail& r = *rail(l);
    p.inputs[static_cast<size_t>(l)] = &r;
    p.serials[static_cast<size_t>(l)] = r.serial_;
    if (r.listing_ || static_cast<int>(r.axle_x_.size()) != n) {
      p.lane_form = false;
      continue;
    }
    p.s0[static_cast<size_t>(l)] = r.s0_;
    p.speed[static_cast<size_t>(l)] = r.speed_;
    std::copy(r.behind_.begin(), r.behind_.end(), p.behind.begin() + static_cast<long>(l) * n);
    for (int i = 0; i < n; ++i) p.behind_rows[static_cast<size_t>(i) * W + l] = r.behind_[static_cast<size_t>(i)];
    const RailProfile* profile = r.profile_.get();
    if (!p.first) p.first = profile;
    else p.one_type = p.one_type && typeid(*profile) == typeid(*p.first);
    p.profiles[static_cast<size_t>(l)] = profile;
  }
  return p;
}

namespace {
/// The rails of `lanes` lanes of n axles each into the batch, channel c of
/// lane l at [c W + l] (put_axle's values): in a function of its own, as
/// put_axles, so that the compiler knows the outputs overlap nothing else.
[[gnu::noinline]] void put_lanes(const RailPoint* __restrict points, const double* __restrict speed, int W, int n,
                                 unsigned active, double* __restrict z, double* __restrict zd, double* __restrict y,
                                 double* __restrict yd) {
  for (int l = 0; l < W; ++l) {
    if (!(active >> l & 1u)) continue;
    const double V = speed[l];
    const RailPoint* p = points + static_cast<size_t>(l) * n;
    // Lane l's channel 2i (right) at [2i W + l], 2i + 1 (left) at [(2i + 1) W + l].
    double* __restrict zl = z + l;
    double* __restrict zdl = zd + l;
    if (!y) {
      for (int i = 0; i < n; ++i) {
        const size_t right = 2 * static_cast<size_t>(i) * W;
        zl[right] = p[i].right_z, zdl[right] = V * p[i].right_slope;
        zl[right + W] = p[i].left_z, zdl[right + W] = V * p[i].left_slope;
      }
      continue;
    }
    for (int i = 0; i < n; ++i) {
      const size_t right = static_cast<size_t>(2 * i) * W + l;
      put_axle(p[i], V, right, right + W, z, zd, y, yd);
    }
  }
}
}  // namespace

namespace {
/// Every lane's axle positions as rows of lanes, s[i W + l] = (s_0 + V t) -
/// behind_i of lane l (fill's s_i(t), each lane its own s_0, V and t; a lane
/// that is not active gets a value never sampled): W a constant, so that a
/// row is stored as vectors, not lane by lane, before the plugin loads it as
/// one (sample_lane_rows).
template <int W>
void axle_rows_of(const double* __restrict s0, const double* __restrict V, const double* __restrict t,
                  const double* __restrict behind, int n, double* __restrict s) {
  double lead[W];
  for (int l = 0; l < W; ++l) lead[l] = s0[l] + V[l] * t[l];
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < W; ++l) s[i * W + l] = lead[l] - behind[i * W + l];
}
void axle_rows(const double* s0, const double* V, const double* t, const double* behind, int W, int n, double* s) {
  if (W == 8) return axle_rows_of<8>(s0, V, t, behind, n, s);
  if (W == 4) return axle_rows_of<4>(s0, V, t, behind, n, s);
  for (int l = 0; l < W; ++l) {
    const double lead = s0[l] + V[l] * t[l];
    for (int i = 0; i < n; ++i) s[static_cast<size_t>(i) * W + l] = lead - behind[static_cast<size_t>(i) * W + l];
  }
}
}  // namespace

bool ProfileRail::update_lanes(RailInput* const* inputs, const double* t, unsigned& active, const LaneRails& out,
                               std::exception_ptr* error) {
  const int W = out.lanes, n = static_cast<int>(axle_x_.size());
  const LanePlan& plan = plan_is_for(inputs, W, active) ? plan_ : lane_plan(inputs, W, active);
  if (!plan.lane_form) return false;
  lane_s_.resize(static_cast<size_t>(W) * n);
  lane_points_.resize(lane_s_.size());
  const double* behind = plan.behind.data();
  // Every lane's profile in one call as rows of lanes, straight into the
  // batch (RailProfile::sample_lane_rows: the distances [axle][lane], the
  // slopes times each lane's V into zd and yd), where the profiles are of
  // one type and have that form. Channel 2i (axle i's right rail) of
  // lane l is at [2i W + l], 2i + 1 (its left) at [(2i + 1) W + l].
  bool rows_threw = false;
  if (plan.first && plan.one_type && plan.rows) {
    double* __restrict s = lane_s_.data();
    axle_rows(plan.s0.data(), plan.speed.data(), t, plan.behind_rows.data(), W, n, s);
    RailRows rows;
    rows.rate = plan.speed.data();  // each slope times its lane's V: put_axle's rates
    rows.right_z = out.z, rows.left_z = out.z + W;
    rows.right_slope = out.zd, rows.left_slope = out.zd + W;
    if (out.y) {
      rows.right_y = out.y, rows.left_y = out.y + W;
      rows.right_y_slope = out.yd, rows.left_y_slope = out.yd + W;
    }
    rows.axle_stride = 2L * W;
    try {
      if (plan.first->sample_lane_rows(plan.profiles.data(), W, s, n, rows)) return true;
      plan_.rows = false;  // no row form: sample_lanes from now on, for these lanes
    } catch (const std::exception&) {  // each lane on its own below names the lanes that throw
      rows_threw = true;
    }
  }
  // The positions of every lane's axles (fill's s_i(t) = (s_0 + V t) - behind_i,
  // each lane its own s_0, V and t).
  double* __restrict s = lane_s_.data();
  for (int l = 0; l < W; ++l) {
    if (!(active >> l & 1u)) continue;
    const double lead = plan.s0[static_cast<size_t>(l)] + plan.speed[static_cast<size_t>(l)] * t[l];
    for (int i = 0; i < n; ++i) s[static_cast<size_t>(l) * n + i] = lead - behind[static_cast<size_t>(l) * n + i];
  }
  // Every lane's profile in one call where they are of one type
  // (RailProfile::sample_lanes: a generator may share work between the
  // lanes); else, or if that call throws, each lane's profile once for all
  // its axles (one virtual call a lane), so that only a lane whose own
  // sampling throws fails.
  bool sampled = false;
  if (plan.first && plan.one_type && !rows_threw) {
    try {
      plan.first->sample_lanes(plan.profiles.data(), W, lane_s_.data(), n, lane_points_.data());
      sampled = true;
    } catch (const std::exception&) {  // each lane on its own below names the lanes that throw
    }
  }
  for (int l = 0; l < W && !sampled; ++l) {
    if (!(active >> l & 1u)) continue;
    const ProfileRail& r = *static_cast<const ProfileRail*>(inputs[l]);
    try {
      r.profile_->sample(&lane_s_[static_cast<size_t>(l) * n], n, &lane_points_[static_cast<size_t>(l) * n]);
    } catch (const std::exception& e) {
      error[l] = std::make_exception_ptr(r.failure(t[l], e));
      active &= ~(1u << l);
    }
  }
  // The rails into the batch, channel c of lane l at [c W + l]: fill()'s values.
  put_lanes(lane_points_.data(), plan.speed.data(), W, n, active, out.z, out.zd, out.y, out.yd);
  return true;
}

bool ProfileRail::update_lanes_at_distance(double t, const ProfileRail* const* rails, unsigned lanes, unsigned& active,
                                           const LaneRails& out, std::exception_ptr* error) {
  const int W = out.lanes, n = static_cast<int>(axle_x_.size());
  if (listing_) return false;
  for (int l = 0; l < W; ++l) {
    if (!(lanes >> l & 1u)) continue;
    const ProfileRail* r = rails[l];
    if (!r || r->listing_ || r->profile_ != profile_ || r->s0_ != s0_ || r->behind_ != behind_) return false;
  }
  // This input's axle distances (fill()'s s_i(t)), sampled once.
  for (int i = 0; i < n; ++i) s_[static_cast<size_t>(i)] = axle_distance(t, i);
  try {
    profile_->sample(s_.data(), n, points_.data());
  } catch (const std::exception& e) {
    const std::exception_ptr failed = std::make_exception_ptr(failure(t, e));
    for (int l = 0; l < W; ++l)
      if (lanes >> l & 1u) error[l] = failed, active &= ~(1u << l);
    return true;
  }
  // Each lane's channels from the samples at its own speed (put_axle: fill()'s law).
  for (int l = 0; l < W; ++l) {
    if (!(lanes >> l & 1u)) continue;
    const double V = rails[l]->speed_;
    for (int i = 0; i < n; ++i) {
      const size_t right = static_cast<size_t>(2 * i) * W + l;
      put_axle(points_[static_cast<size_t>(i)], V, right, right + W, out.z, out.zd, out.y, out.yd);
    }
  }
  return true;
}

double start_distance(const RailSpec& rail, const std::vector<double>& axle_x) {
  if (rail.start_distance) return *rail.start_distance;
  return axle_x.empty() ? 0.0 : axle_x.front() - axle_x.back();
}

namespace {

/// The error position of the `generator` key, as make_generator_rail's messages start.
std::string generator_where(const RailSpec& rail) {
  const SourcePos& at = rail.generator_pos;
  return at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": error: rail: ";
}

plugin::RunContext run_context(const RailSpec& rail, const SolverSpec& solver, const std::vector<double>& axle_x) {
  if (axle_x.empty()) throw std::invalid_argument("the car has no axle on the rails (no wheel_rail_contact)");
  plugin::RunContext ctx;
  ctx.speed = solver.speed;
  ctx.step = solver.step;
  ctx.duration = solver.duration;
  ctx.start_distance = start_distance(rail, axle_x);
  ctx.axle_x = axle_x;
  return ctx;
}

/// `make` with the plugin's and the generator's errors put behind the key's position.
template <class Make>
auto with_generator_errors(const RailSpec& rail, Make make) {
  const std::string where = generator_where(rail);
  if (!rail.generator_entry) throw std::invalid_argument(where + "generator '" + rail.generator + "' not resolved");
  const PluginTrackGenerator& g = *rail.generator_entry;
  try {
    return make(g);
  } catch (const PluginError& e) {
    throw PluginError(where + e.what());
  } catch (const std::exception& e) {
    throw std::invalid_argument(where + g.label() + ": " + e.what());
  }
}

}  // namespace

std::shared_ptr<const RailProfile> make_generator_profile(const RailSpec& rail, const SolverSpec& solver,
                                                          const std::vector<double>& axle_x) {
  return with_generator_errors(rail, [&](const PluginTrackGenerator& g) {
    return made_profile(g, rail.generator_values, run_context(rail, solver, axle_x));
  });
}

std::unique_ptr<RailInput> make_generator_rail(const RailSpec& rail, const SolverSpec& solver,
                                               const std::vector<double>& axle_x) {
  return with_generator_errors(rail, [&](const PluginTrackGenerator& g) -> std::unique_ptr<RailInput> {
    const plugin::RunContext ctx = run_context(rail, solver, axle_x);
    auto profile = made_profile(g, rail.generator_values, ctx);
    auto input = std::make_unique<ProfileRail>(profile, axle_x, ctx.speed, ctx.step, ctx.start_distance,
                                               solver.numerics == "listing", g.label());
    if (input->listing_indices()) {
      const long need = input->last_index(ctx.duration);
      if (profile->sample_count() < need)
        throw std::invalid_argument("the profile has " + std::to_string(profile->sample_count()) +
                                    " samples but the run needs " + std::to_string(need));
    } else if (profile->first_s() > ctx.first_s() || profile->last_s() < ctx.last_s()) {
      throw std::invalid_argument("the profile covers s = [" + num(profile->first_s()) + ", " +
                                  num(profile->last_s()) + "] m but the run needs [" + num(ctx.first_s()) + ", " +
                                  num(ctx.last_s()) + "] m");
    }
    return input;
  });
}

}  // namespace railcar
