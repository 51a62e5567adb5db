// The Chapter XI report's judgement in process (core/studies/chapter11_report.hpp,
// docs/chapter11.md): worst values over matching columns, the limits' senses,
// and every case that did not complete (failed, NaN, not run, not built, a
// criterion without its column) a FAIL with its reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/rail/track_geometry_file.hpp"
#include "core/studies/chapter11_regimen.hpp"
#include "core/run/derailment_quotients.hpp"
#include "core/studies/chapter11_report.hpp"
#include "core/studies/chapter11_study.hpp"
#include "core/util/exit_codes.hpp"

namespace railcar {
namespace {

Chapter11Regime regime() {
  Chapter11Regime g;
  g.name = "twist";
  g.speeds = {5};
  g.speeds_source = "choice: test";
  g.distance = {10, "choice: test"};
  Chapter11Criterion lv{"L/V", "derailment.*.l_v", "t.*", "1", "<=", {0.5, "a cited text"}};
  Chapter11Criterion load{"wheel load", "load", "", "1", ">", {0.1, "unverified: a recollection"}};
  g.criteria = {lv, load};
  return g;
}

Chapter11Case completed(const Chapter11Regime& g, double lv_a, double lv_b, double load) {
  Chapter11Case c;
  c.regime = &g;
  c.load = "loaded";
  c.speed = 5;
  c.ran = true;
  c.status = RunStatus::completed;
  c.columns = {"derailment.a.l_v", "derailment.b.l_v", "t.a", "t.b", "load"};
  c.values = {lv_a, lv_b, 1.0, 2.0, load};
  return c;
}

TEST(Chapter11Report, TheWorstOfTheMatchingColumnsWithItsTimeAndDistanceAgainstTheLimit) {
  const Chapter11Regime g = regime();
  const std::vector<Chapter11Case> cases{completed(g, 0.2, 0.4, 0.3), completed(g, 0.2, 0.6, 0.3)};
  const std::vector<Chapter11Row> rows = judge_chapter11(cases);  // the rows point into `cases`
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].pass) << rows[0].reason;
  EXPECT_EQ(rows[0].results[0].worst, 0.4);
  EXPECT_EQ(rows[0].results[0].column, "derailment.b.l_v");
  EXPECT_EQ(rows[0].results[0].time_s, 2.0);  // t.b: the worst column's own time
  EXPECT_EQ(rows[0].results[0].distance_m, 10.0);
  EXPECT_FALSE(rows[1].pass);  // 0.6 > 0.5
  EXPECT_FALSE(rows[1].results[0].pass);
  EXPECT_TRUE(rows[1].results[1].pass);
  EXPECT_FALSE(rows[1].results[1].limit.verified());
  // "> 0.1" is strict: exactly at the limit fails; a minimum's worst is the smallest.
  const std::vector<Chapter11Case> at_limit{completed(g, 0.1, 0.1, 0.1)};
  EXPECT_FALSE(judge_chapter11(at_limit)[0].pass);
  const std::string text = chapter11_text(rows);
  EXPECT_NE(text.find("UNVERIFIED"), std::string::npos) << text;
  EXPECT_NE(chapter11_csv(rows).find("twist,loaded,5,L/V,1,0.59999999999999998,derailment.b.l_v,2,10,<=,0.5,1,1,0,0"),
            std::string::npos)
      << chapter11_csv(rows);
}

