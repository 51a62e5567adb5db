#include "core/run/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <type_traits>

#include "components/schema/number_format.hpp"
#include "core/integrator/wide_loop.hpp"
#include "core/output/json_text.hpp"
#include "core/run/run.hpp"

namespace railcar {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// A coordinate is vertical when one of its terms is a rigid vertical translation
/// (declared kind): u_z always carries the bodies' vertical DOF, u_y never does
/// (docs/assembly-format.md, point kinematics). The Model keeps no connector
/// direction, so this is how we tell.
bool is_vertical(const Model& m, int c) {
  for (int k = m.coords.start[c]; k < m.coords.start[c + 1]; ++k)
    if (m.dof_kinds[static_cast<size_t>(m.coords.dof[k])].is_translation(Axis::z)) return true;
  return false;
}

std::string name_or_empty(const std::vector<MetricSource>& sources, int i) {
  return i >= 0 ? sources[i].name : std::string();
}

std::vector<MetricSource> vertical_only(const Model& m, std::vector<MetricSource> v) {
  std::erase_if(v, [&](const MetricSource& c) { return !is_vertical(m, c.coord); });
  return v;
}

}  // namespace

const char* to_string(AarCase c) {
  switch (c) {
    case AarCase::none: return "none";
    case AarCase::twist_and_roll: return "twist and roll";
    case AarCase::pitch_and_bounce: return "pitch and bounce";
  }
  return "?";
}

