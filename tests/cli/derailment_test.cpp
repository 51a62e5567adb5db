// The derailment quotients end to end (docs/metrics.md "Derailment quotients",
// docs/cli.md): on the sprung AAR-1B wheelset (the profile law), each wheel's
// L and V as history channels, L_left + L_right equal to the law's lateral row
// (the net axle lateral force) at every output step (to the step's stage offset), and summary.json's
// `derailment` with Nadal's limit at the AAR-1B's 75 deg and the law's mu = 0.3,
// each V named by its source; the sweep row's derailment columns.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "command.hpp"
#include "core/contact/profile.hpp"
#include "core/output/json_text.hpp"
#include "core/run/derailment_quotients.hpp"
#include "core/plotting/plot_data.hpp"
#include "csv_column.hpp"

namespace railcar::cli_test {
namespace {

const std::string kCars = RAILCAR_ASSEMBLIES_DIR;

TEST(CliDerailment, WheelChannelsSumToTheAxleForceAndTheSummaryHasTheQuotients) {
  const fs::path d = scratch("derailment");
  const Result r = railcar({"run", kCars + "/wheelset_aar1b.toml", "--duration", "0.6", "--channels",
                            "force.contact.lateral", "--channels", "wheel.*", "--out", (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable t = parse_csv(slurp(d / "o" / "history.csv"));
  const std::vector<double> net = column(t, "force.contact.lateral");
  const std::vector<double> left = column(t, "wheel.contact.left.lateral"), right = column(t, "wheel.contact.right.lateral");
  const std::vector<double> vl = column(t, "wheel.contact.left.vertical");
  ASSERT_GT(net.size(), 10u);
  ASSERT_EQ(left.size(), net.size());
  double largest = 0.0;
  for (size_t i = 0; i < net.size(); ++i) {
    // The wheel channels are the law at the output step's state y; force.* its last RK4 stage, within
    // one step of it (3e-5 of the forces here). A missing creep or normal-force part is ~1e3 N.
    EXPECT_NEAR(left[i] + right[i], net[i], 1e-3 * (std::fabs(left[i]) + std::fabs(right[i]))) << i;
    largest = std::fmax(largest, std::fabs(left[i]));
    EXPECT_GT(vl[i], 0.0);
  }
  EXPECT_GT(largest, 1e3);  // the normal forces' lateral parts: (W/2) tan(delta), W = 318 kN
  const std::string json = slurp(d / "o" / "summary.json");
  EXPECT_NE(json.find("\"derailment\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"vertical_source\": \"wheel_rail_contact wheel_left\""), std::string::npos) << json;
  // Nadal at the profile's 75 deg flange and mu = 0.3: (tan 75 - 0.3) / (1 + 0.3 tan 75) = 1.61919 at 75 deg exactly (the shipped face: 1.6196)
  EXPECT_NE(json.find("\"nadal_limit\": 1.619"), std::string::npos) << json;
  // 49 CFR 238 Appendix C's own mu = 0.5: (6 + 5 sqrt 3) / 13 = 1.12771 at 75 deg; a verdict per quotient,
  // in the document and on the console.
  EXPECT_NE(json.find("\"nadal_limit_cfr238\": 1.127"), std::string::npos) << json;
  for (const char* key : {"\"cfr238_appendix_c\"", "\"single_wheel_l_v\"", "\"net_axle_lateral\"", "\"vertical_ratio\"",
                          "\"truck_side_l_v\"", "\"pass\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(r.out.find("49 CFR 238 Appendix C"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(a)(2) net axle lateral / static axle load <= 0.5"), std::string::npos) << r.out;
}

TEST(CliDerailment, TheSweepRowHasTheDerailmentColumns) {
  const fs::path d = scratch("derailment_sweep");
  const Result r = railcar({"sweep", kCars + "/wheelset_aar1b.toml", "--speeds", "20:25:5", "--duration", "0.8", "--quiet",
                            "--out", (d / "s").string()},
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable t = parse_csv(slurp(d / "s" / "sweep.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  for (const char* c : {"derailment.single_wheel_l_v_5ft_max", "derailment.contact.left.l_v_5ft_max",
                        "derailment.contact.net_lateral_ratio_5ft_max", "derailment.truck_side.right.l_v_5ft_max"})
    for (double x : column(t, c)) EXPECT_TRUE(std::isfinite(x)) << c;
  // The wheel climb's columns: 3 mm off centre, no wheel leaves its 12 mm table (0 m, judged), so no first time.
  for (const char* c : {"derailment.wheel_climb_m", "derailment.contact.left.wheel_climb_m", "derailment.contact.right.wheel_climb_m"})
    for (double x : column(t, c)) EXPECT_EQ(x, 0.0) << c;
  for (double x : column(t, "derailment.wheel_climb_first_time_s")) EXPECT_TRUE(std::isnan(x));
}

// A wheel climb in a run (docs/metrics.md "Wheel climb"): the sprung AAR-1B wheelset started 14 mm off
// centre, past its law's 12 mm contact table (the flag's own test:
// WheelRailProfile.AWideTableFollowsTheFlangeClimbThatTheContactGeometryFinds), which its flange and
// guidance push back. The run's wheel-climb figures are the law's flag at every step (its beyond_table
// hook) as the history channel wheel.contact.<side>.wheel_climb (the law's wheels hook: the other
// path to the same placement) shows it at every step (--every 1, dt = 1e-4 s): its steps past the
// table x 0.1 ms and x 25 m/s x 0.1 ms, its first such time (99 steps, 9.9 ms and 0.2475 m from the
// first step, when this was written; the 400 Hz samples saw 3, 0.1875 m); all of it inside the 0.02 s
// settling time, whose L/V records the quotients skip, so counted from the run's start. Appendix C's
// single-wheel L/V (0.53 of Nadal) passes: the climb is its own verdict.
TEST(CliDerailment, AWheelsetPushedPastItsContactTableIsAWheelClimb) {
  const fs::path d = scratch("derailment_climb");
  const Result r = railcar({"run", kCars + "/wheelset_aar1b.toml", "--set", "initial_state.\"wheelset.lateral\"=0.014",
                            "--duration", "0.1", "--settle-time", "0.02", "--every", "1", "--channels", "wheel.*.wheel_climb", "--out",
                            (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable t = parse_csv(slurp(d / "o" / "history.csv"));
  const std::vector<double> time = column(t, "t");
  const std::vector<double> sides[2] = {column(t, "wheel.contact.left.wheel_climb"),
                                        column(t, "wheel.contact.right.wheel_climb")};
  int past[2] = {0, 0};
  double first[2] = {std::nan(""), std::nan("")};
  for (int s = 0; s < 2; ++s)
    for (size_t i = 0; i < time.size(); ++i)
      if (time[i] > 0.0 && sides[s][i] == 1.0) {  // every step after the start: the recorder's steps
        if (past[s] == 0) first[s] = time[i];
        ++past[s];
      }
  const int climbed = past[0] > 0 ? 0 : 1;
  ASSERT_GT(past[climbed], 0) << "no wheel past the table: the set-up does not push it there";
  EXPECT_EQ(past[1 - climbed], 0);
  const Json doc = Json::parse(slurp(d / "o" / "summary.json"));
  const Json& m = doc.at("derailment");
  const Json& w = m.at("wheels")[static_cast<size_t>(climbed)];
  EXPECT_EQ(w.at("wheel").get<std::string>(), climbed == 0 ? "contact.left" : "contact.right");
  constexpr double dt = 1e-4, speed = 25.0;
  EXPECT_NEAR(w.at("wheel_climb_s").get<double>(), past[climbed] * dt, 1e-12);
  EXPECT_NEAR(w.at("wheel_climb_m").get<double>(), past[climbed] * dt * speed, 1e-12);
  EXPECT_NEAR(w.at("wheel_climb_first_time_s").get<double>(), first[climbed], 1e-12);
  EXPECT_EQ(m.at("wheels")[static_cast<size_t>(1 - climbed)].at("wheel_climb_m").get<double>(), 0.0);
  EXPECT_EQ(m.at("wheel_climb_at").get<std::string>(), w.at("wheel").get<std::string>());
  EXPECT_FALSE(m.at("wheel_climb").at("pass").get<bool>());
  EXPECT_TRUE(m.at("cfr238_appendix_c").at("single_wheel_l_v").at("pass").get<bool>());
  EXPECT_NE(r.out.find("wheel climb             past its contact table longest " + w.at("wheel").get<std::string>()),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(": FAIL"), std::string::npos) << r.out;
}

// A climb shorter than one 400 Hz sample interval (docs/metrics.md "Wheel climb"): the sprung AAR-1B
// wheelset started 12.2 mm off centre, just past its law's 12 mm table, is pushed back inside it within
// 19 steps, 1.9 ms (when this was written), before the first 400 Hz sample at 2.5 ms: a flag read only at
// the samples (the recorder before 2026-12-25) saw no climb and passed. Read at every step it is a
// climb: its time and distance are the steps the history channel shows past the table (the law's
// wheels hook, --every 1) x 0.1 ms and x 25 m/s x 0.1 ms (19 steps: 1.9 ms, 0.0475 m), from the first
// step, a FAIL.
TEST(CliDerailment, AClimbShorterThanASampleIntervalIsCaught) {
  const fs::path d = scratch("derailment_short_climb");
  const Result r = railcar({"run", kCars + "/wheelset_aar1b.toml", "--set", "initial_state.\"wheelset.lateral\"=0.0122",
                            "--duration", "0.02", "--settle-time", "0.01", "--every", "1", "--channels", "wheel.*.wheel_climb",
                            "--out", (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable t = parse_csv(slurp(d / "o" / "history.csv"));
  const std::vector<double> time = column(t, "t"), left = column(t, "wheel.contact.left.wheel_climb"),
                            right = column(t, "wheel.contact.right.wheel_climb");
  int past = 0;
  double first = std::nan(""), last = std::nan("");
  for (size_t i = 0; i < time.size(); ++i) {
    EXPECT_EQ(right[i], 0.0) << time[i];
    if (time[i] > 0.0 && left[i] == 1.0) {
      if (past == 0) first = time[i];
      last = time[i];
      ++past;
    }
  }
  ASSERT_GT(past, 0) << "no wheel past the table: the set-up does not push it there";
  EXPECT_LT(last, 0.0025) << "the climb lasts past the first 400 Hz sample: not the case this test is about";
  EXPECT_EQ(past, static_cast<int>(std::lround((last - first) / 1e-4)) + 1);  // one stretch, from the first step
  const Json m = Json::parse(slurp(d / "o" / "summary.json")).at("derailment");
  const Json& w = m.at("wheels")[0];
  EXPECT_EQ(w.at("wheel").get<std::string>(), "contact.left");
  // 1e-15: a sum of 19 step lengths, each 1e-4 to the rounding of t (1e-19 near 2 ms).
  EXPECT_NEAR(w.at("wheel_climb_s").get<double>(), past * 1e-4, 1e-15);
  EXPECT_NEAR(w.at("wheel_climb_m").get<double>(), past * 1e-4 * 25.0, 1e-15);
  EXPECT_EQ(w.at("wheel_climb_first_time_s").get<double>(), first);
  EXPECT_FALSE(m.at("wheel_climb").at("pass").get<bool>());
}

// The same short climb in a sweep's case: a sweep's CaseRunner has no progress call a step and
// declares the steps its recorders read (RunSettings::state_every), so the wheel-climb flag must
// make that every step there too, or the sweep's case reads it at the 400 Hz samples and passes
// (what the merge of the declared steps with the per-step flag did before this test). Its figures
// are the run's, exactly: the same steps, the same sums.
TEST(CliDerailment, ASweepsCaseCatchesAClimbShorterThanASampleInterval) {
  const fs::path d = scratch("derailment_short_climb_sweep");
  const std::vector<std::string> set = {"--set", "initial_state.\"wheelset.lateral\"=0.0122", "--duration", "0.02",
                                        "--settle-time", "0.01"};
  std::vector<std::string> run = {"run", kCars + "/wheelset_aar1b.toml"};
  run.insert(run.end(), set.begin(), set.end());
  run.insert(run.end(), {"--quiet", "--out", (d / "run").string()});
  std::vector<std::string> sweep = {"sweep", kCars + "/wheelset_aar1b.toml", "--speeds", "25", "--jobs", "1",
                                    "--case-outputs"};
  sweep.insert(sweep.end(), set.begin(), set.end());
  sweep.insert(sweep.end(), {"--quiet", "--out", (d / "sweep").string()});
  const Result a = railcar(run, d), b = railcar(sweep, d);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const Json ra = Json::parse(slurp(d / "run" / "summary.json")).at("derailment");
  fs::path case_dir;
  for (const auto& e : fs::directory_iterator(d / "sweep" / "cases")) case_dir = e.path();
  ASSERT_FALSE(case_dir.empty());
  const Json rb = Json::parse(slurp(case_dir / "summary.json")).at("derailment");
  const Json &wa = ra.at("wheels")[0], &wb = rb.at("wheels")[0];
  ASSERT_GT(wa.at("wheel_climb_s").get<double>(), 0.0) << "the run itself sees no climb: not the case this test is about";
  EXPECT_EQ(wb.at("wheel_climb_s").get<double>(), wa.at("wheel_climb_s").get<double>());
  EXPECT_EQ(wb.at("wheel_climb_m").get<double>(), wa.at("wheel_climb_m").get<double>());
  EXPECT_EQ(wb.at("wheel_climb_first_time_s").get<double>(), wa.at("wheel_climb_first_time_s").get<double>());
  EXPECT_FALSE(rb.at("wheel_climb").at("pass").get<bool>());
}

// The elastic wheel law (one instance per wheel, wheel_rail_elastic): its wheels paired by axle into
// the same channels and quotients (core/assembler/wheel_forces.cpp wheelset_sources), named by the
// wheelset body; each wheel's L is its own lateral row and V its own vertical row (the law's
// wheel_side hook at the output step's state, force.* at its last RK4 stage: within one step of it),
// Nadal's limit at AAR 1:20's flange angle and the law's mu. The generic kernel: no compile in a test.
TEST(CliDerailment, TheElasticWheelLawsWheelsArePairedByAxle) {
  const fs::path d = scratch("derailment_elastic");
  const Result r = railcar({"run", kCars + "/hopper_3d_elastic.toml", "--duration", "0.5", "--settle-time", "0.1",
                            "--kernel", "generic", "--channels", "force.wheel_front_lead_*", "--channels",
                            "wheel.wheelset_front_lead.*", "--quiet", "--out", (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable t = parse_csv(slurp(d / "o" / "history.csv"));
  for (const char* side : {"left", "right"}) {
    const std::string law = std::string("force.wheel_front_lead_") + side, wheel = std::string("wheel.wheelset_front_lead.") + side;
    const std::vector<double> fl = column(t, law + ".lateral"), fv = column(t, law + ".vertical");
    const std::vector<double> wl = column(t, wheel + ".lateral"), wv = column(t, wheel + ".vertical");
    const std::vector<double> angle = column(t, wheel + ".contact_angle");
    ASSERT_GT(fl.size(), 10u);
    ASSERT_EQ(wl.size(), fl.size());
    for (size_t i = 0; i < fl.size(); ++i) {
      // V is the law's own row 0 (the wheel's wheel_load contact), exactly; L the hook at the step's
      // state against the row at the last stage (its change over a step, here well under 1e-2 of the
      // wheel's L, which a missing creep or normal part would exceed: at rest the tread's normal force
      // pushes 6.2 kN and the spin's creep force -4.7 kN, a 1.5 kN row).
      EXPECT_EQ(wv[i], fv[i]) << side << " " << i;
      EXPECT_NEAR(wl[i], fl[i], 1e-2 * std::fabs(fl[i]) + 50.0) << side << " " << i;
      EXPECT_GT(angle[i], 0.0);  // a loaded tread contact: its angle flange-ward positive (NaN: no contact)
    }
  }
  const std::string json = slurp(d / "o" / "summary.json");
  for (const char* key : {"\"derailment\"", "\"wheelset_front_lead.left\"", "\"wheelset_rear_trailing.right\"",
                          "\"vertical_source\": \"wheel_rail_elastic wheel_front_lead_left\"", "\"cfr238_appendix_c\"",
                          "\"single_wheel_l_v\"", "\"net_axle_lateral\"", "\"truck_side_l_v\"", "\"wheel_climb\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << json;
  // Nadal at AAR 1:20's flange (contact::flange_angle of its file) and mu 0.3, on all eight wheels (the
  // document's number against the same closed form: 1e-12, the text's 17 digits and one tan each).
  const double delta = contact::flange_angle(contact::read_profile(kCars + "/profiles/aar_1_20_wheel.csv"));
  const Json doc = Json::parse(json);
  const Json& wheels = doc.at("derailment").at("wheels");
  ASSERT_EQ(wheels.size(), 8u);
  for (const Json& w : wheels)
    EXPECT_NEAR(w.at("nadal_limit").get<double>(), nadal_limit(delta, 0.3), 1e-12) << w.at("wheel").get<std::string>();
  // The hunting accelerations: a car with lateral wheel/rail laws, per-wheel ones included.
  EXPECT_NE(json.find("\"lateral\""), std::string::npos) << json;
}

TEST(CliDerailment, AVerticalCarHasNone) {
  const fs::path d = scratch("derailment_vertical");
  const Result r = railcar({"run", kCars + "/listing_car.toml", "--duration", "0.05", "--quiet", "--out", (d / "o").string()}, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "o" / "summary.json").find("derailment"), std::string::npos);
}

// A run on track geometry (docs/curving.md "Dynamic curving"): the AAR-1B wheelset through a spiral into a
// 300 m curve; the wheelset channels against the track, the wheels' L and V and the quotients in summary.json.
TEST(CliDerailment, RunOnTrackGeometryThroughASpiral) {
  const fs::path d = scratch("derailment_geometry");
  const fs::path g = d / "curve.csv";
  std::ofstream(g) << "# tangent, 15 m clothoid to 300 m with 50 mm cant, curve\ns_m,curvature_1/m,cant_m\n"
                      "0,0,0\n5,0,0\n20,0.0033333333333333335,0.05\n200,0.0033333333333333335,0.05\n";
  const Result r = railcar({"run", kCars + "/wheelset_aar1b.toml", "--geometry", g.string(), "--speed", "15",
                            "--duration", "1.5", "--quiet", "--channels", "wheelset.*", "--channels", "wheel.*",
                            "--out", (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable t = parse_csv(slurp(d / "o" / "history.csv"));
  const std::vector<double> y = column(t, "wheelset.contact.lateral"), aoa = column(t, "wheelset.contact.angle_of_attack");
  const std::vector<double> left = column(t, "wheel.contact.left.contact_angle");
  const std::vector<double> right = column(t, "wheel.contact.right.contact_angle");
  ASSERT_GT(y.size(), 10u);
  EXPECT_EQ(aoa.size(), y.size());
  ASSERT_EQ(right.size(), y.size());
  // 7 m into the left curve: out towards the right (outer) rail, beyond the pure-rolling offset
  // b k r0 / lambda (3.7 mm at the AAR-1B's lambda ~ 0.31), the right wheel on its flange root.
  EXPECT_LT(y.back(), -3e-3);
  EXPECT_GT(right.back(), left.back() + 0.1);
  const std::string json = slurp(d / "o" / "summary.json");
  EXPECT_NE(json.find("\"derailment\""), std::string::npos) << json;
  EXPECT_NE(json.find("--geometry"), std::string::npos) << json;  // the reproduce record carries it
  EXPECT_NE(r.out.find("on the generic kernel"), std::string::npos) << r.out;  // said on the console too
  // rerun redoes it (it refused the record's --geometry before) and checks the geometry file's hash like
  // the assembly's: a changed file is refused (exit 2), named.
  const Result same = railcar({"rerun", (d / "o").string(), "--out", (d / "same").string(), "--quiet"}, d);
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(slurp(d / "same" / "history.csv"), slurp(d / "o" / "history.csv"));
  std::ofstream(g, std::ios::app) << "201,0.0033333333333333335,0.05\n";
  const Result again = railcar({"rerun", (d / "o").string(), "--out", (d / "again").string(), "--quiet"}, d);
  EXPECT_EQ(again.status, 2) << again.err;
  EXPECT_NE(again.err.find("curve.csv: changed since the run"), std::string::npos) << again.err;
  // A file that does not read, and a car without lateral laws: exit status 2, named.
  std::ofstream(d / "bad.csv") << "s_m,curvature_1/m,cant_m\n0,0,0\n10,zero,0\n";
  const Result bad = railcar({"run", kCars + "/wheelset_aar1b.toml", "--geometry", (d / "bad.csv").string(), "--quiet"}, d);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("bad.csv:3:"), std::string::npos) << bad.err;
  // A rail cant the run cannot apply (the law's table has its own rail_inclination): refused, named.
  std::ofstream(d / "canted.toml") << "[track.curve]\nrail_cant = 0.05\n[[track.curve.segment]]\nkind = \"tangent\"\n"
                                      "length = 20.0\n";
  const Result canted =
      railcar({"run", kCars + "/wheelset_aar1b.toml", "--geometry", (d / "canted.toml").string(), "--quiet"}, d);
  EXPECT_EQ(canted.status, 2) << canted.err;
  EXPECT_NE(canted.err.find("rail_cant is not applied"), std::string::npos) << canted.err;
  const Result vertical = railcar({"run", kCars + "/listing_car.toml", "--geometry", g.string(), "--quiet"}, d);
  EXPECT_EQ(vertical.status, 2) << vertical.err;
  EXPECT_NE(vertical.err.find("no lateral wheel/rail law"), std::string::npos) << vertical.err;
}

}  // namespace
}  // namespace railcar
