// The 3-D hopper cars (assemblies/hopper_3d*.toml, docs/lateral.md "The
// three-piece truck in 3-D"): each assembles with 51 DOFs, all independent,
// has a rest whose axle loads are the creep law's axle_load (the hand value
// in the file), and runs 1 s from rest on tangent track; its creep
// coefficients follow the load; the locked linear scan's critical speeds.
#include <gtest/gtest.h>

#include <cmath>

#include "components/connectors/connector_list.hpp"
#include "components/connectors/wheel_rail_profile.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/assembler/assembler.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "core/analysis/stability.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

#include <algorithm>
#include <cmath>

namespace railcar {
namespace {

class Hopper3d : public ::testing::TestWithParam<const char*> {};

TEST_P(Hopper3d, AssemblesRestsOnItsAxleLoadsAndRunsOneSecond) {
  LoadResult lr = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / GetParam());
  ASSERT_TRUE(lr.ok()) << lr.diagnostics.text();
  const AssemblySpec spec = lr.spec;
  const Model m = test::assembled(std::move(lr));
  EXPECT_EQ(m.nq, 51);
  EXPECT_EQ(m.ni, 51);
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  // Each axle's two wheels carry the creep law's axle_load (the file's hand value, to its 0.01 N).
  const ConnectorBatch& creep = m.batch(ConnectorType::wheel_rail_profile);
  ASSERT_EQ(creep.count, 4);
  const double W = creep.param(0, "axle_load");
  for (const char* axle : {"front_lead", "rear_lead", "front_trailing", "rear_trailing"}) {
    double sum = 0.0;
    for (const char* side : {"right", "left"}) {
      const std::string name = std::string("wheel_") + std::string(axle).substr(0, std::string(axle).find('_')) + "_" +
                               side + std::string(axle).substr(std::string(axle).find('_'));
      for (const ConnectorRest& c : r.connectors)
        if (c.name == name) sum += c.force;
    }
    EXPECT_NEAR(sum, W, 0.02) << axle;
  }
  // 1 s from rest on tangent track, on the file's step.
  const Model start = model_at_start(m, "rest");
  auto rail = make_rail_input(spec, start);
  RunSettings s;
  s.step = spec.solver.step;
  s.duration = 1.0;
  const RunOutput out = run(start, *rail, s);
  EXPECT_EQ(out.status, RunStatus::completed);
}

// The creep coefficients follow the car's load (docs/lateral.md, "Shipped
// cars"): each wheelset's contact law derives f11, f22, f23 from Hertz's
// ellipse at its own static wheel load and Kalker's coefficients. By hand, for
// the new AAR-1B wheel centred on 136 RE rail, from the centred contact that
// `railcar contact assemblies/profiles/aar_1b_wheel.csv
// assemblies/profiles/136re_rail.csv` prints (contact.csv, y = 0): rolling
// radius r = 0.4575247816 m, contact angle delta = 0.04995839572 rad (the
// 1:20 tread), wheel lateral curvature 0 (a straight tread), rail lateral
// curvature 3.937007695 1/m (the 10 in crown's 1/0.254 = 3.9370079: the file
// is written to 1e-10 mm; at 0.1 um it read 5.16 1/m, docs/lateral.md). The
// normal force is N = (W/2) / cos(delta), Hertz's relative curvatures
// A = cos(delta) / (2 r) along the rolling direction and B = (0 + 3.937) / 2
// laterally. At fixed curvatures Hertz's
// semi-axes go as N^(1/3), so a/b and Kalker's C's are the same at both
// loads: f11, f22 (G a b C) go as N^(2/3) and f23 (G (ab)^1.5 C) as N,
// exactly, between the loaded car (W = 249 209 N) and the empty one (70 446 N).
struct CentreCreep {
  double f11, f22, f23;
};

CentreCreep centre_creep(const Model& m) {
  using P = WheelRailProfile;
  const ConnectorBatch& b = m.batch(ConnectorType::wheel_rail_profile);
  const double* p = b.p(0);
  return {P::at(p, P::kRows / 2, 0.0, P::kF11L), P::at(p, P::kRows / 2, 0.0, P::kF22L),
          P::at(p, P::kRows / 2, 0.0, P::kF23L)};
}

CentreCreep by_hand(double W) {
  const double E = 2.1e11, nu = 0.3, G = E / (2.0 * (1.0 + nu));
  const double delta = 0.04995839572, r = 0.4575247816, rail_curvature = 3.937007695;
  const contact::ContactEllipse e =
      contact::hertz_ellipse(0.5 * std::cos(delta) / r, 0.5 * rail_curvature, 0.5 * W / std::cos(delta), E, nu);
  const contact::KalkerCoefficients c = contact::kalker_coefficients(e.a / e.b, nu);
  return {G * e.a * e.b * c.c11, G * e.a * e.b * c.c22, G * std::pow(e.a * e.b, 1.5) * c.c23};
}

TEST(Hopper3dCreep, CoefficientsFollowTheLoadAsHertzAndKalkerSay) {
  const double loaded_w = 249209.04, empty_w = 70446.07;
  const Model loaded = test::shipped("hopper_3d.toml"), empty = test::shipped("hopper_3d_empty.toml");
  EXPECT_EQ(loaded.batch(ConnectorType::wheel_rail_profile).param(0, "axle_load"), loaded_w);
  EXPECT_EQ(empty.batch(ConnectorType::wheel_rail_profile).param(0, "axle_load"), empty_w);
  const CentreCreep l = centre_creep(loaded), e = centre_creep(empty);
  // The load scaling, exactly (the same geometry at both loads).
  const double ratio = loaded_w / empty_w;
  EXPECT_NEAR(l.f11 / e.f11, std::pow(ratio, 2.0 / 3.0), 1e-9);
  EXPECT_NEAR(l.f22 / e.f22, std::pow(ratio, 2.0 / 3.0), 1e-9);
  EXPECT_NEAR(l.f23 / e.f23, ratio, 1e-9);
  // The hand values at both loads (the geometry's ten printed digits: within 1e-8).
  for (const auto& [got, W] : {std::pair{l, loaded_w}, std::pair{e, empty_w}}) {
    const CentreCreep h = by_hand(W);
    EXPECT_NEAR(got.f11 / h.f11, 1.0, 1e-8) << W << ": " << got.f11 << " against " << h.f11;
    EXPECT_NEAR(got.f22 / h.f22, 1.0, 1e-8) << W << ": " << got.f22 << " against " << h.f22;
    EXPECT_NEAR(got.f23 / h.f23, 1.0, 1e-8) << W << ": " << got.f23 << " against " << h.f23;
  }
  // The worn cars' overlay sets the wheel profile of every contact law by
  // [options] set, its path relative to the overlay (assemblies/).
  const LoadResult worn = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "hopper_3d_empty_worn.toml");
  ASSERT_TRUE(worn.ok()) << worn.diagnostics.text();
  int contacts = 0;
  for (const auto& c : worn.spec.connectors)
    if (c.type() == "wheel_rail_profile") {
      ++contacts;
      EXPECT_TRUE(std::filesystem::equivalent(c.values.words.at("wheel_profile"),
                                              std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "profiles" /
                                                  "hollow_worn_wheel.csv"));
    }
  EXPECT_EQ(contacts, 4);
  RecordProperty("f11_loaded", std::to_string(l.f11));
  RecordProperty("f11_empty", std::to_string(e.f11));
  RecordProperty("f22_loaded", std::to_string(l.f22));
  RecordProperty("f22_empty", std::to_string(e.f22));
}