TEST(Chapter11Report, ACaseThatDidNotCompleteIsAFailWithItsReasonNeverAPass) {
  const Chapter11Regime g = regime();
  Chapter11Case failed = completed(g, 0.1, 0.1, 0.9);  // values that would pass
  failed.status = RunStatus::failed;
  failed.reason = "non-finite state at t = 1 s";
  Chapter11Case nan = completed(g, 0.1, std::nan(""), 0.9);
  Chapter11Case missing = completed(g, 0.1, 0.1, 0.9);
  missing.columns = {"derailment.a.l_v", "t.a", "t.b", "x", "load"};  // no derailment.b: fine; the load column kept
  missing.columns[4] = "other";                                       // no "load" column at all
  Chapter11Regime off = g;
  off.not_run = "needs spirals";
  Chapter11Case not_run;
  not_run.regime = &off;
  not_run.load = "empty";
  not_run.ran = false;
  not_run.reason = off.not_run;
  const std::vector<Chapter11Case> cases{failed, nan, missing, not_run};
  const auto rows = judge_chapter11(cases);
  for (const auto& r : rows) EXPECT_FALSE(r.pass) << r.reason;
  EXPECT_NE(rows[0].reason.find("did not complete (failed): non-finite state"), std::string::npos) << rows[0].reason;
  EXPECT_NE(rows[1].reason.find("not computed"), std::string::npos) << rows[1].reason;
  EXPECT_NE(rows[2].reason.find("no column load"), std::string::npos) << rows[2].reason;
  EXPECT_EQ(rows[3].reason, "not run: needs spirals");
  EXPECT_NE(chapter11_csv(rows).find("not run: needs spirals"), std::string::npos);
  // The console has a reason whole, however long (a run's can be 600 characters; the line was cut at
  // 512 with its newline, so the next line ran on after it), then its criteria on lines of their own.
  Chapter11Case wordy = failed;
  wordy.reason = "failed at t = 1 s: " + std::string(700, 'x') + " the end";
  const std::vector<Chapter11Case> long_reason{wordy};
  const std::string text = chapter11_text(judge_chapter11(long_reason));
  EXPECT_NE(text.find(std::string(700, 'x') + " the end\n    L/V"), std::string::npos) << text;
}

// A wheel past its law's contact table (summary.json derailment.wheels[].wheel_climb_m > 0: a wheel
// climb, docs/metrics.md "Wheel climb") fails its row whatever the regime's criteria, here two that pass,
// with the wheel, its distance and first time in the reason; a car whose wheels are all within their
// tables passes with the line shown at 0 m; a car without a judged wheel (no column: the cone law) has
// no line, and a NaN (a case that did not run) is "not computed", a FAIL.
TEST(Chapter11Report, AWheelClimbFailsItsRowWhateverTheRegimeJudges) {
  const Chapter11Regime g = regime();
  const auto with_climb = [&](double front_left, double rear_right) {
    Chapter11Case c = completed(g, 0.2, 0.3, 0.9);
    for (const auto& [name, value] :
         std::vector<std::pair<std::string, double>>{{"derailment.wheel_climb_m", std::max(front_left, rear_right)},
                                                     {"derailment.front.left.wheel_climb_m", front_left},
                                                     {"derailment.front.left.wheel_climb_first_time_s", 3.25},
                                                     {"derailment.rear.right.wheel_climb_m", rear_right},
                                                     {"derailment.rear.right.wheel_climb_first_time_s", 4.5}}) {
      c.columns.push_back(name);
      c.values.push_back(value);
    }
    return c;
  };
  const std::vector<Chapter11Case> cases{with_climb(0.0, 0.0), with_climb(0.05, 0.125)};
  const std::vector<Chapter11Row> rows = judge_chapter11(cases);
  ASSERT_EQ(rows[0].results.size(), 3u);  // the regime's two, then the wheel climb's
  EXPECT_TRUE(rows[0].pass) << rows[0].reason;
  const Chapter11Result& none = rows[0].results[2];
  EXPECT_EQ(none.criterion, "wheel climb: distance past the contact table");
  EXPECT_EQ(none.worst, 0.0);
  EXPECT_TRUE(none.pass);
  EXPECT_TRUE(rows[1].results[0].pass && rows[1].results[1].pass);
  EXPECT_FALSE(rows[1].pass);
  const Chapter11Result& climb = rows[1].results[2];
  EXPECT_FALSE(climb.pass);
  EXPECT_EQ(climb.worst, 0.125);
  EXPECT_EQ(climb.column, "derailment.rear.right.wheel_climb_m");
  EXPECT_EQ(climb.time_s, 4.5);      // that wheel's own first time
  EXPECT_EQ(climb.distance_m, 22.5);  // 5 m/s x 4.5 s
  EXPECT_EQ(climb.limit.value, 0.0);
  EXPECT_TRUE(climb.limit.verified());  // our choice, said in its source
  EXPECT_EQ(climb.limit.source.rfind("choice:", 0), 0u) << climb.limit.source;
  EXPECT_EQ(rows[1].reason, "wheel climb: rear.right past its law's contact table for 0.125 m, first at t = 4.5 s");
  const std::string csv = chapter11_csv(rows);
  EXPECT_NE(csv.find("twist,loaded,5,wheel climb: distance past the contact table,m,0.125,derailment.rear.right.wheel_climb_m,"
                     "4.5,22.5,<=,0,1,1,0,0,,\"wheel climb: rear.right"),
            std::string::npos)
      << csv;
  const Chapter11Regimen regimen;
  const Json j = chapter11_json(regimen, "car", {}, rows);
  EXPECT_FALSE(j.at("pass").get<bool>());
  EXPECT_EQ(j.at("rows")[1].at("reason").get<std::string>(), rows[1].reason);
  EXPECT_EQ(j.at("rows")[1].at("criteria")[2].at("worst").get<double>(), 0.125);
  // A car without any judged wheel (no such column): no line, the row as before. A NaN: not computed.
  const std::vector<Chapter11Case> plain{completed(g, 0.2, 0.3, 0.9)};
  EXPECT_EQ(judge_chapter11(plain)[0].results.size(), 2u);
  const std::vector<Chapter11Case> unknown{with_climb(0.0, std::nan(""))};
  const std::vector<Chapter11Row> u = judge_chapter11(unknown);
  EXPECT_FALSE(u[0].pass);
  EXPECT_NE(u[0].reason.find("wheel climb: distance past the contact table: not computed"), std::string::npos) << u[0].reason;
}

