// Profile files: the shipped ones parse and give a contact table; bad ones are
// refused with FILE:LINE:COL (docs/lateral.md, "Profile files").
#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <string>

#include "core/contact/contact_geometry.hpp"
#include "core/contact/equivalent_conicity.hpp"
#include "core/contact/profile.hpp"
#include "core/contact/profile_curve.hpp"

namespace railcar::contact {
namespace {

std::string refusal(const std::string& text) {
  try {
    parse_profile(text, "p.csv");
  } catch (const BadProfile& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ProfileFile, BadFilesAreRefusedWithLineAndColumn) {
  EXPECT_EQ(refusal("s_mm,z_mm\n0,0\n"), "p.csv:1:1: error: no '# kind: wheel' or '# kind: rail' line before the header");
  EXPECT_EQ(refusal("# kind: axle\n"), "p.csv:1:1: error: '# kind:' must be 'wheel' or 'rail', not 'axle'");
  EXPECT_EQ(refusal("# kind: rail\ns_mm,z_mm\n0,0\n1,x\n"),
            "p.csv:4:3: error: z_mm: expected a number in millimetres, got 'x'");
  EXPECT_EQ(refusal("# kind: rail\ns_mm,z_mm\n0,0\n 0,1\n"),
            "p.csv:4:2: error: s_mm must increase strictly from row to row (0 after 0)");
  EXPECT_EQ(refusal("# kind: rail\ns_mm,z_mm\n0,0,1\n"), "p.csv:3:4: error: expected two columns s_mm,z_mm, found more");
  EXPECT_EQ(refusal("# kind: wheel\ns_mm,z_mm\n0,0\n1,0\n"),
            "p.csv:4:1: error: a wheel profile needs at least 4 points, this has 2");
  EXPECT_EQ(refusal("# kind: rail\nx,y\n"), "p.csv:2:1: error: expected the header 's_mm,z_mm', got 'x,y'");
  EXPECT_EQ(refusal("# kind: rail\ns_mm,z_mm\n0,nan\n"),
            "p.csv:3:3: error: z_mm: expected a number in millimetres, got 'nan'");
  EXPECT_EQ(refusal("# kind: rail\ns_mm,z_mm\n900,0\n"), "p.csv:3:1: error: s_mm 900 mm is beyond +-500 mm");
  EXPECT_EQ(refusal("# kind: rail\ns_mm,z_mm\n0,0\n"), "accepted");  // a knife edge
  try {
    read_profile("/nonexistent/p.csv");
    FAIL();
  } catch (const BadProfile& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/p.csv:1:1: error: cannot read the profile: no such file");
  }
}

TEST(ProfileFile, ShippedProfilesGiveAContactTable) {
  const std::string dir = RAILCAR_PROFILES_DIR;
  const Profile rail = read_profile(dir + "/136re_rail.csv");
  for (const char* w : {"aar_1b_wheel.csv", "aar_1_20_wheel.csv", "hollow_worn_wheel.csv"}) {
    const Profile wheel = read_profile(dir + "/" + w);
    EXPECT_EQ(wheel.kind, ProfileKind::wheel);
    const ContactSetup setup = placement_from_gauge(wheel, rail, 1.4351, 1.3462, 0.0159, 0.4572, std::atan(1.0 / 40));
    const ContactTable t = tabulate_contact(wheel, rail, setup, {0.005, 5e-4});
    EXPECT_GT(t.y_max(), 0.004) << w;
    // Coned treads: dr grows with y, and the centred radius difference is nil.
    EXPECT_NEAR(t.at(0.0).radius_difference(), 0.0, 1e-12) << w;
    EXPECT_GT(t.at(0.003).radius_difference(), 0.0) << w;
    EXPECT_GT(equivalent_conicity(t, 0.003), 0.0) << w;
  }
}

// The constructions are written to 1e-10 mm (scripts/make_profiles.py): the
// spline through the 136 RE file reads its 10 in crown's curvature, 1/0.254 =
// 3.937 1/m, at the centred contact. Written to 1e-4 mm (0.1 um) at 0.25 mm
// spacing, its second differences came in steps of 1.6 1/m and the spline read
// 5.16 1/m there (docs/lateral.md). Along the crown (+-20 mm: clear of the
// corner arcs, where the spline rings over a few knots) it reads 3.937 too.
TEST(ProfileFile, TheRailFileCarriesItsCrownsCurvature) {
  const std::string dir = RAILCAR_PROFILES_DIR;
  const Profile rail = read_profile(dir + "/136re_rail.csv"), wheel = read_profile(dir + "/aar_1b_wheel.csv");
  const ContactSetup setup = placement_from_gauge(wheel, rail, 1.4351, 1.3462, 0.0159, 0.4572, std::atan(1.0 / 40));
  const ContactTable t = tabulate_contact(wheel, rail, setup, {0.002, 1e-3});
  const double crown = 1.0 / (10 * 0.0254);
  EXPECT_NEAR(t.at(0.0).left.contact.rail_curvature / crown, 1.0, 1e-6);
  EXPECT_NEAR(t.at(0.0).left.contact.wheel_curvature, 0.0, 1e-3);  // the 1:20 tread is straight
  const ProfileCurve r(rail);
  for (double s = -0.020; s <= 0.020; s += 0.001) EXPECT_NEAR(-r.curvature(s) / crown, 1.0, 1e-5) << s;
}

// The contact table's roll iteration with the bracketed search (one full scan
// of the rail per row, then refinements near its minima, checked by a full
// scan at the roll found) against the full scan at every trial roll, at the
// profile law's resolution (+-12 mm, 121 rows): the same rows, every contact
// the same to 1e-12 m and rad (the roll's own tolerance is 1e-14 m on the
// two wheels' distances).
TEST(ContactSearch, BracketedIsTheFullSearchToTheRollsTolerance) {
  const std::string dir = RAILCAR_PROFILES_DIR;
  const Profile rail = read_profile(dir + "/136re_rail.csv");
  for (const char* w : {"aar_1b_wheel.csv", "hollow_worn_wheel.csv"}) {
    const Profile wheel = read_profile(dir + "/" + w);
    const ContactSetup setup = placement_from_gauge(wheel, rail, 1.4351, 1.3462, 0.0159, 0.4572, std::atan(1.0 / 40));
    const std::clock_t t0 = std::clock();  // CPU time: the machine is shared
    const ContactTable fast = tabulate_contact(wheel, rail, setup, {0.012, 2e-4, ContactSearch::bracketed});
    const std::clock_t t1 = std::clock();
    const ContactTable full = tabulate_contact(wheel, rail, setup, {0.012, 2e-4, ContactSearch::full});
    const std::clock_t t2 = std::clock();
    // The cost, for docs/lateral.md (not a pass condition: the machine's load varies).
    RecordProperty(std::string(w) + "_bracketed_over_full",
                   std::to_string(static_cast<double>(t1 - t0) / static_cast<double>(t2 - t1)) + " (" +
                       std::to_string(static_cast<double>(t1 - t0) / CLOCKS_PER_SEC) + " s CPU)");
    ASSERT_EQ(fast.rows().size(), full.rows().size()) << w;
    for (size_t k = 0; k < full.rows().size(); ++k) {
      const ContactState &a = fast.rows()[k], &b = full.rows()[k];
      EXPECT_NEAR(a.roll, b.roll, 1e-12) << w << " row " << k;
      EXPECT_NEAR(a.rise, b.rise, 1e-12) << w << " row " << k;
      for (const auto& [p, q] : {std::pair{&a.left, &b.left}, std::pair{&a.right, &b.right}}) {
        EXPECT_NEAR(p->contact.lateral, q->contact.lateral, 1e-12) << w << " row " << k;
        EXPECT_NEAR(p->contact.rolling_radius, q->contact.rolling_radius, 1e-12) << w << " row " << k;
        EXPECT_NEAR(p->contact.contact_angle, q->contact.contact_angle, 1e-12) << w << " row " << k;
        EXPECT_NEAR(p->contact.rail_curvature, q->contact.rail_curvature, 1e-9) << w << " row " << k;
        EXPECT_NEAR(p->contact.wheel_curvature, q->contact.wheel_curvature, 1e-9) << w << " row " << k;
        EXPECT_EQ(p->has_second, q->has_second) << w << " row " << k;
        if (p->has_second && q->has_second) {
          EXPECT_NEAR(p->second.gap, q->second.gap, 1e-12) << w << " row " << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace railcar::contact