// Saturation is not 1 at the centred run (docs/lateral.md, "The profile
// contact law"): centred, each wheel's spin is its contact angle's part,
// sin(delta)/r0 (the axle turns at V/r0; the two wheels' are equal and
// opposite), so each wheel carries a lateral creep force f23 sin(delta)/r0
// (the two cancel in the sum) and Shen-Hedrick-Elkins scales it by
// e(beta) = 1 - beta/3 + beta^2/27, beta = f23 sin(delta) / (r0 mu N),
// N = (W/2)/cos(delta), mu = 0.3. Its slope, what the linearisation sees of
// the wheel's lateral creep, is d(e beta)/d beta = 1 - 2 beta/3 + beta^2/9.
// By hand from the centred contacts `railcar contact` prints (the new AAR-1B
// wheel above; the hollow-worn wheel on 136 RE: r = 0.458886252 m, delta =
// 0.1639867804 rad, wheel lateral curvature -17.94663412 1/m, rail 78.01990207
// 1/m). beta does not depend on the load (f23 and N both go as W).
struct CentredContact {
  double delta, r, wheel_curvature, rail_curvature;
};

double centred_f23(const CentredContact& c, double W) {
  const double E = 2.1e11, nu = 0.3, G = E / (2.0 * (1.0 + nu));
  const contact::ContactEllipse e = contact::hertz_ellipse(
      0.5 * std::cos(c.delta) / c.r, 0.5 * (c.wheel_curvature + c.rail_curvature), 0.5 * W / std::cos(c.delta), E, nu);
  return G * std::pow(e.a * e.b, 1.5) * contact::kalker_coefficients(e.a / e.b, nu).c23;
}

