// Wheel/rail contact of a wheelset from a real wheel and rail profile pair
// (issue 25, docs/lateral.md "The profile contact law"): the creep forces of
// Kalker's linear theory with the creep coefficients of the Hertz ellipse at
// each contact, the normal forces' lateral push (gravitational stiffness and
// flange contact) and saturation (Shen-Hedrick-Elkins, or FASTSIM on each
// wheel's Hertz ellipse, fastsim.hpp, which saturates the spin's part with
// the rest: saturation = "fastsim"), all from the contact
// functions of the pair against the lateral displacement y, precomputed by
// core/contact when the car is assembled (tabulate(), wheel_rail_profile.cpp)
// and stored in the instance's parameters. Two rows at the wheelset centre,
// a = the wheelset, b = "ground" (the track), as wheel_rail_creep:
//   lateral  d = -y    [m]      its force F_y on the wheelset [N]
//   yaw      d = -psi  [rad]    its moment M_z on the wheelset [N m]
//
// Per wheel i (L left, R right), with the table's rolling radius r_i, lever
// arm b_i (contact point to the wheelset centre, laterally), contact angle
// delta_i from the track vertical (roll included), normal force N_i and creep
// coefficients f11_i, f22_i, f23_i, at the running speed V and nominal
// rolling radius r0 (the axle turns at V / r0):
//   xi_x,L = -(r_L - r0)/r0 - b_L psi'/V,   xi_x,R = -(r_R - r0)/r0 + b_R psi'/V
//   eta_i  = y'/(V cos delta_i) - psi cos delta_i   (the lateral creepage in
//            the contact plane, contact_plane.hpp: the contact point slides
//            along its rail's surface, v_z = s tan(delta) y', since the
//            wheelset's rise and roll follow y through the geometry)
//   spin_L = psi'/V - sin(delta_L)/r0,      spin_R = psi'/V + sin(delta_R)/r0
//   F_x = -f11 xi_x,  F_t = -f22 eta - f23 spin,  M_z = f23 eta  (f33: see docs)
//   F_t along the patch's lateral tangent: lateral F_y = F_t cos delta,
//   vertical s F_t sin delta (s = +1 left, -1 right), the vertical part not
//   applied (no vertical row: the vertical dynamics are wheel_rail_contact's)
//   and counted in the wheel's V for the derailment quotients (wheels()).
// summed: F = F_y,L + F_y,R + (W/2)(tan delta_R - tan delta_L),
//         M = -b_L F_x,L + b_R F_x,R + M_z,L + M_z,R.
// On a cone on knife-edge rails at y = 0 this is wheel_rail_creep with spin
// and f33 = 0 to the small-angle order: its yaw's lateral creepage psi by
// cos^2(delta), the spin's force by cos(delta), the spin moment's y' by
// 1/cos(delta) (tests/components/wheel_rail_profile_test.cpp).
// On a track with lateral geometry (track_relative.hpp): y, psi relative to
// the track centreline at the axle, psi' absolute, and each wheel's columns
// read where it stands on its own rail, the left at y - y_L = y - g/2, the
// right at y - y_R = y + g/2 (g the gauge widening), so that a wider gauge
// moves both wheels off their rails' centred contact; the push is then the sum
// of each wheel's half (kPushL + kPushR).
// On a constant curve (set_track_curve; derived in wheel_rail_creep.hpp) y and
// psi are read against the track under the wheelset (less its offset k x^2/2
// and heading k x in the car's frame), and psi'/V becomes psi'/V + k in the
// longitudinal creepages and the spins; unchanged, bit for bit, at k = 0.
#pragma once

#include "components/connectors/connector_law.hpp"
#include "components/connectors/contact_plane.hpp"
#include "components/connectors/fastsim.hpp"
#include "components/connectors/track_relative.hpp"
#include "components/connectors/wheel_rail_creep.hpp"

