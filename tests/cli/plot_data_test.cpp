// railcar plot's figures from CSV tables (core/plotting/plot_data.hpp), in process:
// units from the headers, one multi-panel sweep figure, the seed bands from
// sweep-stats.csv, one line per other grid value, the x axis of a one-speed
// --vary sweep, overlays with labels, explicit ranges where gnuplot would warn.
#include <gtest/gtest.h>

#include <cmath>

#include "core/util/exit_codes.hpp"
#include "core/plotting/plot_data.hpp"
#include "core/run/run_metrics.hpp"

namespace railcar {
namespace {

PlotInput sweep_input(const std::string& label, const std::string& sweep, const std::string& stats = "") {
  PlotInput in;
  in.label = label;
  in.sweep = parse_csv(sweep);
  if (!stats.empty()) in.stats = parse_csv(stats);
  return in;
}

const Panel& panel(const Figure& f, const std::string& key) {
  for (const auto& p : f.panels)
    if (p.key == key) return p;
  throw std::runtime_error("no panel " + key);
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
  // Titles in words with the unit (none for a ratio); the column is the panel's key.
  EXPECT_EQ(f.panels[0].key, "metrics.roll_abs_max_deg");
  EXPECT_EQ(f.panels[0].title, "carbody roll, largest |roll| [deg]");
  EXPECT_EQ(f.panels[0].ylabel, "carbody roll, largest |roll| [deg]");
  EXPECT_EQ(f.panels[1].ylabel, "lowest wheel load / static");
  // The AAR limit where the metric has one (the verdict's own, MetricsOptions), none elsewhere.
  EXPECT_TRUE(f.panels[0].limits.empty());
  ASSERT_EQ(f.panels[1].limits.size(), 1u);
  EXPECT_EQ(f.panels[1].limits[0].value, MetricsOptions{}.min_wheel_load_ratio);
  EXPECT_EQ(f.panels[1].limits[0].label, "AAR Chapter XI limit, 0.1");
  EXPECT_EQ(f.panels[0].xlabel, "speed [m/s]");
  ASSERT_EQ(f.panels[0].curves.size(), 1u);
  EXPECT_EQ(f.panels[0].curves[0].x, (std::vector<double>{6, 7}));
  EXPECT_EQ(f.panels[0].curves[0].y, (std::vector<double>{0.5, 0.7}));
  EXPECT_TRUE(f.panels[0].curves[0].lo.empty());  // no seeds, no band
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("set multiplot layout 1,2"), std::string::npos) << g;
  // The limit is drawn, and within the y range (0.1 below the curve's 0.6 .. 0.8).
  EXPECT_NE(g.find("0.10000000000000001 with lines dt 2 lw 2 lc rgb '#c00000' notitle"), std::string::npos) << g;
  EXPECT_NE(g.find("set label 1 'AAR Chapter XI limit, 0.1' at graph 0.02, first 0.10000000000000001"),
            std::string::npos)
      << g;
  EXPECT_NE(g.find("set yrange [0.065"), std::string::npos) << g;  // 0.1 .. 0.8, 5 % on either side
}

TEST(PlotData, ALimitOnThePanelThatCarriesTheLegendIsLabelledAtItsRightEnd) {
  // The legend sits top left on the first panel, opaque: a limit's label at the
  // left end there would be under it. The limit first (the panels keep the
  // table's order), another panel after it.
  const Figure f = sweep_figure({sweep_input("run-a",
                                             "speed [m/s],status,steps [1],metrics.roll_p2p_deg [deg],"
                                             "metrics.wheel_load_ratio_min [1],reason\n"
                                             "6,completed,10,5.5,0.8,\n7,completed,10,6.5,0.6,\n")},
                                {});
  ASSERT_EQ(f.panels.size(), 2u);
  ASSERT_EQ(f.panels[0].limits.size(), 1u);
  ASSERT_EQ(f.panels[1].limits.size(), 1u);
  const std::string g = figure_script(f, "pngcairo");
  const size_t second = g.find("set title " + std::string("'") + f.panels[1].title);
  ASSERT_NE(second, std::string::npos) << g;
  const size_t first_label = g.find("set label 1 'AAR Chapter XI limit, 6 deg' at graph 0.98, first 6 right");
  EXPECT_LT(first_label, second) << g;  // on the first panel, at the right end
  // The other panel has no legend: its label stays at the left end.
  EXPECT_NE(g.find("set label 1 'AAR Chapter XI limit, 0.1' at graph 0.02, first 0.10000000000000001", second),
            std::string::npos)
      << g;
}

TEST(PlotData, RollPeakToPeakOfTheCarAndOfEachCarbodyHasTheRollLimit) {
  for (const char* name : {"metrics.roll_p2p_deg", "metrics.carbody.carbody_front.roll_p2p_deg"}) {
    const auto l = aar_limit(name);
    ASSERT_TRUE(l) << name;
    EXPECT_EQ(l->value, MetricsOptions{}.roll_limit_deg);
    EXPECT_EQ(l->label, "AAR Chapter XI limit, 6 deg");
  }
  EXPECT_FALSE(aar_limit("metrics.roll_p2p_rad"));  // the panels are in degrees
  EXPECT_FALSE(aar_limit("metrics.bounce_p2p_m"));
  EXPECT_EQ(metric_words("metrics.carbody.carbody_front.roll_p2p_deg"), "carbody roll, peak to peak (carbody_front)");
  EXPECT_EQ(metric_words("metrics.wheel.wheel_front_right_lead.ratio_min"),
            "wheel lowest load / static (wheel_front_right_lead)");
  EXPECT_EQ(metric_words("metrics.something_new"), "metrics.something_new");  // unknown: as it is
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
  // In words, and the angle in degrees.
  EXPECT_EQ(p.ylabel, "carbody roll [deg]");
  EXPECT_EQ(figs[0].title, "carbody roll (a, b)");
  EXPECT_EQ(p.xlabel, "time t [s]");
  ASSERT_EQ(p.curves.size(), 2u);
  EXPECT_EQ(p.curves[0].title, "a: carbody.roll");
  EXPECT_EQ(p.curves[1].title, "b: carbody.roll");
  EXPECT_NEAR(p.curves[1].y[1], 0.4 * 180 / M_PI, 1e-12);
  EXPECT_THROW(history_figures({a}, {"zzz*"}), BadInput);
}

TEST(PlotData, MetricsWithoutAnyFiniteValueAreLeftOutAndNamed) {
  const Figure f = sweep_figure({sweep_input("s",
                                             "speed [m/s],status,metrics.roll_abs_max_deg [deg],"
                                             "metrics.wheel_load_ratio_min [1],reason\n6,completed,0.5,nan,\n"
                                             "7,completed,0.6,nan,\n")},
                                {});
  ASSERT_EQ(f.panels.size(), 1u);
  EXPECT_NE(f.note.find("no finite value: lowest wheel load / static"), std::string::npos) << f.note;
}

TEST(PlotData, WheelForcesAreOneEnvelopePerTruck) {
  PlotInput a;
  a.label = "a";
  a.history = parse_csv(
      "t [s],force.wheel_front_right_lead [N],force.wheel_front_left_lead [N],force.wheel_rear_right_lead [N],"
      "force.wheel_rear_left_lead [N],force.wheel_front_right_trailing [N],force.wheel_front_left_trailing [N],"
      "force.wheel_rear_right_trailing [N],force.wheel_rear_left_trailing [N]\n"
      "0,1000,2000,3000,4000,10000,20000,30000,40000\n0.01,4000,3000,2000,nan,50000,60000,70000,80000\n");
  const auto figs = history_figures({a}, {});
  ASSERT_EQ(figs.size(), 1u);  // the default patterns this history has
  EXPECT_EQ(figs[0].title, "wheel/rail forces, envelope per truck (a)");
  const Panel& p = figs[0].panels[0];
  ASSERT_EQ(p.curves.size(), 2u);
  EXPECT_EQ(p.curves[0].title, "lead truck, lowest to highest of 4 wheels");
  EXPECT_EQ(p.curves[1].title, "trailing truck, lowest to highest of 4 wheels");
  EXPECT_TRUE(p.curves[0].envelope);
  EXPECT_EQ(p.ylabel, "wheel/rail forces [kN]");
  EXPECT_EQ(p.curves[0].lo, (std::vector<double>{1, 2}));  // in kN; a NaN wheel is left out of its row
  EXPECT_EQ(p.curves[0].hi, (std::vector<double>{4, 4}));
  EXPECT_EQ(p.curves[1].lo, (std::vector<double>{10, 50}));
  EXPECT_EQ(p.curves[1].hi, (std::vector<double>{40, 80}));
  const std::string g = figure_script(figs[0], "pngcairo");
  EXPECT_NE(g.find("'c0.dat' using 1:3:4 with filledcurves fs transparent solid 0.3 noborder lc 1 title "
                   "'lead truck, lowest to highest of 4 wheels'"),
            std::string::npos)
      << g;
  // Two wheels are still two lines.
  PlotInput two;
  two.label = "two";
  two.history = parse_csv("t [s],force.wheel_front_right_lead [N],force.wheel_front_left_lead [N]\n0,1,2\n0.01,3,4\n");
  const auto f2 = history_figures({two}, {"force.wheel*"});
  ASSERT_EQ(f2[0].panels[0].curves.size(), 2u);
  EXPECT_FALSE(f2[0].panels[0].curves[0].envelope);
}

TEST(PlotData, APsdIsDrawnOnLogarithmicAxesWithoutItsZeroBin) {
  const Figure f = psd_figure(parse_csv("f [Hz],carbody.vertical [m^2/Hz]\n0,0\n0.5,1e-6\n1,0\n1.5,1e-4\n"), "run");
  EXPECT_EQ(f.file, "psd.png");
  ASSERT_EQ(f.panels.size(), 1u);
  const Panel& p = f.panels[0];
  EXPECT_TRUE(p.log_y);
  EXPECT_EQ(p.ylabel, "power spectral density [m^2/Hz]");
  EXPECT_EQ(p.curves[0].x, (std::vector<double>{0.5, 1, 1.5}));
  EXPECT_TRUE(std::isnan(p.curves[0].y[1]));  // a zero has no logarithm: not drawn
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("set logscale y\nset format y '%.0e'\nset logscale x\nset xrange [0.5:1.5]"), std::string::npos) << g;
  EXPECT_NE(g.find("set yrange [9.9999999999999995e-07:0.0001]"), std::string::npos) << g;
}

