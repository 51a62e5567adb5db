// A plugin connector law in the force kernel: the hydraulic_damper plugin below
// its blow-off force is F = C1 v, the built-in viscous damper's law; the same car
// with one or the other between carbody and lead bolster must run identically.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "car_copy.hpp"
#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/run/run.hpp"

namespace railcar {
namespace {

/// The listing car with one more connector (tests/framework/car_copy.hpp).
std::filesystem::path write_car(const std::string& name, const std::string& connector) {
  const auto dir = std::filesystem::temp_directory_path() / "railcar_plugin_connector_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".toml");
  testing::write_car_copy_with("listing_car.toml", file, connector);
  return file;
}

RunOutput run_car(const std::filesystem::path& file, const std::string& numerics, int& plugin_count) {
  LoadResult r = load_assembly(file);
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  r.spec.solver.numerics = numerics;
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  plugin_count = m->plugin_connectors.count;
  auto rail = make_rail_input(r.spec, *m);
  RunSettings s;
  s.step = r.spec.solver.step;
  s.duration = 1.0;
  return run(*m, *rail, s);
}

TEST(PluginConnector, HydraulicDamperBelowBlowOffRunsLikeTheBuiltInViscousDamper) {
  // A point no other connector uses (y = 0.3 m), so the damper has a coordinate
  // of its own and its force is summed in the same order in both cars: the runs
  // must agree exactly, not merely closely.
  const std::string common = "a = \"carbody\"\nb = \"bolster_lead\"\npoint = [5.945, 0.3, 0.72]\ndirection = \"vertical\"\n";
  const auto builtin = write_car("viscous", "[[connector]]\nname = \"extra_damper\"\ntype = \"viscous_damper\"\n" +
                                                common + "damping = 50000.0\n");
  const auto plugin = write_car("hydraulic", "[[connector]]\nname = \"extra_damper\"\ntype = \"hydraulic_damper\"\n" +
                                                 common +
                                                 "c1_rebound = 50000.0\nc2_rebound = 1000.0\nblowoff_rebound = 1e12\n"
                                                 "c1_compression = 50000.0\nc2_compression = 1000.0\n"
                                                 "blowoff_compression = 1e12\n");
  for (const char* numerics : {"listing", "exact"}) {
    int n_builtin = -1, n_plugin = -1;
    const RunOutput a = run_car(builtin, numerics, n_builtin);
    const RunOutput b = run_car(plugin, numerics, n_plugin);
    EXPECT_EQ(n_builtin, 0);
    EXPECT_EQ(n_plugin, 1);
    ASSERT_EQ(a.y.size(), b.y.size());
    for (size_t i = 0; i < a.y.size(); ++i) {
      EXPECT_EQ(a.y[i], b.y[i]) << numerics << " state " << i;
      EXPECT_EQ(a.ymax[i], b.ymax[i]) << numerics << " state " << i;
    }
  }
}

TEST(PluginConnector, TheDamperChangesTheRun) {
  // The same car without the extra damper differs: the comparison above is not vacuous.
  int n = 0;
  const auto with = write_car("viscous_only", "[[connector]]\nname = \"extra_damper\"\ntype = \"viscous_damper\"\n"
                                              "a = \"carbody\"\nb = \"bolster_lead\"\npoint = [5.945, 0.3, 0.72]\n"
                                              "direction = \"vertical\"\ndamping = 50000.0\n");
  const auto without = write_car("plain", "");
  const RunOutput a = run_car(with, "exact", n), b = run_car(without, "exact", n);
  // And both are whole cars: the carbody rests on its centreplates (it does not fall through).
  EXPECT_GT(b.y[0], -0.2);
  double diff = 0;
  for (size_t i = 0; i < a.y.size(); ++i) diff = std::max(diff, std::abs(a.y[i] - b.y[i]));
  EXPECT_GT(diff, 1e-6);
}

}  // namespace
}  // namespace railcar