// The regime's figure (chapter11_figures, docs/chapter11.md): a panel per criterion of the regime, then
// the wheel climb's, declared once (wheel_climb_criterion) and drawn as they are: the worst value against
// speed, the limit line, each point marked by its own criterion's verdict (1 pass, 0 FAIL). Here two
// speeds of one load, the second's rear right wheel 0.125 m past its table: its climb point a FAIL while
// the regime's own criteria pass. A regime whose car has no judged wheel has no such panel.
TEST(Chapter11Report, TheRegimesFigureHasAWheelClimbPanelWithItsLimitAndVerdicts) {
  const Chapter11Regime g = regime();
  auto with_climb = [&](double speed, double climbed) {
    Chapter11Case c = completed(g, 0.2, 0.3, 0.9);
    c.speed = speed;
    for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
             {"derailment.rear.right.wheel_climb_m", climbed}, {"derailment.rear.right.wheel_climb_first_time_s", 4.5}}) {
      c.columns.push_back(name);
      c.values.push_back(value);
    }
    return c;
  };
  const std::vector<Chapter11Case> cases{with_climb(5, 0.0), with_climb(10, 0.125)};
  const std::vector<Chapter11Row> rows = judge_chapter11(cases);
  const std::vector<Figure> f = chapter11_figures({&g}, rows);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, "twist.png");
  ASSERT_EQ(f[0].panels.size(), 3u);
  EXPECT_EQ(f[0].panels[0].title, "L/V");
  const Panel& climb = f[0].panels[2];
  EXPECT_EQ(climb.title, wheel_climb_criterion().name);
  EXPECT_EQ(climb.key, "derailment.*.wheel_climb_m");
  EXPECT_EQ(climb.ylabel, "m");
  ASSERT_EQ(climb.limits.size(), 1u);
  EXPECT_EQ(climb.limits[0].value, kWheelClimbLimitM);
  EXPECT_EQ(climb.limits[0].label, "limit <= 0");
  ASSERT_EQ(climb.curves.size(), 1u);
  EXPECT_EQ(climb.curves[0].title, "loaded");
  EXPECT_EQ(climb.curves[0].x, (std::vector<double>{5, 10}));
  EXPECT_EQ(climb.curves[0].y, (std::vector<double>{0.0, 0.125}));
  EXPECT_EQ(climb.curves[0].verdict, (std::vector<int>{1, 0}));
  EXPECT_EQ(f[0].panels[0].curves[0].verdict, (std::vector<int>{1, 1}));  // the regime's own: both pass
  // No judged wheel (the cone law: no column): the regime's panels only.
  const std::vector<Chapter11Case> plain{completed(g, 0.2, 0.3, 0.9)};
  const std::vector<Chapter11Row> plain_rows = judge_chapter11(plain);
  EXPECT_EQ(chapter11_figures({&g}, plain_rows)[0].panels.size(), 2u);
  // The legend in its own slot, not over the first panel, where it hid that panel's limit label
  // (drawn at the panel's left, graph 0.02): no key is set before the last plot, the legend's.
  EXPECT_TRUE(f[0].legend_slot);
  const std::string script = figure_script(f[0], "pngcairo");
  const size_t key = script.find("\nset key");  // not "unset key", which every panel has
  ASSERT_NE(key, std::string::npos) << script;
  EXPECT_EQ(script.find("\nset key center center"), key) << script;
  EXPECT_EQ(script.find("\nset key", key + 1), std::string::npos) << script;
  EXPECT_LT(script.rfind("set label 1 'limit "), key) << script;
}

