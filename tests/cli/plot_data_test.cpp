// railcar plot's figures from CSV tables (core/app/plot_data.hpp), in process:
// units from the headers, one multi-panel sweep figure, the seed bands from
// sweep-stats.csv, one line per other grid value, the x axis of a one-speed
// --vary sweep, overlays with labels, explicit ranges where gnuplot would warn.
#include <gtest/gtest.h>

#include <cmath>

#include "core/app/exit_codes.hpp"
#include "core/app/plot_data.hpp"

namespace railcar {
namespace {

PlotInput sweep_input(const std::string& label, const std::string& sweep, const std::string& stats = "") {
  PlotInput in;
  in.label = label;
  in.sweep = parse_csv(sweep);
  if (!stats.empty()) in.stats = parse_csv(stats);
  return in;
}

const Panel& panel(const Figure& f, const std::string& title) {
  for (const auto& p : f.panels)
    if (p.title == title) return p;
  throw std::runtime_error("no panel " + title);
}

TEST(PlotData, ASweepIsOneFigureOfTheKeyMetricsWithTheirUnits) {
  const Figure f = sweep_figure({sweep_input("run-a",
                                             "speed [m/s],status,steps [1],metrics.roll_abs_max_deg [deg],"
                                             "metrics.roll_abs_max_time_s [s],metrics.wheel_load_ratio_min [1],reason\n"
                                             "6,completed,10,0.5,1.2,0.8,\n7,completed,10,0.7,1.5,0.6,\n")},
                                {});
  EXPECT_EQ(f.file, "sweep.png");
  // The key metrics the table has, not the time of the maximum nor the step count.
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].title, "metrics.roll_abs_max_deg");
  EXPECT_EQ(f.panels[0].ylabel, "metrics.roll_abs_max_deg [deg]");
  EXPECT_EQ(f.panels[1].ylabel, "metrics.wheel_load_ratio_min [1]");
  EXPECT_EQ(f.panels[0].xlabel, "speed [m/s]");
  ASSERT_EQ(f.panels[0].curves.size(), 1u);
  EXPECT_EQ(f.panels[0].curves[0].x, (std::vector<double>{6, 7}));
  EXPECT_EQ(f.panels[0].curves[0].y, (std::vector<double>{0.5, 0.7}));
  EXPECT_TRUE(f.panels[0].curves[0].lo.empty());  // no seeds, no band
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("set multiplot layout 1,2"), std::string::npos) << g;
}

TEST(PlotData, SeedStatisticsGiveTheMedianTheMeanAndTheBand) {
  const std::string sweep =
      "speed [m/s],seed,status,metrics.roll_p2p_deg [deg],reason\n"
      "6,1,completed,1,\n6,2,completed,2,\n6,3,completed,4,\n7,1,completed,2,\n7,2,completed,3,\n7,3,completed,9,\n";
  const std::string stats =
      "speed [m/s],seeds [1],completed [1],metrics.roll_p2p_deg.mean [deg],metrics.roll_p2p_deg.sd [deg],"
      "metrics.roll_p2p_deg.p5 [deg],metrics.roll_p2p_deg.p50 [deg],metrics.roll_p2p_deg.p95 [deg]\n"
      "6,3,3,2.3333,1.5,1.1,2,3.8\n7,3,3,4.6667,3.8,2.1,3,8.4\n";
  const Figure f = sweep_figure({sweep_input("s", sweep, stats)}, {});
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_EQ(f.panels[0].curves.size(), 1u);  // one line over the seeds, not one per seed
  const Curve& c = f.panels[0].curves[0];
  EXPECT_EQ(c.y, (std::vector<double>{2, 3}));      // p50
  EXPECT_EQ(c.lo, (std::vector<double>{1.1, 2.1}));  // p5
  EXPECT_EQ(c.hi, (std::vector<double>{3.8, 8.4}));  // p95
  EXPECT_EQ(c.y2, (std::vector<double>{2.3333, 4.6667}));  // mean
  EXPECT_NE(f.note.find("median over 3 track seeds"), std::string::npos) << f.note;
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("using 1:3:4 with filledcurves"), std::string::npos) << g;
  EXPECT_NE(g.find("using 1:5 with lines dt 2"), std::string::npos) << g;
}

TEST(PlotData, AGridSweepHasOneLinePerOtherGridValue) {
  // --load-case and --vary: speed on x, one line per (load case, FRICTV).
  std::string sweep = "speed [m/s],load_case,truck.lead.parameters.FRICTV,status,metrics.roll_abs_max_deg [deg],reason\n";
  for (const char* lc : {"empty", "loaded"})
    for (const char* fr : {"20000", "60000"})
      for (const char* v : {"6", "8", "7"}) sweep += std::string(v) + "," + lc + "," + fr + ",completed,0.5,\n";
  const Figure f = sweep_figure({sweep_input("grid", sweep)}, {});
  const Panel& p = panel(f, "metrics.roll_abs_max_deg");
  ASSERT_EQ(p.curves.size(), 4u);
  EXPECT_EQ(p.curves[0].title, "load_case=empty FRICTV=20000");
  EXPECT_EQ(p.curves[3].title, "load_case=loaded FRICTV=60000");
  EXPECT_EQ(p.curves[1].x, (std::vector<double>{6, 7, 8}));  // sorted by x
  EXPECT_NE(p.curves[0].colour, p.curves[1].colour);
}