namespace railcar {

struct WheelRailProfile : ConnectorLawBase<2> {
  static constexpr const char* name = "wheel_rail_profile";
  static constexpr bool reads_rate = true;
  static constexpr bool uses_lateral_rail = true;
  static constexpr const char* keys[] = {"friction_coefficient", "young_modulus",    "poisson_ratio",
                                         "axle_load",            "gauge",            "back_to_back",
                                         "nominal_radius",       "rail_inclination", "table_half_width",
                                         "knife_edge_crown_radius"};
  // After the keys: V, the table's half width and step as tabulated, then the table.
  static constexpr int kSpeed = 10, kHalfWidth = 11, kStep = 12, kTable = 13;
  /// The table's rows: y = -half width .. +half width in 120 equal steps
  /// (0.2 mm at the default 12 mm; docs/lateral.md).
  static constexpr int kRows = 121;
  /// The table's columns, per row.
  enum Column : int {
    kRadiusL,   // (r_L - r0) / r0
    kRadiusR,   // (r_R - r0) / r0
    kArmL,      // b_L [m]
    kArmR,      // b_R [m]
    kPush,      // (W/2)(tan delta_R - tan delta_L) [N]: the normal forces' net lateral force
    kNormalL,   // N_L = (W/2) / cos delta_L [N]
    kNormalR,   // N_R
    kSpinL,     // -sin(delta_L) / r0 [1/m]
    kSpinR,     // +sin(delta_R) / r0 [1/m]
    kF11L, kF22L, kF23L,  // [N, N, N m]
    kF11R, kF22R, kF23R,
    kPushL,     // -(W/2) tan delta_L [N]: the left wheel's part of kPush (gauge variation)
    kPushR,     // +(W/2) tan delta_R [N]
    kSemiAL, kSemiBL,  // the left contact's Hertz semi-axes a (rolling direction), b [m] (FASTSIM)
    kSemiAR, kSemiBR,
    kColumns
  };
  /// After the table: tan of the wheel profile's flange angle (Nadal's delta;
  /// contact::flange_angle), for the derailment quotients only; then the curve
  /// (set_track_curve): k, the track's offset and heading at the wheelset.
  static constexpr int kFlangeTan = kTable + kRows * kColumns;
  static constexpr int kCurve = kFlangeTan + 1;
  static constexpr int stored = kCurve + 3;
  static constexpr int speed_slot = kSpeed;
  static constexpr int curve_slot = kCurve;
  static constexpr const char* row_names[] = {"lateral", "yaw"};
  static constexpr RowAxis row_axes[] = {RowAxis::lateral, RowAxis::yaw};
  /// Row 0 is the net lateral force of the rails on the axle (run metrics).
  static constexpr MetricRole metric_role = MetricRole::axle_lateral;
  // The law's mode: the saturation chosen (none, Shen-Hedrick-Elkins or FASTSIM).
  static constexpr int kSaturation = 1, kFastsim = 2;
  /// normal_load = "wheel_loads": each wheel's normal force from its vertical
  /// load (LawInput::load), not from axle_load (load_scale).
  static constexpr int kWheelLoads = 4;
  /// normal_load = "moment_balance": each wheel's vertical load from the
  /// roll-moment balance of a roll-free wheelset under axle_load at its axle
  /// centre (balanced_loads; docs/lateral.md "Gravitational stiffness: the
  /// equal-load push against virtual work"); not read from the car.
  static constexpr int kMomentBalance = 8;
  /// FASTSIM's strips (and elements per strip) per contact: docs/lateral.md
  /// "Tangential contact" gives the convergence behind the count.
  static constexpr int kFastsimStrips = 16;

  /// One wheel's creep forces saturated by FASTSIM on its Hertz ellipse
  /// (semi-axes a, b) from its creep coefficients, creepages and linear forces
  /// (fx, fy), and its spin moment mz scaled as |F| / |F_lin| (FASTSIM's own
  /// moment is not Kalker's linear f23 eta at small creepage with three
  /// flexibilities, so the linear moment keeps its limit this way).
  static void fastsim_wheel(double a, double b, double f11, double f22, double f23, double xi, double eta, double phi,
                            double mu_n, double& fx, double& fy, double& mz) {
    const FastsimForces f = fastsim(a, b, f11, f22, f23, xi, eta, phi, mu_n, kFastsimStrips);
    const double lin = std::sqrt(fx * fx + fy * fy);
    if (lin > 0.0) mz *= std::sqrt(f.fx * f.fx + f.fy * f.fy) / lin;
    fx = f.fx;
    fy = f.fy;
  }

