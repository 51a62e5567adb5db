// Elastic (penetration) wheel/rail contact of ONE wheel from a real wheel and
// rail profile pair (issue 25, docs/lateral.md "The elastic wheel law"): the
// wheelset's height, roll, lateral displacement and yaw are its own DOFs, and
// each contact branch of the wheel (tread, flange, field side: core/contact's
// WheelGapTable::branch) that penetrates its rail carries a Hertz normal force
// along its own normal (hertz_point.hpp, Johnson 1985 section 4.2) and creep
// forces at its own ellipse and load (Kalker's coefficients, saturated as
// wheel_rail_profile's creep path does, WheelRailProfile::wheel_creep). The
// elastic contact of Shabana, Zaazaa & Sugiyama, Railroad Vehicle Dynamics: A
// Computational Approach (CRC 2008), with one Hertz force per contact point.
//
// One instance per wheel, at the wheelset's centre, a = the wheelset (a body
// with vertical, lateral, roll and yaw freedoms), against its rail (`rail`):
//   vertical  d = z_rail - z   [m]    (uses_rail)  its force F_z on the wheelset [N]
//   lateral   d = -y           [m]                 F_y [N]
//   roll      d = -phi         [rad]               M_x [N m]
//   yaw       d = -psi         [rad]               M_z [N m]
// The wheel's side (+1 left, -1 right) is written by the assembler from
// `rail` (rail_side_slot). The two instances of a wheelset sum to the
// wheelset's contact; each carries its own wheel whole, so the assembler
// refuses another wheel/rail law on the same wheel (whole_wheel).
//
// Per branch k of the wheel, read from the instance's table at (s y_w, s phi)
// (s the side; the right wheel is the left one mirrored), y_w = y -+ g/2 the
// wheel against its own rail (gauge variation; track_relative.hpp):
//   g_k      the least vertical distance with the axle centre at the crowns' height
//   h        = h0 - d_0, the axle centre above this wheel's rail crown
//            (h0 = -g_tread(0, 0): at z = 0 the centred tread just touches)
//   dv_k     = -(g_k + h) > 0: the branch penetrates
//   N_k      = (dv_k cos(theta_k) / c_k)^(3/2), along the branch's normal; on a
//            track in series (track_stiffness..., track_in_series.hpp) one
//            rail per wheel, pushed down by u under all its branches (K_z u =
//            sum N_k cos(theta_k)), N_k the root of (dv_k - u) cos(theta_k) =
//            c_k N^(2/3) + sin^2(theta_k) N / K_y, plus its share of the
//            support's normal damping C_n at the point's approach rate, >= 0
//   creep:   xi_x = -(r_k - r0)/r0 - s b_k psi'/V, and in the contact's plane
//            (contact_plane.hpp) the lateral creepage along the patch's
//            lateral tangent t = (cos theta_k, s sin theta_k):
//              eta = (v_y cos theta_k + s v_z sin theta_k)/V - psi cos theta_k,
//            v_y = y' - l_k phi', v_z = z' - z_rail' + s b_k phi' the contact
//            point's velocity against its rail (l_k = Z_k - h its height
//            relative to the axle centre, so a roll rate moves it by -l_k phi'
//            laterally and by s b_k phi' vertically),
//            spin = psi'/V - s sin(theta_k)/r0, with f11 = k11 N^(2/3),
//            f22 = k22 N^(2/3), f23 = k23 N (the ellipse's semi-axes ~ N^(1/3),
//            Johnson eq. 4.5 with the curvatures fixed by the place), k's
//            and c from Hertz and Kalker at 1 N when the car is assembled.
// The lateral creep force F_t acts along t at the contact: laterally F_t cos
// theta, vertically s F_t sin theta (so a saturated flange's L/V is Nadal's),
// with its roll moment s b F_z - l F_y; the longitudinal force along x; the
// spin moment about the yaw axis as before (docs/lateral.md).
// On a constant curve (set_track_curve) y and psi are read against the track
// under the wheelset and psi'/V becomes psi'/V + k, as wheel_rail_profile.
#pragma once

