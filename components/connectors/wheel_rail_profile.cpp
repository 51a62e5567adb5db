// The profile contact law's tables (docs/lateral.md, "The profile contact
// law"): the contact functions of its wheel and rail profiles against y from
// core/contact, with Hertz's ellipse and Kalker's coefficients at each row,
// computed once per distinct input in a process (a sweep's Models share them).
#include "components/connectors/wheel_rail_profile.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "components/connectors/profile_law_schema.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "core/contact/profile.hpp"
#include "core/contact/profile_table_cache.hpp"

namespace railcar {

namespace {


/// One wheel's columns of a row: its contact, normal force and creep coefficients.
struct WheelColumns {
  double radius, arm, tan_delta, normal, spin, f11, f22, f23, a, b;
};

WheelColumns wheel_columns(const contact::ContactPoint& c, double wheelset_y, bool left, const double* p,
                           double r0) {
  const double young = p[1], nu = p[2], W = p[3], crown = p[9];
  WheelColumns w{};
  w.radius = (c.rolling_radius - r0) / r0;
  w.arm = left ? c.lateral - wheelset_y : wheelset_y - c.lateral;
  w.tan_delta = std::tan(c.contact_angle);
  w.normal = 0.5 * W / std::cos(c.contact_angle);
  w.spin = (left ? -1.0 : 1.0) * std::sin(c.contact_angle) / r0;
  contact::ContactPoint hc = c;
  if (std::isinf(hc.rail_curvature)) hc.rail_curvature = 1.0 / crown;  // a knife edge: the stated crown
  const contact::RelativeCurvatures k = contact::relative_curvatures(hc);
  const contact::ContactEllipse e = contact::hertz_ellipse(k.A, k.B, w.normal, young, nu);
  const double G = young / (2.0 * (1.0 + nu));
  const contact::CreepCoefficients f =
      contact::creep_coefficients(G, e.a, e.b, contact::kalker_coefficients(e.a / e.b, nu));
  w.f11 = f.f11;
  w.f22 = f.f22;
  w.f23 = f.f23;
  w.a = e.a;
  w.b = e.b;
  return w;
}

/// The half width, step and table of a profile pair and the keys.
std::vector<double> compute_table(const std::string& wheel_file, const std::string& rail_file, const double* p) {
  using namespace contact;
  const Profile wheel = read_profile(wheel_file);
  const Profile rail = read_profile(rail_file);
  if (wheel.kind != ProfileKind::wheel) throw std::invalid_argument("wheel_profile '" + wheel_file + "' is a rail profile (# kind: rail)");
  if (rail.kind != ProfileKind::rail) throw std::invalid_argument("rail_profile '" + rail_file + "' is a wheel profile (# kind: wheel)");
  const double half = p[8];
  const ContactSetup setup = placement_for_law(wheel, rail, p[4], p[5], p[6], p[7]);
  constexpr int n = WheelRailProfile::kRows;
  const ContactTable table = tabulate_contact(wheel, rail, setup, {half, 2.0 * half / (n - 1)});
  // A table cut short by flange climb: resampled over its own (centred) range.
  const double y_end = table.y_max();
  if (!(y_end > 0.0)) throw std::domain_error("no contact found off the centre (the profiles touch only at y = 0)");
  const double step = 2.0 * y_end / (n - 1);
  const double r0 = table.at(0.0).left.contact.rolling_radius;
  std::vector<double> out = {y_end, step};
  out.reserve(2 + n * WheelRailProfile::kColumns);
  for (int k = 0; k < n; ++k) {
    const double y = k == n - 1 ? y_end : -y_end + k * step;
    const ContactState s = table.at(y);
    const WheelColumns l = wheel_columns(s.left.contact, y, true, p, r0);
    const WheelColumns r = wheel_columns(s.right.contact, y, false, p, r0);
    const double row[WheelRailProfile::kColumns] = {
        l.radius, r.radius, l.arm, r.arm, 0.5 * p[3] * (r.tan_delta - l.tan_delta), l.normal, r.normal,
        l.spin, r.spin, l.f11, l.f22, l.f23, r.f11, r.f22, r.f23, -0.5 * p[3] * l.tan_delta,
        0.5 * p[3] * r.tan_delta, l.a, l.b, r.a, r.b};
    out.insert(out.end(), row, row + WheelRailProfile::kColumns);
  }
  out.push_back(std::tan(flange_angle(wheel)));  // kFlangeTan: the derailment quotients' Nadal limit
  return out;
}

}  // namespace

std::string WheelRailProfile::tabulate(double* p, const ParameterValues& values) {
  static ProfileTableCache cache;
  const std::string& wheel = values.word("wheel_profile");
  const std::string& rail = values.word("rail_profile");
  return cache.fill(wheel, rail, std::vector<double>(p, p + kSpeed), [&] { return compute_table(wheel, rail, p); },
                    p + kHalfWidth);
}

const ComponentSchema& WheelRailProfile::schema() {
  using namespace bounds;
  static const ComponentSchema s = [] {
    ComponentSchema c{
        "wheel_rail_profile",
        ComponentKind::connector,
        "Wheel/rail contact of a wheelset from a wheel and a rail profile file (docs/lateral.md, \"The profile "
        "contact law\"): the contact functions against the lateral displacement (rolling radii, contact angles "
        "with the roll, contact positions, curvatures, the flange's jump) tabulated when the car is assembled, "
        "121 rows over +-table_half_width; Kalker's linear creep (f11, f22, f23 from C11, C22, C23 and the Hertz "
        "ellipse at each wheel's normal load) with longitudinal, lateral and spin creepages (the contact angle's "
        "part of spin included), the normal forces' lateral push (gravitational stiffness, flange contact) and "
        "saturation of each wheel's forces: Shen-Hedrick-Elkins (the default), none, or Kalker's FASTSIM on the "
        "wheel's Hertz ellipse (\"fastsim\", spin saturated with the rest). Each wheel's normal force: "
        "normal_load = \"axle_load\" (the default) takes it quasi-static, (axle_load/2)/cos(delta); "
        "\"wheel_loads\" takes it from the wheel's vertical load Q of its wheel_rail_contact (the wheelset's "
        "contact on that rail), N = Q/cos(delta), with the push Q tan(delta), f11, f22 ~ N^(2/3), f23 ~ N and the "
        "ellipse's semi-axes ~ N^(1/3) from the table's Hertz and Kalker values at axle_load/2, and no force on a "
        "lifted wheel (docs/lateral.md \"The wheels' own loads\"); \"moment_balance\" takes Q from the roll-moment "
        "balance of a roll-free wheelset under axle_load at its centre, Q_L (b_L - h_L tan delta_L) = Q_R (b_R - h_R "
        "tan delta_R), Q_L + Q_R = axle_load (b the table's arms, h the rolling radii), scaled as \"wheel_loads\": "
        "the load moved to the wheel the wheelset moves towards that the energy of the axle centre's rise (W dz/dy) "
        "has and the equal loads leave out (opt-in; docs/lateral.md \"Gravitational stiffness\"). Rows lateral, yaw "
        "at the wheelset "
        "centre; a = the wheelset (a body with lateral and yaw freedoms), b = \"ground\".",
        profile_law_parameters(
            "mu, the adhesion limit mu N per wheel (saturation)",
            {required("axle_load", "N", kMinPositive, kMaxForce,
                      "W, the static vertical load of the axle on the rails, W/2 per wheel (normal forces, ellipses)")},
            {with_default("table_half_width", "m", 0.012, 1e-4, 0.05,
                          "the lateral range +-y of the contact table (cut short where a flange climbs)")},
            {}),
        ConnectorAxes::vertical_and_lateral,
        {{"saturation", {"shen_hedrick_elkins", "none", "fastsim"}},
         {"normal_load", {"axle_load", "wheel_loads", "moment_balance"}}}};
    c.texts = profile_law_texts();
    return c;
  }();
  return s;
}

}  // namespace railcar