TEST(Hopper3dCreep, SaturationAtTheCentredRunIsBelowOne) {
  using P = WheelRailProfile;
  const CentredContact aar1b{0.04995839572, 0.4575247816, 0.0, 3.937007695},
      worn{0.1639867804, 0.458886252, -17.94663412, 78.01990207};
  struct Car {
    const char* file;
    CentredContact c;
    const char* name;
  };
  double beta_new = 0.0;
  for (const Car& car : {Car{"hopper_3d.toml", aar1b, "loaded_new"}, Car{"hopper_3d_empty.toml", aar1b, "empty_new"},
                         Car{"hopper_3d_empty_worn.toml", worn, "empty_worn"}}) {
    const Model m = test::shipped(car.file);
    const ConnectorBatch& b = m.batch(ConnectorType::wheel_rail_profile);
    const double* p = b.p(0);
    ASSERT_EQ(b.law[0], P::kSaturation) << car.file;  // Shen-Hedrick-Elkins, the law's default
    const double W = b.param(0, "axle_load"), mu = b.param(0, "friction_coefficient");
    ASSERT_EQ(mu, 0.3);
    const double spin = std::sin(car.c.delta) / car.c.r, f23 = centred_f23(car.c, W);
    const double beta = f23 * spin / (mu * 0.5 * W / std::cos(car.c.delta));
    const double factor = 1.0 - beta / 3.0 + beta * beta / 27.0, slope = 1.0 - 2.0 * beta / 3.0 + beta * beta / 9.0;
    // The centred run: zero displacements and rates.
    const LawInput<2> centred{{0.0, 0.0}, {0.0, 0.0}, 0.0};
    const P::Creep lin = P::creep(p, 0, centred), sat = P::creep(p, P::kSaturation, centred);
    // 1e-8: the hand inputs are the geometry's ten printed digits. The creep force acts along the
    // contact's lateral tangent (contact_plane.hpp): its lateral part is cos(delta) of it.
    const double c = std::cos(car.c.delta);
    EXPECT_NEAR(lin.fyl / (f23 * spin * c), 1.0, 1e-8) << car.file;
    EXPECT_NEAR(lin.fyr / (-f23 * spin * c), 1.0, 1e-8) << car.file;
    EXPECT_NEAR(sat.fyl / lin.fyl, factor, 1e-8) << car.file;
    EXPECT_NEAR(sat.fyr / lin.fyr, factor, 1e-8) << car.file;
    EXPECT_LT(factor, 1.0);
    // The slope about it: a yaw of +-h (eta = -+h cos(delta) in the contact plane, of which cos(delta)
    // acts laterally: the lateral force's slope f22 cos^2(delta) times SHE's) by central differences.
    // 1e-6: the difference's error is of order (f22 h / mu N)^2 ~ 1e-7 at h = 1e-6.
    const double h = 1e-6, f22 = P::at(p, P::kRows / 2, 0.0, P::kF22L);
    const LawInput<2> plus{{0.0, -h}, {0.0, 0.0}, 0.0}, minus{{0.0, h}, {0.0, 0.0}, 0.0};
    const double dfyl = (P::creep(p, P::kSaturation, plus).fyl - P::creep(p, P::kSaturation, minus).fyl) / (2.0 * h);
    const double dfyr = (P::creep(p, P::kSaturation, plus).fyr - P::creep(p, P::kSaturation, minus).fyr) / (2.0 * h);
    EXPECT_NEAR(dfyl / (f22 * c * c), slope, 1e-6) << car.file;
    EXPECT_NEAR(dfyr / (f22 * c * c), slope, 1e-6) << car.file;
    // FASTSIM at the same creepages (its own saturation of the spin): recorded, and below 1 too.
    const P::Creep fs = P::creep(p, P::kFastsim, centred);
    EXPECT_LT(fs.fyl / lin.fyl, 1.0) << car.file;
    EXPECT_GT(fs.fyl / lin.fyl, 0.0) << car.file;
    if (car.c.delta == aar1b.delta && beta_new == 0.0) beta_new = beta;
    if (car.c.delta == aar1b.delta) {
      EXPECT_NEAR(beta / beta_new, 1.0, 1e-12);  // the same at both loads
    }
    RecordProperty(std::string(car.name) + "_beta", std::to_string(beta));
    RecordProperty(std::string(car.name) + "_she_factor", std::to_string(factor));
    RecordProperty(std::string(car.name) + "_she_slope", std::to_string(slope));
    RecordProperty(std::string(car.name) + "_fastsim_factor", std::to_string(fs.fyl / lin.fyl));
    RecordProperty(std::string(car.name) + "_spin_force", std::to_string(lin.fyl));
  }
}