#include "components/connectors/connector_law.hpp"
#include "components/connectors/contact_plane.hpp"
#include "components/connectors/hertz_point.hpp"
#include "components/connectors/track_in_series.hpp"
#include "components/connectors/track_relative.hpp"
#include "components/connectors/wheel_rail_profile.hpp"

namespace railcar {

struct WheelRailElastic : ConnectorLawBase<4> {
  static constexpr const char* name = "wheel_rail_elastic";
  static constexpr bool reads_rate = true;
  static constexpr bool uses_rail = true;
  static constexpr bool uses_lateral_rail = true;
  /// The law carries its wheel's whole contact (vertical and lateral): the
  /// assembler refuses another wheel_load or axle_lateral law on that wheel.
  static constexpr bool whole_wheel = true;
  static constexpr ReportGroup report_group = ReportGroup::wheel_rail_contact;
  /// Row 0 is the wheel's vertical load (the wheel-load metrics, the wheel report).
  static constexpr MetricRole metric_role = MetricRole::wheel_load;
  static constexpr bool default_channel = true;
  static constexpr const char* keys[] = {"friction_coefficient", "young_modulus",    "poisson_ratio",
                                         "gauge",                "back_to_back",     "nominal_radius",
                                         "rail_inclination",     "table_half_width", "roll_half_width",
                                         "knife_edge_crown_radius", "largest_wheel_load",
                                         "track_stiffness", "track_damping", "track_lateral_stiffness",
                                         "track_lateral_damping"};
  /// The track's support in series with the contact (track_in_series.hpp): its keys' slots.
  static constexpr int kTrackK = 11, kTrackC = 12, kTrackLateralK = 13, kTrackLateralC = 14;
  // After the keys: V, the side, r0, h0, the table's half widths and steps as tabulated, then the table.
  static constexpr int kSpeed = 15, kSide = 16, kR0 = 17, kH0 = 18, kYMax = 19, kYStep = 20, kRollMax = 21,
                       kRollStep = 22, kTable = 23;
  /// The table: y nodes by roll nodes, three branches (flange, tread, field).
  static constexpr int kNy = 97, kNr = 33, kBranches = 3;
  enum Column : int {
    kValid,     // 1: the branch has a minimum at the node with a Hertz ellipse, else 0
    kGap,       // g [m], the axle centre at the crowns' height (left wheel)
    kAngle,     // theta [rad], towards the track centre positive
    kArm,       // Y - y [m]: the contact's lateral distance from the axle centre
    kHeight,    // Z [m]: the contact's height (the axle centre at the crowns' height)
    kRadius,    // (r - r0) / r0
    kApproach,  // Hertz's approach at 1 N [m]
    kSemiA, kSemiB,  // the ellipse's semi-axes at 1 N [m] (a rolling direction, b lateral)
    kK11, kK22, kK23,  // f11, f22 at 1 N [N], f23 at 1 N [N m]: f11 = k11 N^(2/3), f23 = k23 N
    kColumns
  };
  /// After the table: tan of the wheel profile's flange angle (Nadal's delta,
  /// contact::flange_angle, as wheel_rail_profile's), for the derailment
  /// quotients only; then the curve (set_track_curve).
  static constexpr int kFlangeTan = kTable + kNy * kNr * kBranches * kColumns;
  static constexpr int kCurve = kFlangeTan + 1;
  static constexpr int stored = kCurve + 3;
  static constexpr int speed_slot = kSpeed;
  static constexpr int curve_slot = kCurve;
  /// Where the assembler writes the wheel's side from `rail`: +1 left, -1 right.
  static constexpr int rail_side_slot = kSide;
  static constexpr const char* row_names[] = {"vertical", "lateral", "roll", "yaw"};
  static constexpr RowAxis row_axes[] = {RowAxis::vertical, RowAxis::lateral, RowAxis::roll, RowAxis::yaw};