  /// How one wheel's tabulated contact (at the reference load W/2) scales to
  /// its load Q (normal_load = "wheel_loads"; docs/lateral.md "The wheels'
  /// own loads"): with s = Q / (W/2) (0 for a lifted wheel, Q <= 0), the
  /// normal force N = Q / cos(delta) and the push Q tan(delta) by s; Hertz's
  /// semi-axes a, b ~ N^(1/3) (Johnson, Contact Mechanics, 1985, eq. 4.5
  /// with the curvatures fixed by the place), so f11, f22 = G a b C ~ N^(2/3)
  /// and f23 = G (a b)^(3/2) C23 ~ N (Kalker 1967; Garg & Dukkipati 1984,
  /// the forms of core/contact/kalker_coefficients.cpp).
  struct LoadScale {
    double normal, f, f23, axis;
  };
  static LoadScale load_scale(const double* p, double q) {
    const double s = q > 0.0 ? q / (0.5 * p[3]) : 0.0;
    const double c = std::cbrt(s);
    return {s, c * c, s, c};
  }
  /// The mode reads the wheels' loads (connector_law.hpp reads_wheel_loads).
  static bool reads_wheel_loads(int mode) { return (mode & kWheelLoads) != 0; }
  /// Whether each wheel's normal force scales with a load of its own (read
  /// from the car, or from the moment balance), not W/2.
  static bool own_loads(int mode) { return (mode & (kWheelLoads | kMomentBalance)) != 0; }

  /// Row i's value of column c (any row, the last included).
  static double row_value(const double* p, int i, int c) { return p[kTable + i * kColumns + c]; }
  /// The linear interpolation of column c at fraction t of the way from row i
  /// to row i+1 (i at most kRows - 2: it reads row i+1).
  static double at(const double* p, int i, double t, int c) {
    const double* r = p + kTable + i * kColumns + c;
    return r[0] + t * (r[kColumns] - r[0]);
  }

  /// Where y falls in the table: row i (at most kRows - 2), the clamped
  /// fraction t and the unclamped t_out (the push's extrapolation).
  struct Place {
    int i;
    double t, t_out;
  };
  static Place place(const double* p, double y) {
    // The interval of y; beyond the table every function keeps its end value
    // except the normal forces' push, which goes on along its end slope (a
    // stiff flange wall, where the search found no contact further out).
    const double u = (y + p[kHalfWidth]) / p[kStep];
    double fi = std::floor(u);
    if (fi < 0.0) fi = 0.0;
    if (fi > kRows - 2) fi = kRows - 2;
    const double t_out = u - fi;
    return {static_cast<int>(fi), t_out < 0.0 ? 0.0 : (t_out > 1.0 ? 1.0 : t_out), t_out};
  }

  /// The two wheels' vertical loads (Q_L, Q_R) of a roll-free wheelset on
  /// rigid, frictionless contacts under the axle load W (p[3]) at its centre,
  /// each wheel read at its place (fraction t) in the table (normal_load =
  /// "moment_balance"; docs/lateral.md "Gravitational stiffness"): Q_L + Q_R =
  /// W and no roll moment about the centre from the two normal forces, each
  /// (lateral -Q_L tan delta_L on the left, +Q_R tan delta_R on the right,
  /// vertical Q) acting at its contact, b lateral from the centre (the arm
  /// columns) and h = r0 (1 + (r - r0)/r0) below it (the rolling radius; the
  /// roll's part of the height, b sin(phi), is dropped, a relative error of
  /// order tan(delta) phi):
  ///   Q_L (b_L - h_L tan delta_L) = Q_R (b_R - h_R tan delta_R).
  /// A normal force's line of action passing beyond the centre (a steep
  /// flange, b < h tan delta: no balance with both loads positive) puts the
  /// whole load on that wheel; at the centre of a symmetric pair W/2 each.
  static void balanced_loads(const double* p, const Place& L, const Place& R, double& ql, double& qr) {
    const double W = p[3], half = 0.5 * W, r0 = p[6];
    const double tl = -at(p, L.i, L.t, kPushL) / half, tr = at(p, R.i, R.t, kPushR) / half;
    const double al = std::fmax(at(p, L.i, L.t, kArmL) - r0 * (1.0 + at(p, L.i, L.t, kRadiusL)) * tl, 0.0);
    const double ar = std::fmax(at(p, R.i, R.t, kArmR) - r0 * (1.0 + at(p, R.i, R.t, kRadiusR)) * tr, 0.0);
    if (!(al + ar > 0.0)) {
      ql = qr = half;
      return;
    }
    ql = W * ar / (al + ar);
    qr = W - ql;
  }

