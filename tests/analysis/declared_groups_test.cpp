// The walkthrough of docs/contributing.md ("A contact that reports as a
// contact"): the reports find a law's rows by its declared report group and
// metric role, never by a connector's or a type's name. The listing car with
// its sidebearers named as ordinary pads lists them among the plates and
// sidebearers at rest, measures them as sidebearers in the run metrics and
// writes their forces to history.csv by default, and `railcar plot` draws them
// in its default sidebearer figure (summary.json's plot_channels).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/analysis/static_equilibrium.hpp"
#include "core/plotting/history_channels.hpp"
#include "core/plotting/plot_data.hpp"
#include "core/run/run_metrics.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

/// The listing car, its sidebearers named pad_<side>_<truck>, its truck files found from anywhere.
Model listing_car_with_pads() {
  std::ifstream in(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string car = replaced(text.str(), "file = \"trucks/", "file = \"" RAILCAR_ASSEMBLIES_DIR "/trucks/");
  car = replaced(car, "name = \"sidebearer_", "name = \"pad_");
  return test::assembled(load_assembly_text(car, "listing_car_pads.toml"));
}

TEST(DeclaredGroups, PadsWithOrdinaryNamesAreReportedAsSidebearers) {
  const Model m = listing_car_with_pads();
  ASSERT_EQ(m.batch(ConnectorType::sidebearer).names.front().rfind("pad_", 0), 0u);

  // The equilibrium lists them with the plates (their group), not only among every connector.
  const EquilibriumResult eq = static_equilibrium(m);
  ASSERT_TRUE(eq.found) << eq.status;
  const std::string report = equilibrium_report(m, eq);
  const size_t plates = report.find("centreplates and sidebearers:"), every = report.find("every connector at rest");
  ASSERT_NE(plates, std::string::npos);
  const std::string section = report.substr(plates, every - plates);
  for (const char* pad : {"pad_right_lead", "pad_left_lead", "pad_right_trailing", "pad_left_trailing"})
    EXPECT_NE(section.find(pad), std::string::npos) << pad << " missing from\n" << section;
  EXPECT_EQ(section.find("sidebearer_"), std::string::npos);

  // The run metrics measure them by their role: the sidebearer metrics name the pads.
  RunMetrics rm(m);
  std::vector<double> y(2 * static_cast<size_t>(m.nq), 0.0);
  Data d(m);
  d.force[static_cast<int>(ConnectorType::sidebearer)][1] = 1000.0;  // pad_left_lead in contact
  rm.record(0.01, y, d);
  const MetricsSummary s = rm.summary();
  EXPECT_EQ(s.sidebearer_force_max_at, "pad_left_lead");
  bool listed = false;
  for (const auto& [name, value] : flat_metrics(s)) listed |= name == "sidebearer.pad_left_lead.contact_time_s";
  EXPECT_TRUE(listed);

  // history.csv's default columns hold their forces (the law's default_channel).
  bool channel = false;
  for (const HistoryChannel& c : default_history_channels(m)) channel |= c.name == "force.pad_right_trailing";
  EXPECT_TRUE(channel);
}

TEST(DeclaredGroups, DefaultPlotDrawsThePadsByTheirGroup) {
  const Model m = listing_car_with_pads();
  const std::vector<HistoryChannel> written = default_history_channels(m);
  // history.csv as run writes it (two rows), with summary.json's plot_channels.
  std::string csv = "t [s]", row0 = "0", row1 = "0.01";
  for (const HistoryChannel& c : written) csv += "," + c.name + " [" + c.unit + "]", row0 += ",1", row1 += ",2";
  PlotInput in;
  in.label = "pads";
  in.history = parse_csv(csv + "\n" + row0 + "\n" + row1 + "\n");
  in.plot_channels = plot_channels(m, written);
  ASSERT_EQ(in.plot_channels.at("sidebearer").size(), 4u) << in.plot_channels.dump();
  auto sidebearer_figure = [](const std::vector<Figure>& figures) -> const Figure* {
    for (const Figure& f : figures)
      if (f.file == "history-force.sidebearer_.png") return &f;
    return nullptr;
  };
  const std::vector<Figure> figures = history_figures({in}, {});
  ASSERT_EQ(figures.size(), 4u);  // roll, bounce, wheels, sidebearers: as the listing car's
  const Figure* f = sidebearer_figure(figures);
  ASSERT_NE(f, nullptr);
  std::vector<std::string> titles;
  for (const Curve& c : f->panels.at(0).curves) titles.push_back(c.title);
  EXPECT_EQ(titles, (std::vector<std::string>{"force.pad_right_lead", "force.pad_left_lead", "force.pad_right_trailing",
                                              "force.pad_left_trailing"}));
  // The wheels are still enveloped per truck, from the declared groups.
  EXPECT_EQ(figures[2].panels.at(0).curves.size(), 2u);
  EXPECT_TRUE(figures[2].panels.at(0).curves.at(0).envelope);

  // A folder written before plot_channels: the names decide, and pads are no sidebearers.
  in.plot_channels = nullptr;
  EXPECT_EQ(sidebearer_figure(history_figures({in}, {})), nullptr);
}

}  // namespace
}  // namespace railcar