  /// The value of column c of branch k at node (i, j).
  static double node(const double* p, int k, int i, int j, int c) {
    return p[kTable + ((k * kNy + i) * kNr + j) * kColumns + c];
  }
  /// Where (y, roll) (left wheel's coordinates) falls: the cell (i, j) and
  /// the fractions (s, t), clamped to the table (end values beyond it).
  struct Cell {
    int i, j;
    double s, t;
  };
  static Cell cell(const double* p, double y, double roll) {
    double u = (y + p[kYMax]) / p[kYStep], w = (roll + p[kRollMax]) / p[kRollStep];
    u = u < 0.0 ? 0.0 : (u > kNy - 1 ? kNy - 1 : u);
    w = w < 0.0 ? 0.0 : (w > kNr - 1 ? kNr - 1 : w);
    const int i = static_cast<int>(std::fmin(std::floor(u), kNy - 2.0));
    const int j = static_cast<int>(std::fmin(std::floor(w), kNr - 2.0));
    return {i, j, u - i, w - j};
  }
  /// Bilinear in the cell; valid where all four corners are.
  static bool valid(const double* p, int k, const Cell& q) {
    return node(p, k, q.i, q.j, kValid) == 1.0 && node(p, k, q.i + 1, q.j, kValid) == 1.0 &&
           node(p, k, q.i, q.j + 1, kValid) == 1.0 && node(p, k, q.i + 1, q.j + 1, kValid) == 1.0;
  }
  static double value(const double* p, int k, const Cell& q, int c) {
    const double a = node(p, k, q.i, q.j, c), b = node(p, k, q.i + 1, q.j, c);
    const double e = node(p, k, q.i, q.j + 1, c), f = node(p, k, q.i + 1, q.j + 1, c);
    return (1.0 - q.t) * ((1.0 - q.s) * a + q.s * b) + q.t * ((1.0 - q.s) * e + q.s * f);
  }