// The linear analysis with the friction locked (the wedges, adapters,
// centreplate and sidebearers stuck on their friction springs: the
// small-amplitude car), creep coefficients from each car's load: new AAR-1B
// wheels are stable to 80 m/s; with the hollow-worn wheels the loaded car
// hunts from 45.51 m/s and the empty one only from 88.34 m/s (the empty car's
// smaller contact ellipses, hence creep coefficients: the field's order is
// the other way round), and the frame brace lowers the empty worn car's to
// 69.70 m/s. docs/lateral.md gives the figures and what they do not show;
// these pin them, so that a change to the truck is seen. (Until 2026-12-25,
// with the creep forces in the track plane: 44.39, 85.47 and 67.47 m/s; the
// contact plane multiplies the yaw's lateral creep by cos^2(delta) = 0.973 on
// the worn wheels' centred delta = 0.164 rad, and the speeds rose 2.5-3.4 %.)
StabilityResult locked_scan(const char* file, const std::vector<double>& speeds, bool worn = false) {
  StabilityOptions o;
  o.modal.friction = FrictionLinearisation::locked;
  LoadOptions lo;
  // The loaded worn car: the worn overlays' one line, given on the command line.
  if (worn)
    lo.sets = {std::string("options.set.\"wheel_rail_profile.wheel_profile\"=") + RAILCAR_ASSEMBLIES_DIR +
               "/profiles/hollow_worn_wheel.csv"};
  return stability_scan(test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / file, lo)),
                        speeds, o);
}

TEST(Hopper3dStability, LockedFrictionCriticalSpeeds) {
  const StabilityResult fresh = locked_scan("hopper_3d_empty.toml", {20.0, 50.0, 80.0});
  ASSERT_TRUE(fresh.equilibrium.found);
  EXPECT_EQ(fresh.critical.kind, CriticalSpeed::Kind::stable_throughout);
  const StabilityResult loaded_worn = locked_scan("hopper_3d.toml", {40.0, 50.0}, true);
  ASSERT_EQ(loaded_worn.critical.kind, CriticalSpeed::Kind::found);
  EXPECT_NEAR(loaded_worn.critical.speed, 45.51, 0.05);
  const StabilityResult worn = locked_scan("hopper_3d_empty_worn.toml", {80.0, 90.0});
  ASSERT_EQ(worn.critical.kind, CriticalSpeed::Kind::found);
  EXPECT_NEAR(worn.critical.speed, 88.34, 0.05);
  const StabilityResult braced = locked_scan("hopper_3d_braced.toml", {55.0, 75.0});
  ASSERT_EQ(braced.critical.kind, CriticalSpeed::Kind::found);
  EXPECT_NEAR(braced.critical.speed, 69.70, 0.05);
}

