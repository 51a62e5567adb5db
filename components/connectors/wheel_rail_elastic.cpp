// The elastic wheel law's table (docs/lateral.md, "The elastic wheel law"):
// core/contact's per-wheel WheelGapTable of its profile pair at the law's
// resolution, each branch's node values with Hertz's approach, ellipse and
// Kalker's coefficients at 1 N, computed once per distinct input in a process.
#include "components/connectors/wheel_rail_elastic.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "components/connectors/profile_law_schema.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "core/contact/profile.hpp"
#include "core/contact/profile_table_cache.hpp"
#include "core/contact/profile_curve.hpp"

namespace railcar {

namespace {

using Law = WheelRailElastic;

/// From kR0 on: r0, h0, y_max, y_step, roll_max, roll_step, the table, then tan of the flange angle.
std::vector<double> compute_table(const std::string& wheel_file, const std::string& rail_file, const double* p) {
  using namespace contact;
  const Profile wheel = read_profile(wheel_file);
  const Profile rail = read_profile(rail_file);
  if (wheel.kind != ProfileKind::wheel) throw std::invalid_argument("wheel_profile '" + wheel_file + "' is a rail profile (# kind: rail)");
  if (rail.kind != ProfileKind::rail) throw std::invalid_argument("rail_profile '" + rail_file + "' is a wheel profile (# kind: wheel)");
  const double young = p[1], nu = p[2], crown = p[9];
  const ContactSetup setup = placement_for_law(wheel, rail, p[3], p[4], p[5], p[6]);
  WheelGapTableSpec spec;
  spec.y_max = p[7];
  spec.y_step = 2.0 * p[7] / (Law::kNy - 1);
  spec.roll_max = p[8];
  spec.roll_step = 2.0 * p[8] / (Law::kNr - 1);
  const WheelGapTable table(ProfileCurve(wheel), ProfileCurve(rail), setup, spec);
  if (table.y_nodes() != Law::kNy || table.roll_nodes() != Law::kNr)
    throw std::logic_error("the per-wheel table has " + std::to_string(table.y_nodes()) + " x " +
                           std::to_string(table.roll_nodes()) + " nodes, the law reads " + std::to_string(Law::kNy) +
                           " x " + std::to_string(Law::kNr));
  const int ic = (Law::kNy - 1) / 2, jc = (Law::kNr - 1) / 2;
  if (!table.branch_valid(ContactBranch::tread, ic, jc)) throw std::domain_error("no tread contact at the centre");
  const ContactPoint& centre = table.branch_node(ContactBranch::tread, ic, jc);
  const double r0 = centre.rolling_radius, h0 = -centre.gap;
  const double G = young / (2.0 * (1.0 + nu));
  std::vector<double> out = {r0, h0, spec.y_max, spec.y_step, spec.roll_max, spec.roll_step};
  out.resize(static_cast<size_t>(Law::kTable - Law::kR0) + static_cast<size_t>(Law::kNy) * Law::kNr * Law::kBranches * Law::kColumns, 0.0);
  const ContactBranch branches[Law::kBranches] = {ContactBranch::flange, ContactBranch::tread, ContactBranch::field};
  for (int k = 0; k < Law::kBranches; ++k) {
    if (!table.has_branch(branches[k])) continue;
    for (int i = 0; i < Law::kNy; ++i)
      for (int j = 0; j < Law::kNr; ++j) {
        if (!table.valid(i, j) || !table.branch_valid(branches[k], i, j)) continue;
        const ContactPoint& c = table.branch_node(branches[k], i, j);
        ContactPoint hc = c;
        if (std::isinf(hc.rail_curvature)) hc.rail_curvature = 1.0 / crown;  // a knife edge: the stated crown
        const RelativeCurvatures rc = relative_curvatures(hc);
        if (!(rc.A > 0.0 && rc.B > 0.0)) continue;  // conformal: no Hertz ellipse, no contact on this branch here
        const ContactEllipse e = hertz_ellipse(rc.A, rc.B, 1.0, young, nu);
        const CreepCoefficients f = creep_coefficients(G, e.a, e.b, kalker_coefficients(e.a / e.b, nu));
        const double y = -spec.y_max + i * spec.y_step;
        double* n = out.data() + (Law::kTable - Law::kR0) + ((k * Law::kNy + i) * Law::kNr + j) * Law::kColumns;
        n[Law::kValid] = 1.0;
        n[Law::kGap] = c.gap;
        n[Law::kAngle] = c.contact_angle;
        n[Law::kArm] = c.lateral - y;
        n[Law::kHeight] = c.height;
        n[Law::kRadius] = (c.rolling_radius - r0) / r0;
        n[Law::kApproach] = e.approach;
        n[Law::kSemiA] = e.a;
        n[Law::kSemiB] = e.b;
        n[Law::kK11] = f.f11;
        n[Law::kK22] = f.f22;
        n[Law::kK23] = f.f23;
      }
  }
  out.push_back(std::tan(flange_angle(wheel)));  // kFlangeTan: the derailment quotients' Nadal limit
  return out;
}

}  // namespace

std::string WheelRailElastic::tabulate(double* p, const ParameterValues& values) {
  // A damper under a rigid rail would not move (track_in_series.hpp): refused, not ignored.
  if (p[kTrackC] > 0.0 && !(p[kTrackK] > 0.0))
    return "track_damping needs track_stiffness (a rigid track's damper does not move)";
  if (p[kTrackLateralC] > 0.0 && !(p[kTrackLateralK] > 0.0))
    return "track_lateral_damping needs track_lateral_stiffness (a rigid track's damper does not move)";
  static ProfileTableCache cache;
  const std::string& wheel = values.word("wheel_profile");
  const std::string& rail = values.word("rail_profile");
  // every key the table depends on (not largest_wheel_load)
  return cache.fill(wheel, rail, std::vector<double>(p, p + 10), [&] { return compute_table(wheel, rail, p); },
                    p + kR0);
}

const ComponentSchema& WheelRailElastic::schema() {
  using namespace bounds;
  static const ComponentSchema s = [] {
    ComponentSchema c{
        "wheel_rail_elastic",
        ComponentKind::connector,
        "Elastic wheel/rail contact of one wheel from a wheel and a rail profile file (docs/lateral.md, \"The "
        "elastic wheel law\"): the wheelset's height, roll, lateral displacement and yaw are free, and every "
        "contact branch of the wheel (tread, flange, field side) that penetrates its rail carries a Hertz normal "
        "force (dn/c)^(3/2) along its own normal and Kalker's creep forces at its own ellipse and load, saturated "
        "as chosen (Shen-Hedrick-Elkins, none or FASTSIM, as wheel_rail_profile). The wheel's geometry is "
        "tabulated when the car is assembled, 97 x 33 nodes over +-table_half_width and +-roll_half_width, "
        "bilinear between them. Rows vertical (against `rail`), lateral, roll and yaw at the wheelset centre; "
        "a = the wheelset (vertical, lateral, roll and yaw freedoms). It carries its wheel whole: no other "
        "wheel/rail law on the same wheel (opt-in; replaces wheel_rail_contact and wheel_rail_profile there). "
        "The rail may stand on a support in series with the contact (track_stiffness, track_damping and their "
        "lateral pair; docs/lateral.md, \"The track in series\"): 0, a rigid track, by default.",
        profile_law_parameters(
            "mu, the adhesion limit mu N per contact (saturation)", {},
            {with_default("table_half_width", "m", 0.012, 1e-3, 0.03,
                          "the table's lateral range +-y (end values beyond it)"),
             with_default("roll_half_width", "rad", 0.008, 1e-3, 0.015,
                          "the table's roll range +-phi (end values beyond it)")},
            {with_default("largest_wheel_load", "N", 5e5, kMinPositive, kMaxForce,
                          "the largest normal force a contact is expected to carry: the stable-step estimate takes "
                          "the Hertz stiffness there (a step stable at a smaller load may not be at a larger one)"),
             with_default("track_stiffness", "N/m", 0.0, 0.0, kMaxStiffness,
                          "the rail's vertical support stiffness per wheel, in series with the contact (listing "
                          "KRAIL; 0: a rigid track, Hertz alone)"),
             with_default("track_damping", "N s/m", 0.0, 0.0, kMaxDamping,
                          "the rail's vertical support damping per wheel, along each contact's normal (listing "
                          "CRAIL; needs track_stiffness)"),
             with_default("track_lateral_stiffness", "N/m", 0.0, 0.0, kMaxStiffness,
                          "the rail's lateral support stiffness per wheel, in series with the contact (0: rigid)"),
             with_default("track_lateral_damping", "N s/m", 0.0, 0.0, kMaxDamping,
                          "the rail's lateral support damping per wheel (needs track_lateral_stiffness)")}),
        ConnectorAxes::vertical_to_rail,
        {{"saturation", {"shen_hedrick_elkins", "none", "fastsim"}}}};
    c.texts = profile_law_texts();
    return c;
  }();
  return s;
}

}  // namespace railcar