  /// One wheel's forces at one state, per row (vertical, lateral, roll, yaw),
  /// and the contact angle of its branch carrying the largest normal force
  /// (NaN where none penetrates; the derailment quotients, wheel_side).
  struct Wheel {
    double f[4];
    double angle;
  };
  /// The lateral and yaw rows with the axle's rails and curve, as the profile
  /// law reads them (track_relative.hpp).
  static LawInput<2> lateral_rows(const LawInput<4>& in) {
    LawInput<2> lat{};
    lat.x[0] = in.x[1], lat.x[1] = in.x[3], lat.v[0] = in.v[1], lat.v[1] = in.v[3];
    for (int k = 0; k < 2; ++k) lat.rail_y[k] = in.rail_y[k], lat.rail_yd[k] = in.rail_yd[k];
    for (int k = 0; k < 4; ++k) lat.curve[k] = in.curve[k];
    return lat;
  }
  static Wheel wheel(const double* p, int mode, const LawInput<4>& in) {
    const double V = p[kSpeed], side = p[kSide], r0 = p[kR0];
    const bool left = side > 0.0;
    const LawInput<2> lat = lateral_rows(in);
    TrackRelative rel = track_relative(lat, V);
    const TrackCurve on = on_track_curve(rel, p + kCurve, lat);
    const double turn = on.on ? rel.psid / V + on.k : rel.psid / V;
    const double roll = -in.x[2], roll_rate = -in.v[2];
    const double h = p[kH0] - in.x[0];  // the axle centre above this wheel's rail crown
    // This wheel against its own rail, in the left wheel's coordinates (the mirror).
    const Cell q = cell(p, side * (rel.y - side * rel.half_g), side * roll);
    // The track in series (track_in_series.hpp): the support's compliances (0: rigid) and the wheel's
    // velocity against its own rail (the gauge's rate moves each rail by -+ half of it).
    const double a_y = p[kTrackLateralK] > 0.0 ? 1.0 / p[kTrackLateralK] : 0.0;
    const double a_z = p[kTrackK] > 0.0 ? 1.0 / p[kTrackK] : 0.0;
    const double yw_rate = rel.yd - side * 0.5 * (lat.rail_yd[1] - lat.rail_yd[0]);
    const RailGive give = rail_give(p, q, h, a_y, a_z);
    Wheel w{{0.0, 0.0, 0.0, 0.0}, NAN};
    double largest = 0.0;
    for (int k = 0; k < kBranches; ++k) {
      if (!valid(p, k, q)) continue;
      const double dv = -(value(p, k, q, kGap) + h);
      if (!(dv > 0.0)) continue;
      const double theta = value(p, k, q, kAngle), arm = value(p, k, q, kArm), lever = value(p, k, q, kHeight) - h;
      const double vz = -in.v[0] + roll_rate * side * arm;  // the contact point's vertical velocity on its rail
      const HertzPointForce n = normal_force(p, dv, theta, value(p, k, q, kApproach), left, side * arm, lever,
                                             a_y, a_z, give, k, yw_rate - lever * roll_rate, vz);
      if (!(n.normal > 0.0)) continue;  // the support's damper holds the rail back: the wheel leaves it
      const double c = std::cbrt(n.normal), c2 = c * c;
      const double xi = -value(p, k, q, kRadius) - side * arm * turn;
      // The lateral creepage in the contact's plane (contact_plane.hpp), from the contact point's
      // lateral and vertical velocity.
      const ContactTangent tangent = contact_tangent(theta, side);
      const double eta = contact_lateral_creepage(tangent, rel.yd - lever * roll_rate, vz, V, rel.psi);
      const double spin = turn - side * std::sin(theta) / r0;
      const WheelRailProfile::WheelCreep t = WheelRailProfile::wheel_creep(
          mode, false, value(p, k, q, kSemiA) * c, value(p, k, q, kSemiB) * c, value(p, k, q, kK11) * c2,
          value(p, k, q, kK22) * c2, value(p, k, q, kK23) * n.normal, xi, eta, spin, p[0] * n.normal);
      const TrackComponents g = contact_tangent_force(tangent, t.fy);  // F_t along t in the track frame
      w.f[0] += n.fz + g.fz;
      w.f[1] += n.fy + g.fy;
      w.f[2] += n.mx + side * arm * g.fz - lever * g.fy;
      w.f[3] += -side * arm * t.fx + t.mz;
      if (n.normal > largest) largest = n.normal, w.angle = theta;
    }
    return w;
  }
  /// One rail per wheel (track_in_series.hpp shared_rail_give): on a
  /// vertical support the wheel's rail gives way by u under all its
  /// penetrating branches together, and each branch carries its elastic
  /// force N_k at (dv_k - u) cos(theta_k) (its own lateral give in series);
  /// `share` is its part of the rail's vertical load, N_k cos(theta_k) / (u
  /// K_z), which it takes of the support's one damper. Without a vertical
  /// support u = 0 and each branch is on its own (lateral) support, share 1.
  struct RailGive {
    double u;
    double elastic[kBranches];  // N_k without the damper [N]
    double share[kBranches];
  };
  static RailGive rail_give(const double* p, const Cell& q, double h, double a_y, double a_z) {
    RailGive g{0.0, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};
    if (a_y == 0.0 && a_z == 0.0) return g;  // a rigid track: Hertz alone (normal_force)
    double dv[kBranches], cs[kBranches], c[kBranches], lam[kBranches];
    int at[kBranches], n = 0;
    for (int k = 0; k < kBranches; ++k) {
      if (!valid(p, k, q)) continue;
      const double d = -(value(p, k, q, kGap) + h);
      if (!(d > 0.0)) continue;
      const double theta = value(p, k, q, kAngle), s = std::sin(theta);
      dv[n] = d, cs[n] = std::cos(theta), c[n] = value(p, k, q, kApproach), lam[n] = s * s * a_y, at[n++] = k;
    }
    g.u = shared_rail_give(n, dv, cs, c, lam, a_z);
    double vertical = 0.0;
    for (int j = 0; j < n; ++j) {
      const double dn = (dv[j] - g.u) * cs[j];
      const double N = dn > 0.0 ? series_normal_force(dn, c[j], lam[j]) : 0.0;
      g.elastic[at[j]] = N;
      vertical += N * cs[j];
    }
    if (a_z > 0.0)
      for (int j = 0; j < n; ++j) g.share[at[j]] = vertical > 0.0 ? g.elastic[at[j]] * cs[j] / vertical : 0.0;
    return g;
  }
  /// A branch's normal force and its resultant: Hertz alone on a rigid track
  /// (hertz_point_force, the bits of the law without a track), else its
  /// elastic force on the wheel's rail (rail_give) plus its share of the
  /// support's normal damping at the point's approach rate
  /// (track_in_series.hpp), at the point's velocity (vy, vz) against its
  /// rail; not below 0 (a contact does not pull).
  static HertzPointForce normal_force(const double* p, double dv, double theta, double approach, bool left,
                                      double arm, double lever, double a_y, double a_z, const RailGive& give, int k,
                                      double vy, double vz) {
    if (a_y == 0.0 && a_z == 0.0) return hertz_point_force(dv, theta, approach, left, arm, lever);
    const NormalSupport t = normal_support(theta, a_y, a_z, p[kTrackLateralC], p[kTrackC]);
    const double dn = dv * std::cos(theta);
    double N = give.elastic[k];
    if (t.damping > 0.0) N += give.share[k] * t.damping * normal_approach_rate(left ? 1.0 : -1.0, theta, vy, vz);
    return point_force_resultant(dn, N > 0.0 ? N : 0.0, theta, left, arm, lever);
  }
  static LawOutput<4> evaluate(const double* p, int mode, const LawInput<4>& in) {
    const Wheel w = wheel(p, mode, in);
    return {{w.f[0], w.f[1], w.f[2], w.f[3]}};
  }
  /// The steepest stiffness and damping of each row (stable step), at the
  /// largest wheel load stated (largest_wheel_load, N_max): the Hertz normal
  /// stiffness dN/d(dn) = 1.5 N^(1/3) / c at the table's least approach c,
  /// vertically and laterally (a normal may point either way), times the
  /// largest arm squared in roll; the creep damping of the lateral creep force
  /// along the contact's tangent (contact_plane.hpp), f22 t t^T / V: f22 / V
  /// laterally (cos^2 theta <= 1), f22 sin^2(theta) / V vertically, f22 (|b|
  /// sin theta + l cos theta)^2 / V in roll (l the contact's depth below the
  /// axle, b its arm), and f11 b^2 / V in yaw at N_max (no yaw stiffness:
  /// creep only). With a track in series the
  /// normal stiffness is the series one, kn / (1 + kn lambda), and the
  /// support's normal damping C_n adds to the vertical and lateral rows (times
  /// the arm squared in roll), lambda and C_n at the node's contact angle.
  static LawTangent tangent(const double* p, int, int row) {
    const double V = p[kSpeed], n = p[10], c = std::cbrt(n);
    const double a_y = p[kTrackLateralK] > 0.0 ? 1.0 / p[kTrackLateralK] : 0.0;
    const double a_z = p[kTrackK] > 0.0 ? 1.0 / p[kTrackK] : 0.0;
    double k = 0.0, d = 0.0;
    for (int b = 0; b < kBranches; ++b)
      for (int i = 0; i < kNy; ++i)
        for (int j = 0; j < kNr; ++j) {
          if (node(p, b, i, j, kValid) != 1.0) continue;
          const NormalSupport t = normal_support(node(p, b, i, j, kAngle), a_y, a_z, p[kTrackLateralC], p[kTrackC]);
          const double hertz = 1.5 * c / node(p, b, i, j, kApproach), arm = node(p, b, i, j, kArm);
          const double kn = hertz / (1.0 + hertz * t.compliance);
          const double lever = std::fabs(node(p, b, i, j, kHeight)) + std::fabs(p[kH0]);
          const double sn = std::fabs(std::sin(node(p, b, i, j, kAngle))), cs = std::fabs(std::cos(node(p, b, i, j, kAngle)));
          const double creep = node(p, b, i, j, kK22) * c * c / V, roll_arm = std::fabs(arm) * sn + lever * cs;
          if (row == 0 || row == 1) k = std::fmax(k, kn);
          if (row == 2) k = std::fmax(k, kn * (arm * arm + lever * lever));
          if (row == 0) d = std::fmax(d, creep * sn * sn + t.damping);
          if (row == 1) d = std::fmax(d, creep + t.damping);
          if (row == 2) d = std::fmax(d, creep * roll_arm * roll_arm + t.damping * (arm * arm + lever * lever));
          if (row == 3) d = std::fmax(d, node(p, b, i, j, kK11) * c * c * arm * arm / V);
        }
    return {k, d};
  }
  static const char* linearisation_note(const LinearisationChoice&) {
    return "wheel_rail_elastic: each wheel's Hertz contacts about their rest penetration (their stiffness "
           "1.5 N^(1/3)/c) and Kalker's creep at each contact's load, saturated if chosen; the table is bilinear "
           "between nodes 0.25 mm and 0.5 mrad apart at the default widths, so the linearisation is a cell's slope; "
           "the creep damping falls as 1/V; with a track in series (track_stiffness, track_lateral_stiffness) "
           "the normal stiffness is the series one and the support's damping C_n acts along each normal";
  }
#ifndef RAILCAR_GENERATED_KERNEL
  static int mode(const std::map<std::string, std::string>& w) { return WheelRailProfile::saturation_mode(w); }
  /// Whether the wheel stands past the table on its flange's side at one
  /// state: its place against its own rail, in the left wheel's coordinates
  /// (as wheel() reads the table), beyond +table_half_width, where the table's
  /// geometry is held at its end values (a flange climbed past what the table
  /// covers). The placement of wheel() without its forces (the
  /// wheel_beyond_table hook, asked at every step of a run).
  static bool wheel_beyond_table(const double* p, int, const LawInput<4>& in) {
    const double side = p[kSide];
    const LawInput<2> lat = lateral_rows(in);
    TrackRelative rel = track_relative(lat, p[kSpeed]);
    on_track_curve(rel, p + kCurve, lat);
    return side * (rel.y - side * rel.half_g) > p[kYMax];
  }
  /// The wheel at one state for the derailment quotients (connector_law.hpp
  /// WheelSideForces): L = its lateral row (the normal forces' lateral parts and
  /// the creep forces' lateral parts, as the law applies them), V = its
  /// vertical row (with the creep forces' vertical parts, contact_plane.hpp), the contact angle of its most loaded branch, the wheel
  /// profile's flange angle and mu.
  static WheelSideForces wheel_side(const double* p, int mode, const LawInput<4>& in) {
    const Wheel w = wheel(p, mode, in);
    return {w.f[1], w.f[0], w.angle, std::atan(p[kFlangeTan]), p[0], wheel_beyond_table(p, mode, in)};
  }
  /// Fills r0, h0, the ranges and the table from the profile files and the
  /// keys (p[0..10] set). Returns "" or what is wrong with the input.
  static std::string tabulate(double* p, const ParameterValues& values);
  static const ComponentSchema& schema();
#endif
};

}  // namespace railcar