// `railcar plot` of a `stability --out` folder (docs/cli.md "plot"): stability.csv's least-damped mode,
// its damping ratio with the zero line and its frequency against speed, the linear critical speed of
// critical.csv marked on both panels; without a crossing (NaN) no mark, and the title says so.
TEST(PlotData, AStabilityFolderIsTheLeastDampedModeAgainstSpeedWithTheCriticalSpeedMarked) {
  const CsvTable stability = parse_csv(
      "speed [m/s],least_damped.damping_ratio [1],least_damped.frequency [Hz],least_damped.real [1/s],"
      "least_damped.wavelength [m],least_damped.name\n"
      "20,0.08,1.5,-0.75,13.3,\"wheelset lateral, yaw\"\n40,0.02,2.9,-0.36,13.8,\"wheelset lateral, yaw\"\n"
      "60,-0.01,4.4,0.28,13.6,\"wheelset lateral, yaw\"\n");
  const CsvTable critical = parse_csv(
      "critical_speed [m/s],frequency [Hz],wavelength [m],dof,amplitude [1],phase [deg]\n"
      "53.25,3.9,13.65,wheelset.lateral,1,0\n53.25,3.9,13.65,wheelset.yaw,0.07,-90\n");
  const Figure f = stability_figure(stability, critical, "lin");
  EXPECT_EQ(f.file, "stability.png");
  EXPECT_EQ(f.title, "linear stability: lin (dotted line: the linear critical speed, 53.25 m/s)");
  ASSERT_EQ(f.panels.size(), 2u);
  const Panel& zeta = panel(f, "least_damped.damping_ratio");
  const Panel& freq = panel(f, "least_damped.frequency");
  EXPECT_EQ(zeta.ylabel, "damping ratio [1]");
  EXPECT_EQ(freq.ylabel, "frequency [Hz]");
  EXPECT_EQ(zeta.xlabel, "speed [m/s]");
  ASSERT_EQ(zeta.curves.size(), 1u);
  EXPECT_EQ(zeta.curves[0].x, (std::vector<double>{20, 40, 60}));
  EXPECT_EQ(zeta.curves[0].y, (std::vector<double>{0.08, 0.02, -0.01}));
  EXPECT_EQ(freq.curves[0].y, (std::vector<double>{1.5, 2.9, 4.4}));
  ASSERT_EQ(zeta.limits.size(), 1u);  // the zero line on the damping ratio only
  EXPECT_EQ(zeta.limits[0].value, 0.0);
  EXPECT_TRUE(freq.limits.empty());
  for (const Panel* p : {&zeta, &freq}) {
    ASSERT_EQ(p->x_marks.size(), 1u);
    EXPECT_EQ(p->x_marks[0].value, 53.25);
    EXPECT_EQ(p->x_marks[0].label, "");  // named in the title: a label would cover a curve
  }
  EXPECT_TRUE(zeta.curves[0].title.empty());  // one curve, named by the panel: no legend over the data
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("set arrow 1 from first 53.25, graph 0 to first 53.25, graph 1 nohead"), std::string::npos) << g;
  EXPECT_EQ(g.find("\nset key"), std::string::npos) << g;
  EXPECT_NE(g.find("using 1:2 with linespoints pt 7 ps 0.6 lw 2 lc 1 notitle"), std::string::npos) << g;
  EXPECT_NE(g.find("0 with lines dt 2 lw 2 lc rgb '#c00000' notitle"), std::string::npos) << g;  // zero damping
  EXPECT_NE(g.find("unset arrow"), std::string::npos) << g;
  // No crossing in the scan: NaN in critical.csv (or no critical.csv), no mark.
  const Figure none = stability_figure(stability, parse_csv("critical_speed [m/s],frequency [Hz]\nNaN,NaN\n"), "lin");
  EXPECT_TRUE(none.panels[0].x_marks.empty());
  EXPECT_NE(none.title.find("no linear critical speed"), std::string::npos) << none.title;
  EXPECT_EQ(figure_script(none, "pngcairo").find("set arrow"), std::string::npos);
  EXPECT_TRUE(stability_figure(stability, CsvTable{}, "lin").panels[1].x_marks.empty());
}