// The loaded car on FRA class-4 track with its alignment (the shipped
// hopper_3d_fra4_alignment.toml): the creep laws read each axle's lateral
// rails, which are the generator's alignment (both rails alike, no gauge
// variation), and over the second second, past the 10 m ramp-in, the
// wheelsets move towards the track under them: the RMS of the lead and rear
// wheelsets' lateral displacement relative to the track is below that of the
// alignment itself (which it would equal if the laws did not read the track:
// on flat track the car stays centred). They do not follow it closely yet: the
// car must first move its 93 t body sideways by the alignment's centimetres
// (observed: 0.58 of the alignment's RMS on the fixed seed; 0.8 leaves room for changes
// to the car's laws and is still far from 1), and the run completes.
TEST(Hopper3dOnAlignment, TheWheelsetsReadTheAlignmentUnderTheirAxlesAndMoveTowardsIt) {
  LoadResult lr = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "hopper_3d_fra4_alignment.toml");
  ASSERT_TRUE(lr.ok()) << lr.diagnostics.text();
  AssemblySpec spec = lr.spec;
  const Model m = test::assembled(std::move(lr));
  ASSERT_TRUE(m.lateral_rail);
  ASSERT_EQ(m.rail_channels, 8);
  const Model start = model_at_start(m, "rest");
  spec.solver.duration = 2.0;
  auto rail = make_rail_input(spec, start);
  const std::vector<int> wheelsets = {m.dof("wheelset_front_lead.lateral"), m.dof("wheelset_rear_trailing.lateral")};
  for (int w : wheelsets) ASSERT_GE(w, 0);
  double track2 = 0.0, relative2 = 0.0, gauge_max = 0.0;
  long samples = 0;
  RunSettings s;
  s.step = spec.solver.step;
  s.duration = 2.0;
  s.on_step = [&](double t, const std::vector<double>& y, const Data& d) {
    ASSERT_EQ(d.rail_y.size(), 8u);
    for (int c = 0; c < 8; c += 2) gauge_max = std::max(gauge_max, std::abs(d.rail_y[c + 1] - d.rail_y[c]));
    if (t < 1.0) return;  // past the ramp-in (10 m at 20 m/s) and the start
    const int axle[2] = {0, 3};
    for (int k = 0; k < 2; ++k) {
      const double yt = 0.5 * (d.rail_y[2 * axle[k]] + d.rail_y[2 * axle[k] + 1]);
      track2 += yt * yt;
      const double rel = y[static_cast<size_t>(wheelsets[k])] - yt;
      relative2 += rel * rel;
    }
    ++samples;
  };
  const RunOutput out = run(start, *rail, s);
  ASSERT_EQ(out.status, RunStatus::completed);
  ASSERT_GT(samples, 0);
  EXPECT_EQ(gauge_max, 0.0);  // alignment only
  const double track_rms = std::sqrt(track2 / (2.0 * samples)), rel_rms = std::sqrt(relative2 / (2.0 * samples));
  RecordProperty("alignment_rms", std::to_string(track_rms));
  RecordProperty("relative_rms", std::to_string(rel_rms));
  EXPECT_GT(track_rms, 1e-3);  // a class-4 alignment of several mm
  EXPECT_LT(rel_rms, 0.8 * track_rms);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Hopper3d,
                         ::testing::Values("hopper_3d.toml", "hopper_3d_empty.toml", "hopper_3d_empty_worn.toml",
                                           "hopper_3d_braced.toml", "hopper_3d_empty_worn_wheel_loads.toml"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

// The worn hoppers with load-dependent wedges (docs/lateral.md "The
// variable-damping wedge"): each car's TRAVEL reaches its wedges, and their
// breakaways are the hand values of the truck file's values, per bolster end:
// Q = KCW TRAVEL, N_0 = Q / tan 35 deg; F_l = 2 mu N_0, M_w = 0.2 m N_0,
// F_v = 2 mu Q tan a / (tan^2 a - mu^2). Loading only (no run).
TEST(Hopper3dControlWedge, EachCarsTravelSetsItsWedgeLoads) {
  const double a = 35.0 * 3.14159265358979323846 / 180.0, t = std::tan(a), mu = 0.3;
  for (const auto& [file, travel] : {std::pair{"hopper_3d_worn_control_wedge.toml", 0.050571},
                                     std::pair{"hopper_3d_empty_worn_control_wedge.toml", 0.013249}}) {
    const Model m = test::shipped(file);
    const double q = 2.7795e5 * travel;
    const ConnectorBatch& v = m.batch(ConnectorType::control_spring_wedge);
    const ConnectorBatch& l = m.batch(ConnectorType::control_spring_wedge_lateral);
    const ConnectorBatch& w = m.batch(ConnectorType::control_spring_wedge_warp);
    ASSERT_EQ(v.count, 4) << file;  // two bolster ends on each of two trucks
    ASSERT_EQ(l.count, 4) << file;
    ASSERT_EQ(w.count, 4) << file;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(l.param(i, "travel"), travel) << file;
      // Relative 1e-12: the same closed forms in another order (a wrong factor is 10 % or more).
      EXPECT_NEAR(v.p(i)[ControlSpringWedgeVertical::FC] / (2.0 * mu * q * t / (t * t - mu * mu)), 1.0, 1e-12);
      EXPECT_NEAR(l.p(i)[ControlSpringWedgeLateral::FC] / (2.0 * mu * q / t), 1.0, 1e-12);
      EXPECT_NEAR(w.p(i)[ControlSpringWedgeWarp::FC] / (0.2 * q / t), 1.0, 1e-12);
    }
    // None of the constant wedges is left in these trucks.
    EXPECT_EQ(m.batch(ConnectorType::wedge_warp).count, 0) << file;
  }
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

// normal_load = "wheel_loads" (docs/lateral.md "The wheels' own loads"): each
// wheelset's profile law reads the two wheel_rail_contacts of its own
// wheelset, left and right rail; the quasi-static twin reads none; at rest
// the two cars' lateral wheel forces agree to the rest's wheel loads' offset
// from axle_load/2.
TEST(Hopper3dWheelLoads, EachWheelsetReadsItsOwnWheelsAndTheTwinNone) {
  const Model m = test::shipped("hopper_3d_empty_worn_wheel_loads.toml");
  const Model twin = test::shipped("hopper_3d_empty_worn.toml");
  const ConnectorBatch& b = m.batch(ConnectorType::wheel_rail_profile);
  const ConnectorBatch& contacts = m.batch(ConnectorType::wheel_rail_contact);
  ASSERT_EQ(b.count, 4);
  for (int i = 0; i < b.count; ++i) {
    EXPECT_EQ(b.law[static_cast<size_t>(i)], WheelRailProfile::kSaturation | WheelRailProfile::kWheelLoads);
    const int* lf = b.loads(i);
    ASSERT_NE(lf, nullptr) << b.names[static_cast<size_t>(i)];
    // contact_front_lead reads wheel_front_left_lead and wheel_front_right_lead.
    const std::string axle = b.names[static_cast<size_t>(i)].substr(std::string("contact_").size());
    const std::string first = axle.substr(0, axle.find('_')), rest = axle.substr(axle.find('_'));
    for (int s = 0; s < 2; ++s) {
      EXPECT_EQ(lf[2 * s], static_cast<int>(ConnectorType::wheel_rail_contact));
      EXPECT_EQ(contacts.names[static_cast<size_t>(lf[2 * s + 1])], "wheel_" + first + (s == 0 ? "_left" : "_right") + rest);
    }
    EXPECT_EQ(twin.batch(ConnectorType::wheel_rail_profile).loads(i), nullptr);
  }
  EXPECT_TRUE(twin.batch(ConnectorType::wheel_rail_profile).load_from.empty());
}

TEST(Hopper3dWheelLoads, AWheelsetWithoutItsWheelContactsIsRefused) {
  LoadResult lr = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_aar1b.toml");
  ASSERT_TRUE(lr.ok()) << lr.diagnostics.text();
  AssemblySpec spec = lr.spec;
  for (auto& c : spec.connectors)
    if (c.type() == "wheel_rail_profile") c.values.words["normal_load"] = "wheel_loads";
  // Its left wheel's contact taken away.
  std::erase_if(spec.connectors, [](const ComponentSpec& c) { return c.type() == "wheel_rail_contact" && c.rail == "left"; });
  Diagnostics diag;
  EXPECT_FALSE(assemble(spec, diag));
  EXPECT_NE(diag.text().find("wheelset_aar1b.toml:"), std::string::npos) << diag.text();
  EXPECT_NE(diag.text().find("reads its wheels' loads, but its body (a) has no vertical wheel contact"),
            std::string::npos)
      << diag.text();
  EXPECT_NE(diag.text().find("left rail"), std::string::npos) << diag.text();
}

}  // namespace
}  // namespace railcar