namespace {

// The slots of a run's block (RunMetrics::Layout): the globals first.
enum Global {
  kTPrev,       // the last record's t (every record stands for (t_prev, t])
  kTimeS,       // MetricsSummary::time_s
  kSteps,       // the records counted (a double: exact to 2^53)
  kSettle,      // MetricsOptions::settle_time_s
  kWheelLift,   // wheel_lift_time_s
  kSbMax,       // sidebearer_force_max_N
  kSbAt,        // its sidebearer (-1: none)
  kSbContact,   // sidebearer_contact_time_s
  kSepMax,      // centreplate_separation_max_m
  kSepAt,       // its plate (-1: none)
  kPlateLift,   // centreplate_lift_time_s
  kTravelMax,   // suspension_travel_max_m
  kTravelAt,    // its nest (-1: none)
  kBottoming,   // bottoming_time_s
  kGlobals
};
// Per carbody (CarbodyMetrics' extremes, and its z0 and z_rest).
enum Carbody {
  kRollMax, kRollMin, kRollAbs, kRollAbsT,
  kBounceMax, kBounceMin, kBounceAbs, kBounceAbsT, kBounceInit, kBounceInitT,
  kRailMax, kRailMin, kRailAbs,
  kPitchMax, kPitchMin, kPitchAbs,
  kZ0, kZRest,
  kCarbodySlots
};
// Per wheel (WheelMetrics).
enum Wheel { kForceMin, kForceMinT, kForceMax, kLift, kWheelSlots };
// Per axle (AxleLateralMetrics).
enum Axle { kAxleMax, kAxleMaxT, kAxleSlots };

// The value types RunMetrics' law is written for: one run's double, or a row
// of 4 lanes of a lane run as one GCC vector (a row of 8 lanes is two of
// them: under AVX2 GCC lowers an 8-wide vector's compare element by element,
// core/run/lane_run.cpp). Mask<T> is what a comparison of two T gives (a bool,
// or each lane's all-ones or zero bits); `m ? a : b` picks per lane.
typedef double D4 __attribute__((vector_size(32)));
typedef std::int64_t I4 __attribute__((vector_size(32)));
// The helpers and the law are always inlined into their callers (the scalar
// record and the lane pass's clones), so no vector ABI (GCC's -Wpsabi note) applies.
#pragma GCC diagnostic ignored "-Wpsabi"
#define RAILCAR_INLINE inline __attribute__((always_inline))

template <class T>
using Mask = decltype(T{} < T{});

RAILCAR_INLINE double load_as(double, const double* p) { return *p; }
RAILCAR_INLINE D4 load_as(D4, const double* p) {
  D4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
RAILCAR_INLINE void store_to(double* p, double x) { *p = x; }
RAILCAR_INLINE void store_to(double* p, D4 x) { std::memcpy(p, &x, sizeof x); }
/// Some lane of the mask is set (one run: the mask itself).
RAILCAR_INLINE bool any_lane(bool m) { return m; }
RAILCAR_INLINE bool any_lane(I4 m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
/// Not, per lane (!(x > 0) is not x <= 0: a NaN fails both comparisons).
RAILCAR_INLINE bool lane_not(bool m) { return !m; }
RAILCAR_INLINE I4 lane_not(I4 m) { return ~m; }
/// |x| as std::abs: each lane's sign bit cleared (the same bits, NaN and -0.0 included).
RAILCAR_INLINE double lane_abs(double x) { return std::abs(x); }
RAILCAR_INLINE D4 lane_abs(D4 x) { return (D4)((I4)x & INT64_MAX); }
/// std::max(a, b) and std::min(a, b): a < b ? b : a and b < a ? b : a, per lane
/// (the same comparisons, so the same bits, NaN and signed zeros included).
RAILCAR_INLINE double lane_max(double a, double b) { return std::max(a, b); }
RAILCAR_INLINE D4 lane_max(D4 a, D4 b) { return a < b ? b : a; }
RAILCAR_INLINE double lane_min(double a, double b) { return std::min(a, b); }
RAILCAR_INLINE D4 lane_min(D4 a, D4 b) { return b < a ? b : a; }
/// x in every lane.
RAILCAR_INLINE double splat(double, double x) { return x; }
RAILCAR_INLINE D4 splat(D4, double x) { return D4{x, x, x, x}; }

// A row of 8 lanes as one GCC vector, for the pass compiled for AVX-512
// (record_lanes8_avx512: there a D8 is one register and its compare one
// mask; under AVX2 GCC would lower it element by element, hence the rows of
// 4 elsewhere). The same operations on each lane as D4's.
typedef double D8 __attribute__((vector_size(64)));
typedef std::int64_t I8 __attribute__((vector_size(64)));
RAILCAR_INLINE D8 load_as(D8, const double* p) {
  D8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
RAILCAR_INLINE void store_to(double* p, D8 x) { std::memcpy(p, &x, sizeof x); }
RAILCAR_INLINE bool any_lane(I8 m) {
  const I4 x = __builtin_shufflevector(m, m, 0, 1, 2, 3) | __builtin_shufflevector(m, m, 4, 5, 6, 7);
  return (x[0] | x[1] | x[2] | x[3]) != 0;
}
RAILCAR_INLINE I8 lane_not(I8 m) { return ~m; }
RAILCAR_INLINE D8 lane_abs(D8 x) { return (D8)((I8)x & INT64_MAX); }
/// m ? x : y per lane, as bits (m is each lane's all-ones or zero): not as
/// GCC's vector ?:, which in the law (a function compiled without AVX-512,
/// inlined into the AVX-512 pass) GCC 12 lowers element by element, with a
/// scalar compare and branch a lane; the comparisons themselves, as values,
/// stay one instruction (checked in the pass's disassembly).
RAILCAR_INLINE D8 lane_select(I8 m, D8 x, D8 y) { return (D8)(((I8)x & m) | ((I8)y & ~m)); }
RAILCAR_INLINE D8 lane_max(D8 a, D8 b) { return lane_select(a < b, b, a); }
RAILCAR_INLINE D8 lane_min(D8 a, D8 b) { return lane_select(b < a, b, a); }
RAILCAR_INLINE D8 splat(D8, double x) { return D8{x, x, x, x, x, x, x, x}; }

/// A run's block (T = double: stride 1) or a row of 4 lanes of the lanes'
/// blocks ([slot][lane], stride W): slot s of the row at p[s * stride].
template <class T>
struct Slots {
  double* p;
  int stride;
  RAILCAR_INLINE T operator[](int s) const { return load_as(T{}, p + static_cast<size_t>(s) * stride); }
  RAILCAR_INLINE void set(int s, T x) const { store_to(p + static_cast<size_t>(s) * stride, x); }
  /// The slots from `first` on (a carbody's, a wheel's: their own slots at constant offsets).
  RAILCAR_INLINE Slots at(int first) const { return {p + static_cast<size_t>(first) * stride, stride}; }
  /// Slot s becomes x where m is set; the other lanes keep theirs: for a row
  /// of lanes a select, for one run a store under a branch (the scalar run's
  /// own code: a select and a store every step cost it 367 instructions a
  /// step instead of 314 in callgrind, docs/performance.md).
  RAILCAR_INLINE void set_if(Mask<T> m, int s, T x) const {
    if constexpr (std::is_same_v<T, double>) {
      if (m) set(s, x);
    } else if constexpr (std::is_same_v<T, D8>) {
      set(s, lane_select(m, x, (*this)[s]));  // not ?: (lane_select)
    } else {
      set(s, m ? x : (*this)[s]);
    }
  }
};

/// RunMetrics::record's law, the one law of the scalar run and of the lanes:
/// one step of one run (T = double: its block, on = true, v its values) or of
/// a row of 4 lanes (T = D4: each lane at its own time t, `on` the lanes
/// recorded, v the row's first lane in the batch's arrays, stride W). Every
/// update is a select on the comparison the scalar run makes (std::max(a, b)
/// is a < b ? b : a, std::min(a, b) is b < a ? b : a), so each lane does its
/// scalar run's IEEE operations in its order and keeps its ties (the later
/// time on >=, the first index on >). The branches left test the whole row
/// (no lane counted; no lane's plate unloaded), which for one run are the
/// scalar run's own branches.
template <class T>
RAILCAR_INLINE void record_run(const RunMetrics::Layout& L, Slots<T> a, T t, Mask<T> on, const StepValues& v) {
  using M = Mask<T>;
  auto state = [&](int i) { return load_as(T{}, v.y + static_cast<size_t>(i) * v.stride); };
  auto force_row = [&](int r) { return load_as(T{}, v.force + static_cast<size_t>(r) * v.stride); };
  const T dt = t - a[kTPrev];  // this record stands for (t_prev, t]
  a.set_if(on, kTPrev, t);
  a.set_if(on, kTimeS, t);
  const M n = on & lane_not(t <= a[kSettle]);  // the records counted: after the settling time
  if (!any_lane(n)) return;
  a.set_if(n, kSteps, a[kSteps] + 1.0);
  T rail = splat(T{}, 0.0);  // the mean rail height under the axles (bounce relative to the rail)
  for (int c = 0; c < v.rail_channels; ++c) rail += load_as(T{}, v.rail_z + static_cast<size_t>(c) * v.stride);
  if (v.rail_channels > 0) rail /= static_cast<double>(v.rail_channels);
  const int* ix = L.index.data();
  // A coordinate d_c = sum coeff q over its terms [e0, e1) (the compact copy of the Model's CoordinateTable).
  auto value = [&](int e0, int e1) {
    const int* dof = ix + L.term_dof_at;
    const Slots<T> coeff = a.at(L.coeff_slots);
    T x = splat(T{}, 0.0);
    for (int e = e0; e < e1; ++e) x += coeff[e] * state(dof[e]);
    return x;
  };
  // std::max and std::min of a slot and x, in the counted lanes.
  auto max_into = [&](Slots<T> b, int s, T x) { b.set_if(n, s, lane_max(b[s], x)); };
  auto min_into = [&](Slots<T> b, int s, T x) { b.set_if(n, s, lane_min(b[s], x)); };
  // An extreme and its time, taken where `take` (the later time on a tie).
  auto take_at = [&](M take, Slots<T> b, int s, int s_t, T x) {
    b.set_if(take, s, x);
    b.set_if(take, s_t, t);
  };

  for (int b = 0; b < L.carbodies; ++b) {
    const Slots<T> c = a.at(L.carbody_slots + b * kCarbodySlots);
    const int roll = ix[L.carbody_at + 3 * b], bounce = ix[L.carbody_at + 3 * b + 1], pitch = ix[L.carbody_at + 3 * b + 2];
    if (roll >= 0) {
      const T r = state(roll);
      max_into(c, kRollMax, r);
      min_into(c, kRollMin, r);
      const T ar = lane_abs(r);
      take_at(n & (ar >= c[kRollAbs]), c, kRollAbs, kRollAbsT, ar);
    }
    if (bounce >= 0) {
      const T z = state(bounce);
      const T dz = z - c[kZRest];
      max_into(c, kBounceMax, dz);
      min_into(c, kBounceMin, dz);
      const T adz = lane_abs(dz);
      take_at(n & (adz >= c[kBounceAbs]), c, kBounceAbs, kBounceAbsT, adz);
      const T az0 = lane_abs(z - c[kZ0]);
      take_at(n & (az0 >= c[kBounceInit]), c, kBounceInit, kBounceInitT, az0);
      const T dr = dz - rail;
      max_into(c, kRailMax, dr);
      min_into(c, kRailMin, dr);
      max_into(c, kRailAbs, lane_abs(dr));
    }
    if (pitch >= 0) {
      const T p = state(pitch);
      max_into(c, kPitchMax, p);
      min_into(c, kPitchMin, p);
      max_into(c, kPitchAbs, lane_abs(p));
    }
  }
  {  // Wheels: forces only here; the ratios are formed in summary().
    M lifted{};
    for (int w = 0; w < L.wheels; ++w) {
      const Slots<T> wm = a.at(L.wheel_slots + w * kWheelSlots);
      const T F = force_row(ix[L.wheel_at + w]);
      take_at(n & (F <= wm[kForceMin]), wm, kForceMin, kForceMinT, F);
      max_into(wm, kForceMax, F);
      // No compressive load: open, or the contact damper pulls (eq. 3.4.25 as listed).
      const M lift = n & lane_not(F > 0.0);
      wm.set_if(lift, kLift, wm[kLift] + dt);
      lifted |= lift;
    }
    a.set_if(lifted, kWheelLift, a[kWheelLift] + dt);
  }
  {  // Sidebearers: in contact while F > 0 (eq. 3.4.19).
    M contact{};
    const Slots<T> time = a.at(L.sidebearer_slots);
    for (int i = 0; i < L.sidebearers; ++i) {
      const T F = force_row(ix[L.sidebearer_at + i]);
      const M larger = n & (F > a[kSbMax]);
      a.set_if(larger, kSbMax, F);
      a.set_if(larger, kSbAt, splat(T{}, i));
      const M touch = n & (F > 0.0);
      time.set_if(touch, i, time[i] + dt);
      contact |= touch;
    }
    a.set_if(contact, kSbContact, a[kSbContact] + dt);
  }
  const int* term_end = ix + L.term_end_at;  // plates' coordinates, then the nests'
  {  // Centreplate edges (eqs. 3.4.13-3.4.18): once an edge is unloaded (FCER1V = 0), its
     // gap -d from y; only then (in some lane of the row), so that loaded plates cost no coordinate evaluation.
    M lifted{};
    for (int i = 0; i < L.plates; ++i) {
      const M unloaded = n & (force_row(ix[L.plate_at + i]) == 0.0);
      if (!any_lane(unloaded)) continue;
      lifted |= unloaded;
      const T gap = -value(term_end[i], term_end[i + 1]);
      const M larger = unloaded & (gap > a[kSepMax]);
      a.set_if(larger, kSepMax, gap);
      a.set_if(larger, kSepAt, splat(T{}, i));
    }
    a.set_if(lifted, kPlateLift, a[kPlateLift] + dt);
  }
  {  // Vertical suspension: nest travel from rest; bottoming while a clearance spring acts (CFSR1V != 0).
    const Slots<T> rest = a.at(L.nest_rest_slots);
    for (int i = 0; i < L.nests; ++i) {
      const int k = L.plates + i;
      const T travel = lane_abs(value(term_end[k], term_end[k + 1]) - rest[i]);
      const M larger = n & (travel > a[kTravelMax]);
      a.set_if(larger, kTravelMax, travel);
      a.set_if(larger, kTravelAt, splat(T{}, i));
    }
    M bottomed{};
    for (int i = 0; i < L.stops; ++i) bottomed |= n & (force_row(ix[L.stop_at + i]) != 0.0);
    a.set_if(bottomed, kBottoming, a[kBottoming] + dt);
  }
  for (int i = 0; i < L.axles; ++i) {  // net axle lateral force, from the step's last evaluation
    const Slots<T> x = a.at(L.axle_slots + i * kAxleSlots);
    const T f = lane_abs(force_row(ix[L.axle_at + i]));
    take_at(n & (f >= x[kAxleMax]), x, kAxleMax, kAxleMaxT, f);
  }
}

}  // namespace

RunMetrics::RunMetrics(const Model& m, MetricsOptions o) : m_(&m), o_(std::move(o)) {
  const StaticReference& st = o_.statics;
  const std::vector<MetricSource> wheels = metric_sources(m, MetricRole::wheel_load);
  contacts_ = metric_sources(m, MetricRole::contact_time);
  plates_ = metric_sources(m, MetricRole::plate_lift);
  nests_ = vertical_only(m, metric_sources(m, MetricRole::suspension_travel));
  const std::vector<MetricSource> stops = vertical_only(m, metric_sources(m, MetricRole::bottoming));
  const std::vector<MetricSource> axles = metric_sources(m, MetricRole::axle_lateral);
  for (const MetricSource& a : axles) s_.axles.push_back({a.name, 0.0, 0.0});
  const int wheel_count = static_cast<int>(wheels.size());
  if (!st.wheel_load.empty() && static_cast<int>(st.wheel_load.size()) != wheel_count)
    throw std::invalid_argument("run metrics: " + std::to_string(st.wheel_load.size()) + " static wheel loads for " +
                                std::to_string(wheel_count) + " wheel/rail contacts");
  if (!st.q.empty() && static_cast<int>(st.q.size()) != m.nq)
    throw std::invalid_argument("run metrics: a static position of " + std::to_string(st.q.size()) + " DOFs for " +
                                std::to_string(m.nq));

  Layout& L = layout_;
  std::vector<int>& ix = L.index;
  std::vector<double> z0, z_rest;  // per carbody
  L.carbody_at = 0;
  for (const std::string& name : o_.carbodies) {
    const int roll = m.body_dof(name, DofKind::rotation(Axis::x));
    const int bounce = m.body_dof(name, DofKind::translation(Axis::z));
    const int pitch = m.body_dof(name, DofKind::rotation(Axis::y));
    if (roll < 0 && bounce < 0 && pitch < 0)
      throw std::invalid_argument("run metrics: carbody '" + name + "' has no roll, vertical or pitch DOF");
    ix.insert(ix.end(), {roll, bounce, pitch});
    z0.push_back(bounce >= 0 ? m.q0(bounce) : 0.0);
    z_rest.push_back(bounce < 0 ? 0.0 : st.q.empty() ? z0.back() : st.q[bounce]);
    CarbodyMetrics cm;
    cm.name = name;
    cm.bounce_rest_m = z_rest.back();
    s_.carbodies.push_back(cm);
  }
  L.carbodies = static_cast<int>(o_.carbodies.size());
  auto rows = [&](const std::vector<MetricSource>& sources, int& at, int& count) {
    at = static_cast<int>(ix.size());
    count = static_cast<int>(sources.size());
    for (const MetricSource& c : sources) ix.push_back(c.flat);
  };
  rows(wheels, L.wheel_at, L.wheels);
  rows(contacts_, L.sidebearer_at, L.sidebearers);
  rows(plates_, L.plate_at, L.plates);
  rows(stops, L.stop_at, L.stops);
  rows(axles, L.axle_at, L.axles);
  // The coordinates' terms, plates then nests, copied out of the Model's table.
  std::vector<int> term_dof;
  std::vector<double> coeff, nest_rest;
  L.term_end_at = static_cast<int>(ix.size());
  ix.push_back(0);
  const Eigen::VectorXd rest_q = st.q.empty() ? m.q0 : Eigen::Map<const Eigen::VectorXd>(st.q.data(), m.nq).eval();
  auto terms = [&](int c) {
    for (int k = m.coords.start[c]; k < m.coords.start[c + 1]; ++k) {
      term_dof.push_back(m.coords.dof[k]);
      coeff.push_back(m.coords.coeff[k]);
    }
    ix.push_back(static_cast<int>(term_dof.size()));
  };
  for (const MetricSource& c : plates_) terms(c.coord);
  for (const MetricSource& c : nests_) {
    terms(c.coord);
    nest_rest.push_back(m.coords.value(c.coord, rest_q.data()));
  }
  L.nests = static_cast<int>(nests_.size());
  L.term_dof_at = static_cast<int>(ix.size());
  ix.insert(ix.end(), term_dof.begin(), term_dof.end());

  L.carbody_slots = kGlobals;
  L.wheel_slots = L.carbody_slots + L.carbodies * kCarbodySlots;
  L.sidebearer_slots = L.wheel_slots + L.wheels * kWheelSlots;
  L.nest_rest_slots = L.sidebearer_slots + L.sidebearers;
  L.axle_slots = L.nest_rest_slots + L.nests;
  L.coeff_slots = L.axle_slots + L.axles * kAxleSlots;
  L.slots = L.coeff_slots + static_cast<int>(coeff.size());

  // The block's start: every extreme at its identity, the times and counts 0, no "at" yet.
  constexpr double inf = std::numeric_limits<double>::infinity();
  block_.assign(static_cast<size_t>(L.slots), 0.0);
  double* a = block_.data();
  a[kSettle] = o_.settle_time_s;
  a[kSbAt] = a[kSepAt] = a[kTravelAt] = -1.0;
  for (int b = 0; b < L.carbodies; ++b) {
    double* c = a + L.carbody_slots + b * kCarbodySlots;
    c[kRollMax] = c[kBounceMax] = c[kPitchMax] = c[kRailMax] = -inf;
    c[kRollMin] = c[kBounceMin] = c[kPitchMin] = c[kRailMin] = inf;
    c[kZ0] = z0[static_cast<size_t>(b)];
    c[kZRest] = z_rest[static_cast<size_t>(b)];
  }
  for (int w = 0; w < L.wheels; ++w) {
    a[L.wheel_slots + w * kWheelSlots + kForceMin] = inf;
    a[L.wheel_slots + w * kWheelSlots + kForceMax] = -inf;
  }
  std::copy(nest_rest.begin(), nest_rest.end(), a + L.nest_rest_slots);
  std::copy(coeff.begin(), coeff.end(), a + L.coeff_slots);

  // Static wheel loads: the caller's (static equilibrium), else the weight shared equally.
  const double share = wheel_count > 0 ? total_weight(m) / wheel_count : 0.0;
  std::vector<double> static_load(wheel_count, share);
  if (!st.wheel_load.empty()) static_load = st.wheel_load;
  std::string source;
  if (st.wheel_load.empty())
    source = "total weight / " + std::to_string(wheel_count) + " wheels (" + significant(share, 7) + " N each)" +
             (st.source.empty() ? "" : "; " + st.source);
  else
    source = st.source.empty() ? "the caller's static wheel loads" : st.source;
  source += st.q.empty() ? "; suspension travel from the initial state q0" : "; suspension travel from that rest position";
  s_.static_load_source = source;
  s_.settle_time_s = o_.settle_time_s;

  s_.wheels.resize(wheel_count);
  for (int w = 0; w < wheel_count; ++w) {
    s_.wheels[w].name = wheels[w].name;
    s_.wheels[w].static_load_N = static_load[w];
  }
  for (const MetricSource& c : contacts_) s_.sidebearers.push_back({c.name, 0.0});
}

void RunMetrics::record(double t, const StepValues& v) {
  record_run<double>(layout_, Slots<double>{block_.data(), 1}, t, true, v);
}

namespace {

/// LaneMetrics::record's pass over the lanes' blocks ([slot][lane]): the law
/// on each row of 4 lanes that has a lane to record, each lane at its own
/// time, the others' slots left as they are (a row of 8 lanes is two rows).
template <int W>
RAILCAR_INLINE void record_lanes_of(const RunMetrics::Layout& L, double* block, const double* t, unsigned on,
                                    const double* y, const double* force, const double* rail_z, int rail_channels) {
  for (int q = 0; q < W / 4; ++q) {
    const unsigned bits = on >> (4 * q) & 0xfu;
    if (!bits) continue;
    const I4 lanes = {-static_cast<std::int64_t>(bits & 1u), -static_cast<std::int64_t>(bits >> 1 & 1u),
                      -static_cast<std::int64_t>(bits >> 2 & 1u), -static_cast<std::int64_t>(bits >> 3 & 1u)};
    // No offset on an empty array's null data() (a car without rails or forces).
    const StepValues v{y + 4 * q, force ? force + 4 * q : nullptr, rail_channels > 0 ? rail_z + 4 * q : nullptr,
                       rail_channels, W};
    record_run<D4>(L, Slots<D4>{block + 4 * q, W}, load_as(D4{}, t + 4 * q), lanes, v);
  }
}

// Compiled for AVX2 and the baseline (core/integrator/wide_loop.hpp): the same operations on each lane in both.
RAILCAR_WIDE_LOOP void record_lanes4(const RunMetrics::Layout& L, double* block, const double* t, unsigned on,
                                     const double* y, const double* force, const double* rail_z, int rail_channels) {
  record_lanes_of<4>(L, block, t, on, y, force, rail_z, rail_channels);
}
RAILCAR_WIDE_LOOP void record_lanes8(const RunMetrics::Layout& L, double* block, const double* t, unsigned on,
                                     const double* y, const double* force, const double* rail_z, int rail_channels) {
  record_lanes_of<8>(L, block, t, on, y, force, rail_z, rail_channels);
}

#ifdef RAILCAR_HAVE_AVX512_LOOP
/// record_lanes8 on an AVX-512 CPU (core/integrator/wide_loop.hpp): the row
/// of 8 lanes as one call of the law on D8, each lane's operations those of
/// the rows of 4 (the same selects on the same comparisons), so its bits.
/// The branches on a whole row (no lane counted, no lane's plate unloaded)
/// test 8 lanes instead of 4: they only skip work whose results the selects
/// would drop.
RAILCAR_AVX512_LOOP void record_lanes8_avx512(const RunMetrics::Layout& L, double* block, const double* t,
                                             unsigned on, const double* y, const double* force, const double* rail_z,
                                             int rail_channels) {
  if (!(on & 0xffu)) return;
  I8 lanes;
  for (int k = 0; k < 8; ++k) lanes[k] = -static_cast<std::int64_t>(on >> k & 1u);
  const StepValues v{y, force, rail_channels > 0 ? rail_z : nullptr, rail_channels, 8};
  record_run<D8>(L, Slots<D8>{block, 8}, load_as(D8{}, t), lanes, v);
}
#endif

}  // namespace

LaneMetrics::LaneMetrics(const std::vector<RunMetrics*>& runs, int lanes, Form form)
    : runs_(runs), lanes_(lanes), form_(form) {
  runs_.resize(static_cast<size_t>(lanes), nullptr);
  const RunMetrics* first = nullptr;
  for (const RunMetrics* r : runs_)
    if (r) {
      first = r;
      break;
    }
  if (!first || (lanes != 4 && lanes != 8)) return;
  layout_ = &first->layout_;
  for (const RunMetrics* r : runs_)
    if (r && !(r->layout_ == *layout_)) return;  // not one layout: each run records itself
  usable_ = true;
  // Slot s of lane l at s * lanes + l; a lane without a run carries the first
  // run's block (finite values, computed on and never stored).
  const int slots = layout_->slots;
  block_.assign(static_cast<size_t>(slots) * static_cast<size_t>(lanes), 0.0);
  for (int l = 0; l < lanes; ++l) {
    const RunMetrics* r = runs_[static_cast<size_t>(l)];
    if (r) present_ |= 1u << l;
    const double* b = (r ? r : first)->block_.data();
    for (int s = 0; s < slots; ++s) block_[static_cast<size_t>(s) * lanes + l] = b[s];
  }
}

void LaneMetrics::record(const double* t, unsigned on, const double* y, const double* force, const double* rail_z,
                         int rail_channels) {
  auto pass = lanes_ == 8 ? &record_lanes8 : &record_lanes4;
#ifdef RAILCAR_HAVE_AVX512_LOOP
  if (lanes_ == 8 && form_ == Form::best && railcar_avx512()) pass = &record_lanes8_avx512;
#endif
  pass(*layout_, block_.data(), t, on & present_, y, force, rail_z, rail_channels);
}

void LaneMetrics::store() const {
  if (!usable_) return;
  const int slots = layout_->slots;
  for (int l = 0; l < lanes_; ++l)
    if (RunMetrics* r = runs_[static_cast<size_t>(l)])
      for (int s = 0; s < slots; ++s) r->block_[static_cast<size_t>(s)] = block_[static_cast<size_t>(s) * lanes_ + l];
}

MetricsSummary RunMetrics::summary() const {
  MetricsSummary s = s_;
  const Layout& L = layout_;
  const double* a = block_.data();
  // The block's accumulators into the summary.
  s.steps = static_cast<long>(a[kSteps]);
  s.time_s = a[kTimeS];
  for (int b = 0; b < L.carbodies; ++b) {
    const double* c = a + L.carbody_slots + b * kCarbodySlots;
    CarbodyMetrics& cm = s.carbodies[static_cast<size_t>(b)];
    cm.roll_max_rad = c[kRollMax];
    cm.roll_min_rad = c[kRollMin];
    cm.roll_abs_max_rad = c[kRollAbs];
    cm.roll_abs_max_time_s = c[kRollAbsT];
    cm.bounce_max_m = c[kBounceMax];
    cm.bounce_min_m = c[kBounceMin];
    cm.bounce_abs_max_m = c[kBounceAbs];
    cm.bounce_abs_max_time_s = c[kBounceAbsT];
    cm.bounce_from_initial_max_m = c[kBounceInit];
    cm.bounce_from_initial_time_s = c[kBounceInitT];
    cm.bounce_to_rail_max_m = c[kRailMax];
    cm.bounce_to_rail_min_m = c[kRailMin];
    cm.bounce_to_rail_abs_max_m = c[kRailAbs];
    cm.pitch_max_rad = c[kPitchMax];
    cm.pitch_min_rad = c[kPitchMin];
    cm.pitch_abs_max_rad = c[kPitchAbs];
  }
  for (int w = 0; w < L.wheels; ++w) {
    const double* x = a + L.wheel_slots + w * kWheelSlots;
    WheelMetrics& wm = s.wheels[static_cast<size_t>(w)];
    wm.force_min_N = x[kForceMin];
    wm.force_min_time_s = x[kForceMinT];
    wm.force_max_N = x[kForceMax];
    wm.lift_time_s = x[kLift];
  }
  s.wheel_lift_time_s = a[kWheelLift];
  s.sidebearer_force_max_N = a[kSbMax];
  s.sidebearer_contact_time_s = a[kSbContact];
  for (int i = 0; i < L.sidebearers; ++i) s.sidebearers[static_cast<size_t>(i)].time_s = a[L.sidebearer_slots + i];
  s.centreplate_separation_max_m = a[kSepMax];
  s.centreplate_lift_time_s = a[kPlateLift];
  s.suspension_travel_max_m = a[kTravelMax];
  s.bottoming_time_s = a[kBottoming];
  for (int i = 0; i < L.axles; ++i) {
    s.axles[static_cast<size_t>(i)].force_abs_max_N = a[L.axle_slots + i * kAxleSlots + kAxleMax];
    s.axles[static_cast<size_t>(i)].force_abs_max_time_s = a[L.axle_slots + i * kAxleSlots + kAxleMaxT];
  }
  s.sidebearer_force_max_at = name_or_empty(contacts_, static_cast<int>(a[kSbAt]));
  s.centreplate_separation_max_at = name_or_empty(plates_, static_cast<int>(a[kSepAt]));
  s.suspension_travel_max_at = name_or_empty(nests_, static_cast<int>(a[kTravelAt]));
  // Ratios by division, so that ratio_max is RunOutput::wheel_force_max / static
  // bit for bit; dividing by a positive load keeps the order, so the extremes
  // of the ratios are the ratios of the extremes.
  s.wheel_load_ratio_min = std::numeric_limits<double>::infinity();
  s.wheel_load_ratio_max = -std::numeric_limits<double>::infinity();
  for (WheelMetrics& w : s.wheels) {
    w.ratio_min = w.force_min_N / w.static_load_N;
    w.ratio_max = w.force_max_N / w.static_load_N;
    if (w.ratio_min < s.wheel_load_ratio_min) {
      s.wheel_load_ratio_min = w.ratio_min;
      s.wheel_load_ratio_min_time_s = w.force_min_time_s;
      s.wheel_load_ratio_min_at = w.name;
    }
    if (w.ratio_max > s.wheel_load_ratio_max) {
      s.wheel_load_ratio_max = w.ratio_max;
      s.wheel_load_ratio_max_at = w.name;
    }
  }

  const bool none = s.steps == 0;
  s.axle_lateral_force_abs_max_N = s.axles.empty() || none ? kNaN : 0.0;
  for (AxleLateralMetrics& a : s.axles) {
    if (none) a.force_abs_max_N = a.force_abs_max_time_s = kNaN;
    else if (a.force_abs_max_N > s.axle_lateral_force_abs_max_N || s.axle_lateral_force_abs_max_at.empty()) {
      s.axle_lateral_force_abs_max_N = a.force_abs_max_N;
      s.axle_lateral_force_abs_max_at = a.name;
    }
  }
  for (size_t b = 0; b < s.carbodies.size(); ++b) {
    CarbodyMetrics& c = s.carbodies[b];
    const int* k = L.index.data() + L.carbody_at + 3 * b;  // roll, bounce, pitch
    if (none || k[0] < 0)
      c.roll_max_rad = c.roll_min_rad = c.roll_abs_max_rad = c.roll_abs_max_time_s = c.roll_p2p_rad = kNaN;
    else
      c.roll_p2p_rad = c.roll_max_rad - c.roll_min_rad;
    if (none || k[1] < 0) {
      c.bounce_max_m = c.bounce_min_m = c.bounce_abs_max_m = c.bounce_abs_max_time_s = c.bounce_p2p_m = kNaN;
      c.bounce_from_initial_max_m = c.bounce_from_initial_time_s = kNaN;
      c.bounce_to_rail_max_m = c.bounce_to_rail_min_m = c.bounce_to_rail_abs_max_m = c.bounce_to_rail_p2p_m = kNaN;
      if (k[1] < 0) c.bounce_rest_m = kNaN;
    } else {
      c.bounce_p2p_m = c.bounce_max_m - c.bounce_min_m;
      c.bounce_to_rail_p2p_m = c.bounce_to_rail_max_m - c.bounce_to_rail_min_m;
    }
    if (none || k[2] < 0)
      c.pitch_max_rad = c.pitch_min_rad = c.pitch_abs_max_rad = c.pitch_p2p_rad = kNaN;
    else
      c.pitch_p2p_rad = c.pitch_max_rad - c.pitch_min_rad;
  }
  // The headline: the largest over the carbodies, NaN if none has the figure
  // (std::fmax ignores a NaN operand; a comparison with NaN is false).
  s.roll_max_rad = s.roll_min_rad = s.roll_abs_max_rad = s.roll_abs_max_time_s = s.roll_p2p_rad = kNaN;
  s.bounce_abs_max_m = s.bounce_p2p_m = s.bounce_from_initial_max_m = s.bounce_from_initial_time_s = kNaN;
  s.bounce_to_rail_abs_max_m = s.bounce_to_rail_p2p_m = kNaN;
  s.pitch_abs_max_rad = s.pitch_p2p_rad = kNaN;
  for (const CarbodyMetrics& c : s.carbodies) {
    s.roll_max_rad = std::fmax(s.roll_max_rad, c.roll_max_rad);
    s.roll_min_rad = std::fmin(s.roll_min_rad, c.roll_min_rad);
    if (!(c.roll_abs_max_rad <= s.roll_abs_max_rad) && !std::isnan(c.roll_abs_max_rad)) {
      s.roll_abs_max_rad = c.roll_abs_max_rad;
      s.roll_abs_max_time_s = c.roll_abs_max_time_s;
    }
    if (!(c.roll_p2p_rad <= s.roll_p2p_rad) && !std::isnan(c.roll_p2p_rad)) {
      s.roll_p2p_rad = c.roll_p2p_rad;
      s.roll_p2p_at = c.name;
    }
    s.bounce_abs_max_m = std::fmax(s.bounce_abs_max_m, c.bounce_abs_max_m);
    s.bounce_p2p_m = std::fmax(s.bounce_p2p_m, c.bounce_p2p_m);
    if (!(c.bounce_from_initial_max_m <= s.bounce_from_initial_max_m) && !std::isnan(c.bounce_from_initial_max_m)) {
      s.bounce_from_initial_max_m = c.bounce_from_initial_max_m;
      s.bounce_from_initial_time_s = c.bounce_from_initial_time_s;
    }
    s.bounce_to_rail_abs_max_m = std::fmax(s.bounce_to_rail_abs_max_m, c.bounce_to_rail_abs_max_m);
    s.bounce_to_rail_p2p_m = std::fmax(s.bounce_to_rail_p2p_m, c.bounce_to_rail_p2p_m);
    s.pitch_abs_max_rad = std::fmax(s.pitch_abs_max_rad, c.pitch_abs_max_rad);
    s.pitch_p2p_rad = std::fmax(s.pitch_p2p_rad, c.pitch_p2p_rad);
  }
  if (none || s.wheels.empty()) {
    s.wheel_load_ratio_min = s.wheel_load_ratio_max = s.wheel_load_ratio_min_time_s = kNaN;
    for (WheelMetrics& w : s.wheels) w.force_min_N = w.force_max_N = w.ratio_min = w.ratio_max = w.force_min_time_s = kNaN;
  }
  if (none || s.sidebearers.empty()) s.sidebearer_force_max_N = kNaN;
  if (none || L.plates == 0) s.centreplate_separation_max_m = kNaN;
  if (none || L.nests == 0) s.suspension_travel_max_m = kNaN;
  return s;
}

std::vector<FlatMetric> flat_metrics_with_units(const MetricsSummary& s) {
  // Each metric's unit is declared here, with its name, once: the CSV headers
  // (core/output/csv_header.hpp) and the figures' axes take it from here.
  std::vector<FlatMetric> v = {
      {"steps", static_cast<double>(s.steps), "1"},
      {"time_s", s.time_s, "s"},
      {"settle_time_s", s.settle_time_s, "s"},
      {"roll_max_rad", s.roll_max_rad, "rad"},
      {"roll_max_deg", s.roll_max_rad * kDegPerRad, "deg"},
      {"roll_min_rad", s.roll_min_rad, "rad"},
      {"roll_min_deg", s.roll_min_rad * kDegPerRad, "deg"},
      {"roll_abs_max_rad", s.roll_abs_max_rad, "rad"},
      {"roll_abs_max_deg", s.roll_abs_max_rad * kDegPerRad, "deg"},
      {"roll_abs_max_time_s", s.roll_abs_max_time_s, "s"},
      {"roll_p2p_rad", s.roll_p2p_rad, "rad"},
      {"roll_p2p_deg", s.roll_p2p_rad * kDegPerRad, "deg"},
      {"bounce_abs_max_m", s.bounce_abs_max_m, "m"},
      {"bounce_p2p_m", s.bounce_p2p_m, "m"},
      {"bounce_from_initial_max_m", s.bounce_from_initial_max_m, "m"},
      {"bounce_from_initial_time_s", s.bounce_from_initial_time_s, "s"},
      {"pitch_abs_max_rad", s.pitch_abs_max_rad, "rad"},
      {"pitch_abs_max_deg", s.pitch_abs_max_rad * kDegPerRad, "deg"},
      {"pitch_p2p_rad", s.pitch_p2p_rad, "rad"},
      {"pitch_p2p_deg", s.pitch_p2p_rad * kDegPerRad, "deg"},
      {metric_name(MetricRole::wheel_load, "_load_ratio_min"), s.wheel_load_ratio_min, "1"},
      {metric_name(MetricRole::wheel_load, "_load_ratio_min_time_s"), s.wheel_load_ratio_min_time_s, "s"},
      {metric_name(MetricRole::wheel_load, "_load_ratio_max"), s.wheel_load_ratio_max, "1"},
      {metric_name(MetricRole::wheel_load, "_lift_time_s"), s.wheel_lift_time_s, "s"},
      {metric_name(MetricRole::contact_time, "_force_max_N"), s.sidebearer_force_max_N, "N"},
      {metric_name(MetricRole::contact_time, "_contact_time_s"), s.sidebearer_contact_time_s, "s"},
      {metric_name(MetricRole::plate_lift, "_separation_max_m"), s.centreplate_separation_max_m, "m"},
      {metric_name(MetricRole::plate_lift, "_lift_time_s"), s.centreplate_lift_time_s, "s"},
      {metric_name(MetricRole::suspension_travel, "_travel_max_m"), s.suspension_travel_max_m, "m"},
      {metric_name(MetricRole::bottoming, "_time_s"), s.bottoming_time_s, "s"},
  };
  for (const CarbodyMetrics& c : s.carbodies) {
    const std::string p = "carbody." + c.name + ".";
    const std::pair<const char*, double> rad[] = {{"roll_max", c.roll_max_rad},       {"roll_min", c.roll_min_rad},
                                                  {"roll_abs_max", c.roll_abs_max_rad}, {"roll_p2p", c.roll_p2p_rad},
                                                  {"pitch_max", c.pitch_max_rad},     {"pitch_min", c.pitch_min_rad},
                                                  {"pitch_abs_max", c.pitch_abs_max_rad}, {"pitch_p2p", c.pitch_p2p_rad}};
    for (const auto& [key, x] : rad) {
      v.push_back({p + key + "_rad", x, "rad"});
      v.push_back({p + key + "_deg", x * kDegPerRad, "deg"});
    }
    const FlatMetric other[] = {{"roll_abs_max_time_s", c.roll_abs_max_time_s, "s"},
                                {"bounce_rest_m", c.bounce_rest_m, "m"},
                                {"bounce_max_m", c.bounce_max_m, "m"},
                                {"bounce_min_m", c.bounce_min_m, "m"},
                                {"bounce_abs_max_m", c.bounce_abs_max_m, "m"},
                                {"bounce_abs_max_time_s", c.bounce_abs_max_time_s, "s"},
                                {"bounce_p2p_m", c.bounce_p2p_m, "m"},
                                {"bounce_from_initial_max_m", c.bounce_from_initial_max_m, "m"}};
    for (const FlatMetric& m : other) v.push_back({p + m.name, m.value, m.unit});
  }
  for (const WheelMetrics& w : s.wheels) {
    const std::string p = metric_name(MetricRole::wheel_load, ".") + w.name + ".";
    v.push_back({p + "static_load_N", w.static_load_N, "N"});
    v.push_back({p + "force_min_N", w.force_min_N, "N"});
    v.push_back({p + "force_min_time_s", w.force_min_time_s, "s"});
    v.push_back({p + "force_max_N", w.force_max_N, "N"});
    v.push_back({p + "ratio_min", w.ratio_min, "1"});
    v.push_back({p + "ratio_max", w.ratio_max, "1"});
    v.push_back({p + "lift_time_s", w.lift_time_s, "s"});
  }
  for (const ContactTime& c : s.sidebearers)
    v.push_back({metric_name(MetricRole::contact_time, ".") + c.name + ".contact_time_s", c.time_s, "s"});
  for (FlatMetric& m : added_metrics_with_units(s)) v.push_back(std::move(m));
  return v;
}

std::vector<FlatMetric> added_metrics_with_units(const MetricsSummary& s) {
  std::vector<FlatMetric> v = {{"bounce_to_rail_abs_max_m", s.bounce_to_rail_abs_max_m, "m"},
                               {"bounce_to_rail_p2p_m", s.bounce_to_rail_p2p_m, "m"}};
  for (const CarbodyMetrics& c : s.carbodies) {
    const std::string p = "carbody." + c.name + ".bounce_to_rail_";
    v.push_back({p + "max_m", c.bounce_to_rail_max_m, "m"});
    v.push_back({p + "min_m", c.bounce_to_rail_min_m, "m"});
    v.push_back({p + "abs_max_m", c.bounce_to_rail_abs_max_m, "m"});
    v.push_back({p + "p2p_m", c.bounce_to_rail_p2p_m, "m"});
  }
  if (!s.axles.empty()) {  // only where the car has lateral wheel/rail laws: vertical cars list nothing new
    v.push_back({metric_name(MetricRole::axle_lateral, "_force_abs_max_N"), s.axle_lateral_force_abs_max_N, "N"});
    for (const AxleLateralMetrics& a : s.axles) {
      const std::string p = metric_name(MetricRole::axle_lateral, ".") + a.name + ".";
      v.push_back({p + "force_abs_max_N", a.force_abs_max_N, "N"});
      v.push_back({p + "force_abs_max_time_s", a.force_abs_max_time_s, "s"});
    }
  }
  return v;
}

std::vector<std::pair<std::string, double>> flat_metrics(const MetricsSummary& s) {
  std::vector<std::pair<std::string, double>> v;
  for (FlatMetric& m : flat_metrics_with_units(s)) v.emplace_back(std::move(m.name), m.value);
  return v;
}

std::vector<std::pair<std::string, std::string>> metrics_texts(const MetricsSummary& s) {
  std::vector<std::pair<std::string, std::string>> v = {{"static_load_source", s.static_load_source},
          {"roll_p2p_at", s.roll_p2p_at},
          {metric_name(MetricRole::wheel_load, "_load_ratio_min_at"), s.wheel_load_ratio_min_at},
          {metric_name(MetricRole::wheel_load, "_load_ratio_max_at"), s.wheel_load_ratio_max_at},
          {metric_name(MetricRole::contact_time, "_force_max_at"), s.sidebearer_force_max_at},
          {metric_name(MetricRole::plate_lift, "_separation_max_at"), s.centreplate_separation_max_at},
          {metric_name(MetricRole::suspension_travel, "_travel_max_at"), s.suspension_travel_max_at}};
  if (!s.axles.empty()) v.push_back({metric_name(MetricRole::axle_lateral, "_force_abs_max_at"), s.axle_lateral_force_abs_max_at});
  return v;
}

Json metrics_document(const MetricsSummary& s) {
  Json j = Json::object();
  for (const auto& [key, value] : metrics_texts(s)) j[key] = value;
  for (const auto& [key, value] : flat_metrics(s)) j[key] = value;
  return j;
}

void write_metrics_json(std::ostream& os, const MetricsSummary& s) { os << json_lines(metrics_document(s)) << '\n'; }

namespace {

/// `steps`: the records the metrics counted after the settle time; none (a run
/// no longer than the settle time) is an empty window, said as such, not as a
/// limit exceeded (the verdict still fails: nothing was measured).
AarVerdict verdict(double roll_p2p_rad, double min_wheel_ratio, const std::string& body, long steps,
                   const MetricsOptions& o) {
  AarVerdict v;
  v.applies = o.aar_case != AarCase::none;
  v.body = body;
  v.roll_p2p_deg = roll_p2p_rad * kDegPerRad;
  v.roll_limit_deg = o.roll_limit_deg;
  v.min_wheel_ratio = min_wheel_ratio;
  v.min_wheel_limit = o.min_wheel_load_ratio;
  // Written as "within the limit" so that a NaN (no roll DOF, no step) fails.
  const bool roll_ok = v.roll_p2p_deg <= v.roll_limit_deg;
  const bool wheel_ok = v.min_wheel_ratio >= v.min_wheel_limit;
  const bool none = steps <= 0;
  v.pass = !none && roll_ok && wheel_ok;  // an empty window fails: nothing was measured
  char empty[96];
  std::snprintf(empty, sizeof empty, "not measured: no record after the settle time %.3g s", o.settle_time_s);
  char buf[480];
  std::snprintf(buf, sizeof buf,
                "carbody%s%s roll %.3f deg peak-to-peak (limit %.3g deg: %s), minimum wheel load %.2f %% of static "
                "(limit %.3g %%: %s)",
                body.empty() ? "" : " ", body.c_str(), v.roll_p2p_deg, v.roll_limit_deg,
                none ? empty : roll_ok ? "within" : "exceeded", 100.0 * v.min_wheel_ratio, 100.0 * v.min_wheel_limit,
                none ? empty : wheel_ok ? "within" : "below");
  if (v.applies)
    v.text = std::string("AAR Chapter XI ") + to_string(o.aar_case) + ": " + (v.pass ? "PASS" : "FAIL") + ": " + buf;
  else
    v.text = std::string("AAR Chapter XI: not applicable (not a twist-and-roll or pitch-and-bounce run): ") + buf;
  return v;
}

}  // namespace

AarVerdict aar_verdict(const MetricsSummary& s, const MetricsOptions& o) {
  return verdict(s.roll_p2p_rad, s.wheel_load_ratio_min, "", s.steps, o);
}

std::vector<AarVerdict> aar_verdicts_per_carbody(const MetricsSummary& s, const MetricsOptions& o) {
  std::vector<AarVerdict> v;
  for (const CarbodyMetrics& c : s.carbodies) v.push_back(verdict(c.roll_p2p_rad, s.wheel_load_ratio_min, c.name, s.steps, o));
  return v;
}

}  // namespace railcar