  /// Whether a wheel stands past the table on its flange's side: the left
  /// wheel's place beyond +half width, the right's beyond -half width (the
  /// table's rows are of the wheelset, so the other wheel is past it too, on
  /// its tread's field side). There every column is its end value and the push
  /// its end slope's continuation: the flange has climbed past the table.
  static bool beyond(const Place& q, int side) { return side == 0 ? q.t_out > 1.0 : q.t_out < 0.0; }

  /// Where the wheels stand at one state: relative to the track at the axle
  /// (track_relative.hpp) and, on a curve, to the track under the wheelset
  /// (set_track_curve), each wheel in the table against its own rail, the
  /// left at y - y_L, the right at y - y_R. The one placement of the law:
  /// creep() (so evaluate() and wheels()) and beyond_table() read it.
  struct Where {
    TrackRelative rel;
    TrackCurve on;
    Place L, R;
  };
  static Where where(const double* p, const LawInput<2>& in) {
    TrackRelative rel = track_relative(in, p[kSpeed]);
    const TrackCurve on = on_track_curve(rel, p + kCurve, in);
    return {rel, on, place(p, rel.y - rel.half_g), place(p, rel.y + rel.half_g)};
  }
  /// Each wheel past the table on its flange's side at one state (the
  /// `beyond_table` hook, connector_law.hpp WheelPairForces::beyond_table):
  /// where() and beyond() only, no creep force evaluated, so that the run can
  /// ask it at every step (docs/metrics.md "Wheel climb"); the same flags, bit
  /// for bit, as wheels() at that state.
  static void beyond_table(const double* p, int, const LawInput<2>& in, bool out[2]) {
    const Where w = where(p, in);
    out[0] = beyond(w.L, 0);
    out[1] = beyond(w.R, 1);
  }

  /// Each wheel's creep forces at one state (saturated if chosen), where
  /// each wheel falls in the table (its place against its own rail) and, with
  /// the wheels' loads, each wheel's scale (load_scale; 1 without).
  struct Creep {
    Place L, R;
    double half_g;
    double fxl, fyl, mzl, fxr, fyr, mzr;  // F_y: the lateral creep force's lateral part, F_t cos(delta)
    double sl, sr;  // each wheel's load over W/2 (normal_load = "wheel_loads" or "moment_balance"), else 1
    double fzl, fzr;  // its vertical part s F_t sin(delta), not applied (wheels(): the quotients' V)
  };
  /// A wheel's lateral tangent (contact_plane.hpp) at its place, from the
  /// tan(delta) of its push column (the unscaled W/2 column: kPushL =
  /// -(W/2) tan delta_L, kPushR = +(W/2) tan delta_R), read as the push is.
  static ContactTangent tangent_at(const double* p, const Place& q, int side) {
    const double t = at(p, q.i, q.t, side == 0 ? kPushL : kPushR) / (0.5 * p[3]);
    return contact_tangent_from_tan(side == 0 ? -t : t, side == 0 ? 1.0 : -1.0);
  }
  static Creep creep(const double* p, int mode, const LawInput<2>& in) {
    const double V = p[kSpeed];
    // Relative to the track at the axle, each wheel on its own rail
    // (where()): the left wheel's columns at y - y_L, the right's at y - y_R;
    // the same place, bit for bit, without gauge variation. On a curve:
    // against the track under the wheelset, in a frame that turns at V k.
    const Where w = where(p, in);
    const TrackRelative& rel = w.rel;
    const TrackCurve& on = w.on;
    const bool curve = on.on;
    const double psi = rel.psi, yd = rel.yd, psid = rel.psid;
    const double turn = curve ? psid / V + on.k : psid / V;  // the yaw rate over V
    const Place L = w.L, R = w.R;
    // Each wheel's lateral creepage in its contact plane (contact_plane.hpp), the contact point
    // sliding along its rail (v_z = s tan(delta) y': this law's wheelset follows the rail rigidly).
    const ContactTangent tl = tangent_at(p, L, 0), tr = tangent_at(p, R, 1);
    const double eta_l = contact_lateral_creepage(tl, yd, contact_constrained_rise_rate(tl, yd), V, psi);
    const double eta_r = contact_lateral_creepage(tr, yd, contact_constrained_rise_rate(tr, yd), V, psi);
    const double xl = -at(p, L.i, L.t, kRadiusL) - (curve ? at(p, L.i, L.t, kArmL) * turn : at(p, L.i, L.t, kArmL) * psid / V);
    const double xr = -at(p, R.i, R.t, kRadiusR) + (curve ? at(p, R.i, R.t, kArmR) * turn : at(p, R.i, R.t, kArmR) * psid / V);
    const double sl = turn + at(p, L.i, L.t, kSpinL), sr = turn + at(p, R.i, R.t, kSpinR);
    double f11l = at(p, L.i, L.t, kF11L), f22l = at(p, L.i, L.t, kF22L), f23l = at(p, L.i, L.t, kF23L);
    double f11r = at(p, R.i, R.t, kF11R), f22r = at(p, R.i, R.t, kF22R), f23r = at(p, R.i, R.t, kF23R);
    double nl = at(p, L.i, L.t, kNormalL), nr = at(p, R.i, R.t, kNormalR);
    double axl = 1.0, axr = 1.0, scale_l = 1.0, scale_r = 1.0;
    const bool loads = own_loads(mode);
    if (loads) {
      double ql = 0.0, qr = 0.0;
      if (mode & kMomentBalance)
        balanced_loads(p, L, R, ql, qr);
      else
        ql = in.load[0], qr = in.load[1];
      const LoadScale a = load_scale(p, ql), b = load_scale(p, qr);
      f11l *= a.f, f22l *= a.f, f23l *= a.f23, nl *= a.normal, axl = a.axis, scale_l = a.normal;
      f11r *= b.f, f22r *= b.f, f23r *= b.f23, nr *= b.normal, axr = b.axis, scale_r = b.normal;
    }
    // A lifted wheel (N = 0) has no ellipse and no force (its linear forces are 0 already).
    const WheelCreep l = wheel_creep(mode, loads && !(nl > 0.0), at(p, L.i, L.t, kSemiAL) * axl,
                                     at(p, L.i, L.t, kSemiBL) * axl, f11l, f22l, f23l, xl, eta_l, sl, p[0] * nl);
    const WheelCreep r = wheel_creep(mode, loads && !(nr > 0.0), at(p, R.i, R.t, kSemiAR) * axr,
                                     at(p, R.i, R.t, kSemiBR) * axr, f11r, f22r, f23r, xr, eta_r, sr, p[0] * nr);
    const TrackComponents gl = contact_tangent_force(tl, l.fy), gr = contact_tangent_force(tr, r.fy);
    return {L, R, rel.half_g, l.fx, gl.fy, l.mz, r.fx, gr.fy, r.mz, scale_l, scale_r, gl.fz, gr.fz};
  }