TEST(PlotData, AOneSpeedVarySweepIsDrawnAgainstTheVariedKey) {
  const std::string sweep =
      "speed [m/s],truck.lead.parameters.FRICTV,status,metrics.roll_abs_max_deg [deg],reason\n"
      "7,60000,completed,0.3,\n7,20000,completed,0.9,\n7,40000,completed,0.5,\n";
  const Figure f = sweep_figure({sweep_input("frict", sweep)}, {});
  const Panel& p = panel(f, "metrics.roll_abs_max_deg");
  EXPECT_EQ(p.xlabel, "truck.lead.parameters.FRICTV");
  ASSERT_EQ(p.curves.size(), 1u);
  EXPECT_EQ(p.curves[0].x, (std::vector<double>{20000, 40000, 60000}));
  EXPECT_EQ(p.curves[0].y, (std::vector<double>{0.9, 0.5, 0.3}));
}

TEST(PlotData, SeveralSweepsAreOverlaidWithTheirLabels) {
  const std::string a = "speed [m/s],status,metrics.roll_abs_max_deg [deg],reason\n6,completed,0.5,\n7,completed,0.6,\n";
  const std::string b = "speed [m/s],status,metrics.roll_abs_max_deg [deg],reason\n6,completed,0.4,\n7,completed,0.3,\n";
  const Figure f = sweep_figure({sweep_input("with dampers", a), sweep_input("without", b)}, {});
  const Panel& p = panel(f, "metrics.roll_abs_max_deg");
  ASSERT_EQ(p.curves.size(), 2u);
  EXPECT_EQ(p.curves[0].title, "with dampers");
  EXPECT_EQ(p.curves[1].title, "without");
  EXPECT_EQ(p.curves[1].y, (std::vector<double>{0.4, 0.3}));
  EXPECT_NE(figure_script(f, "png").find("title 'without'"), std::string::npos);
  // Against different variables they cannot share an axis.
  const std::string c = "speed [m/s],parameters.MC,status,metrics.roll_abs_max_deg [deg],reason\n"
                        "7,1,completed,0.5,\n7,2,completed,0.6,\n";
  EXPECT_THROW(sweep_figure({sweep_input("a", a), sweep_input("c", c)}, {}), BadInput);
}

TEST(PlotData, AConstantColumnAndASingleSpeedGetExplicitRanges) {
  // gnuplot warns "empty y range" (and "empty x range") and widens it itself: the script sets one.
  const Figure f = sweep_figure(
      {sweep_input("one", "speed [m/s],status,metrics.roll_abs_max_deg [deg],reason\n7,completed,0.5,\n")}, {});
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("set xrange [6.2999999999999998:7.7000000000000002]"), std::string::npos) << g;
  EXPECT_NE(g.find("set yrange [0.45000000000000001:0.55000000000000004]"), std::string::npos) << g;
}

TEST(PlotData, HistoryPatternsMatchNamesWithoutUnitsAndTheAxisGetsThem) {
  PlotInput a, b;
  a.label = "a";
  b.label = "b";
  a.history = parse_csv("t [s],carbody.roll [rad],force.wheel_x [N]\n0,0.1,5\n0.01,0.2,6\n");
  b.history = parse_csv("t [s],carbody.roll [rad],force.wheel_x [N]\n0,0.3,5\n0.01,0.4,6\n");
  const auto figs = history_figures({a, b}, {"carbody.roll"});
  ASSERT_EQ(figs.size(), 1u);
  EXPECT_EQ(figs[0].file, "history-carbody.roll.png");
  const Panel& p = figs[0].panels[0];
  EXPECT_EQ(p.ylabel, "carbody.roll [rad]");
  EXPECT_EQ(p.xlabel, "time t [s]");
  ASSERT_EQ(p.curves.size(), 2u);
  EXPECT_EQ(p.curves[0].title, "a: carbody.roll");
  EXPECT_EQ(p.curves[1].title, "b: carbody.roll");
  EXPECT_THROW(history_figures({a}, {"zzz*"}), BadInput);
}

TEST(PlotData, MetricsWithoutAnyFiniteValueAreLeftOutAndNamed) {
  const Figure f = sweep_figure({sweep_input("s",
                                             "speed [m/s],status,metrics.roll_abs_max_deg [deg],"
                                             "metrics.wheel_load_ratio_min [1],reason\n6,completed,0.5,nan,\n"
                                             "7,completed,0.6,nan,\n")},
                                {});
  ASSERT_EQ(f.panels.size(), 1u);
  EXPECT_NE(f.note.find("no finite value: metrics.wheel_load_ratio_min"), std::string::npos) << f.note;
}

}  // namespace
}  // namespace railcar