TEST(Chapter11Regimen, TheShippedFileReadsAndEveryNumberHasASource) {
  const Chapter11Regimen g = read_chapter11_regimen(default_chapter11_regimen());
  EXPECT_EQ(g.regimes.size(), 10u) << g.names();
  for (const char* name : {"hunting", "twist_and_roll", "pitch_and_bounce", "yaw_and_sway", "single_bump", "constant_curving",
                           "dynamic_curving", "spiral_negotiation", "limiting_spiral", "curving_single_rail_perturbation"})
    EXPECT_NE(g.find(name), nullptr) << name;
  for (const auto& r : g.regimes) {
    for (const auto& c : r.criteria) EXPECT_FALSE(c.limit.source.empty()) << r.name << " " << c.name;
    for (const auto& [k, n] : r.perturbation) EXPECT_FALSE(n.source.empty()) << r.name << " " << k;
  }
  // The five curving regimes run on their track geometry files, which are
  // shipped beside the regimen and read (a bad one would fail every case).
  for (const char* name :
       {"constant_curving", "dynamic_curving", "spiral_negotiation", "limiting_spiral", "curving_single_rail_perturbation"}) {
    const Chapter11Regime* r = g.find(name);
    ASSERT_NE(r, nullptr) << name;
    EXPECT_TRUE(r->not_run.empty()) << name << ": " << r->not_run;
    ASSERT_FALSE(r->geometry.empty()) << name;
    Diagnostics diag;
    const std::optional<TrackGeometry> geometry = read_track_geometry(r->geometry, diag);
    ASSERT_TRUE(geometry.has_value()) << name << ": " << r->geometry;
    EXPECT_GT(geometry->max_curvature(), 0.0) << name;
  }
}

TEST(Chapter11Regimen, ANumberWithoutItsSourceIsRefusedAtItsPlace) {
  const std::filesystem::path f = std::filesystem::path(RAILCAR_TEST_TMP) / "chapter11_bad_regimen.toml";
  std::filesystem::create_directories(f.parent_path());
  std::ofstream(f) << "[[regime]]\nname = \"x\"\ngenerator = \"defect\"\nspeeds = { value = [5], source = \"s\" }\n"
                      "distance = 10.0\n";
  try {
    read_chapter11_regimen(f);
    FAIL() << "accepted";
  } catch (const DiagnosedInput& e) {
    EXPECT_NE(std::string(e.what()).find(":5:12: error: distance: every number carries its source"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace railcar