  /// One contact's creep forces, the one creep path of this law and of the
  /// elastic wheel law (wheel_rail_elastic.hpp): Kalker's linear F_x = -f11 xi,
  /// F_y = -f22 eta - f23 phi and spin moment M_z = f23 eta, saturated as the
  /// mode says, by FASTSIM on the Hertz ellipse (semi-axes a along the rolling
  /// direction, b lateral) or by Shen-Hedrick-Elkins, against mu N = mu_n;
  /// `lifted`: the contact carries no normal force, its linear forces stand.
  struct WheelCreep {
    double fx, fy, mz;
  };
  static WheelCreep wheel_creep(int mode, bool lifted, double a, double b, double f11, double f22, double f23,
                                double xi, double eta, double phi, double mu_n) {
    WheelCreep w{-f11 * xi, -f22 * eta - f23 * phi, f23 * eta};
    if (mode & kFastsim) {
      if (!lifted) fastsim_wheel(a, b, f11, f22, f23, xi, eta, phi, mu_n, w.fx, w.fy, w.mz);
    } else if (mode & kSaturation) {
      const double e = lifted ? 1.0 : WheelRailCreep::saturation_factor(std::sqrt(w.fx * w.fx + w.fy * w.fy), mu_n);
      w.fx *= e;
      w.fy *= e;
      w.mz *= e;
    }
    return w;
  }

  /// The normal forces' push: the tabulated difference where both wheels
  /// stand at one place (its bits as before lateral input), else each wheel's
  /// half; with the wheels' loads, each wheel's half at its own load.
  static double push(const double* p, int mode, const Creep& c) {
    if (own_loads(mode)) return at(p, c.L.i, c.L.t_out, kPushL) * c.sl + at(p, c.R.i, c.R.t_out, kPushR) * c.sr;
    return c.half_g == 0.0 ? at(p, c.L.i, c.L.t_out, kPush)
                           : at(p, c.L.i, c.L.t_out, kPushL) + at(p, c.R.i, c.R.t_out, kPushR);
  }