// A mark beyond the data's x range widens it (the mark is the point), and the verdict marks of a
// curve are its data's columns 6 and 7 (y where it passes, where it fails), named 'pass' and 'FAIL'
// once in the legend; a curve without verdicts keeps its five columns.
TEST(PlotData, VerticalMarksAreWithinTheRangeAndVerdictsAreMarkedOverTheirPoints) {
  Figure f;
  f.file = "x.png";
  Panel p;
  p.key = "k";
  p.points = true;
  Curve a;
  a.title = "loaded";
  a.x = {10, 20, 30};
  a.y = {0.0, 0.5, std::nan("")};
  a.verdict = {1, 0, -1};
  Curve b;
  b.title = "empty";
  b.colour = 2;
  b.x = {10, 20};
  b.y = {0.25, 0.75};
  b.verdict = {1, 1};
  p.curves = {a, b};
  p.x_marks.push_back({40.0, "beyond"});  // right of the data: its text on the left of the line
  f.panels = {p};
  const auto data = figure_data(f);
  ASSERT_EQ(data.size(), 2u);
  EXPECT_EQ(data[0].second, "10 0 NaN NaN NaN 0 NaN\n20 0.5 NaN NaN NaN NaN 0.5\n30 NaN NaN NaN NaN NaN NaN\n");
  const std::string g = figure_script(f, "pngcairo");
  EXPECT_NE(g.find("set xrange [8.5:41.5]"), std::string::npos) << g;  // 10 .. 40, 5 % either side
  EXPECT_NE(g.find("set label 1 'beyond' at first 40, graph 0.93 right offset -0.6,0"), std::string::npos) << g;
  EXPECT_NE(g.find("'c0.dat' using 1:6 with points pt 6 ps 1.6 lw 2 lc rgb '#008000' notitle"), std::string::npos) << g;
  EXPECT_NE(g.find("'c0.dat' using 1:7 with points pt 2 ps 2 lw 3 lc rgb '#c00000' notitle"), std::string::npos) << g;
  EXPECT_NE(g.find("'c1.dat' using 1:7 with points pt 2 ps 2 lw 3 lc rgb '#c00000' notitle"), std::string::npos) << g;
  // The legend names each mark once, as a point of nothing (shown even where the panel has no FAIL).
  EXPECT_NE(g.find("NaN with points pt 6 ps 1.6 lw 2 lc rgb '#008000' title 'pass', NaN with points pt 2 ps 2 lw 3 "
                   "lc rgb '#c00000' title 'FAIL'"),
            std::string::npos)
      << g;
  f.panels[0].curves[0].verdict.clear();
  EXPECT_EQ(figure_data(f)[0].second, "10 0 NaN NaN NaN\n20 0.5 NaN NaN NaN\n30 NaN NaN NaN NaN\n");
}

}  // namespace
}  // namespace railcar