  static LawOutput<2> evaluate(const double* p, int mode, const LawInput<2>& in) {
    const Creep c = creep(p, mode, in);
    const double f_lat = c.fyl + c.fyr + push(p, mode, c);
    const double m_yaw = -at(p, c.L.i, c.L.t, kArmL) * c.fxl + at(p, c.R.i, c.R.t, kArmR) * c.fxr + c.mzl + c.mzr;
    return {{f_lat, m_yaw}};
  }
#ifndef RAILCAR_GENERATED_KERNEL
  /// tan(delta) of row i's left (side 0) or right (side 1) contact, flange-ward
  /// positive: |tan| from the normal force N = (W/2) / cos(delta), its sign
  /// from the spin column (-sin(delta_L) / r0, +sin(delta_R) / r0).
  static double row_tan(const double* p, int i, int side) {
    const double ratio = row_value(p, i, side == 0 ? kNormalL : kNormalR) / (0.5 * p[3]);
    const double magnitude = std::sqrt(std::fmax(ratio * ratio - 1.0, 0.0));
    const double spin = row_value(p, i, side == 0 ? kSpinL : kSpinR);
    return (side == 0 ? -spin : spin) < 0.0 ? -magnitude : magnitude;
  }
  /// Each wheel's lateral force at one state (docs/metrics.md, "Derailment
  /// quotients"): its creep force's lateral part F_t cos(delta) plus its normal
  /// force's lateral part, -(W/2) tan(delta_L) on the left wheel and +(W/2)
  /// tan(delta_R) on the right, tan(delta) interpolated between the table's
  /// rows as the push is (so the two sum to row 0's force, up to rounding);
  /// its vertical force is its normal force's vertical part, W/2 (or with the
  /// wheels' loads its load Q, Q tan(delta) laterally), plus its creep force's
  /// vertical part s F_t sin(delta), which the law does not apply (no vertical
  /// row) but which the contact carries: with it a saturated flange's L/V is
  /// Nadal's (contact_plane.hpp). `creep_vertical` is that part alone, added
  /// to a vertical contact's load where the quotients read V from one.
  static WheelPairForces wheels(const double* p, int mode, const LawInput<2>& in) {
    const Creep c = creep(p, mode, in);
    const double half = 0.5 * p[3];
    const double vl = own_loads(mode) ? half * c.sl : half, vr = own_loads(mode) ? half * c.sr : half;
    double lateral_tan[2], angle[2];
    for (int side = 0; side < 2; ++side) {
      const Place& at_rail = side == 0 ? c.L : c.R;  // each wheel at its own place (gauge variation)
      const double a = row_tan(p, at_rail.i, side), b = row_tan(p, at_rail.i + 1, side);
      lateral_tan[side] = a + at_rail.t_out * (b - a);
      angle[side] = std::atan(a + at_rail.t * (b - a));
    }
    WheelPairForces f{{c.fyl - vl * lateral_tan[0], c.fyr + vr * lateral_tan[1]}, {vl + c.fzl, vr + c.fzr},
                      {angle[0], angle[1]}, std::atan(p[kFlangeTan]), p[0], {beyond(c.L, 0), beyond(c.R, 1)}};
    f.creep_vertical[0] = c.fzl;
    f.creep_vertical[1] = c.fzr;
    return f;
  }
#endif
  /// Steepest stiffness and damping of each row (stable step): the normal
  /// forces' steepest lateral slope (the flange), the creep damping 2 f22 / V
  /// laterally and 2 f11 b^2 / V in yaw, at the table's largest coefficients.
  /// With the wheels' loads, at the whole axle load on one wheel (s = 2, the
  /// other wheel lifted: the largest quasi-static load transfer): the push
  /// by 2, the creep damping by 2^(2/3) (load_scale). With the moment
  /// balance's loads, the push's steepest slope sampled at a quarter of the
  /// table's step (its loads vary within a row), the damping as above.
  static LawTangent tangent(const double* p, int mode, int row) {
    const double V = p[kSpeed];
    double k = 0.0, c = 0.0;
    for (int i = 0; i < kRows; ++i) {
      if (row == 0) {
        if (i + 1 < kRows) k = std::fmax(k, std::fabs(at(p, i, 1.0, kPush) - at(p, i, 0.0, kPush)) / p[kStep]);
        c = std::fmax(c, (row_value(p, i, kF22L) + row_value(p, i, kF22R)) / V);
      } else {
        const double bl = row_value(p, i, kArmL), br = row_value(p, i, kArmR);
        c = std::fmax(c, (row_value(p, i, kF11L) * bl * bl + row_value(p, i, kF11R) * br * br) / V);
      }
    }
    if (own_loads(mode)) {
      const LoadScale s = load_scale(p, p[3]);
      if ((mode & kMomentBalance) && row == 0) k = balanced_push_slope(p);
      return {k * ((mode & kMomentBalance) ? 1.0 : s.normal), c * s.f};
    }
    return {k, c};
  }
  /// The steepest slope of the moment balance's push across the table, at a
  /// quarter of its step (tangent).
  static double balanced_push_slope(const double* p) {
    const double h = 0.25 * p[kStep];
    double k = 0.0, before = 0.0;
    for (int j = 0; j <= 4 * (kRows - 1); ++j) {
      const Place q = place(p, -p[kHalfWidth] + j * h);
      double ql = 0.0, qr = 0.0;
      balanced_loads(p, q, q, ql, qr);
      const double half = 0.5 * p[3];
      const double f = at(p, q.i, q.t_out, kPushL) * ql / half + at(p, q.i, q.t_out, kPushR) * qr / half;
      if (j > 0) k = std::fmax(k, std::fabs(f - before) / h);
      before = f;
    }
    return k;
  }
  static void open(double* p) {
    for (int i = 0; i < kRows; ++i) {
      double* r = p + kTable + i * kColumns;
      r[kPush] = r[kPushL] = r[kPushR] = r[kF11L] = r[kF22L] = r[kF23L] = r[kF11R] = r[kF22R] = r[kF23R] = 0.0;
    }
  }
  static const char* linearisation_note(const LinearisationChoice&) {
    return "wheel_rail_profile: Kalker's linear creep and the profiles' contact functions about the centred run; "
           "saturation, if chosen, acts there already: each wheel's contact-angle spin sin(delta)/r0 gives it a "
           "lateral creep force f23 sin(delta)/r0 (the two wheels' cancel), so its creep slopes are the saturated "
           "ones, below Kalker's (docs/lateral.md); the tables are linear between rows 0.2 mm apart at the default "
           "width, so the linearisation is the slope across the centre row; the creep damping falls as 1/V";
  }
#ifndef RAILCAR_GENERATED_KERNEL
  /// The `saturation` word's mode bits (kSaturation, kFastsim; 0 for "none" or
  /// no word), the one parse of this law and of the elastic wheel law.
  static int saturation_mode(const std::map<std::string, std::string>& w) {
    const auto it = w.find("saturation");
    if (it == w.end()) return 0;
    return it->second == "shen_hedrick_elkins" ? kSaturation : (it->second == "fastsim" ? kFastsim : 0);
  }
  static int mode(const std::map<std::string, std::string>& w) {
    const auto n = w.find("normal_load");
    const int loads = n == w.end() ? 0
                      : n->second == "wheel_loads" ? kWheelLoads
                      : n->second == "moment_balance" ? kMomentBalance : 0;
    return loads | saturation_mode(w);
  }
  /// A wheel's contact angle [rad] from the track vertical at y (against the
  /// track): its size from the normal force, N = (W/2)/cos(delta), its sign
  /// from the spin column (-+ sin(delta)/r0), between rows as evaluate() reads
  /// them (the end values beyond the table): quasi-static curving's flange contact.
  static double contact_angle(const double* p, double y, bool left) {
    double u = (y + p[kHalfWidth]) / p[kStep];
    u = u < 0.0 ? 0.0 : (u > kRows - 1 ? kRows - 1 : u);
    const int i = static_cast<int>(std::fmin(std::floor(u), kRows - 2.0));
    const double c = 0.5 * p[3] / at(p, i, u - i, left ? kNormalL : kNormalR);
    const double spin = at(p, i, u - i, left ? kSpinL : kSpinR);
    return std::copysign(std::acos(std::fmin(c, 1.0)), left ? -spin : spin);
  }
  /// Fills the half width, step and table from the profile files and the
  /// keys (p[0..9] already set). Returns "" or what is wrong with the input.
  static std::string tabulate(double* p, const ParameterValues& values);
  static const ComponentSchema& schema();
#endif
};

}  // namespace railcar
