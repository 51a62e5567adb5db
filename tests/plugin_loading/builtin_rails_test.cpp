// The one rail registry (issue 24, item 4): the built-in rails register in
// every PluginRegistry beside the generators of the plugins it loads; `[rail]
// type` is looked up there, by the loader and by the run, so that a rail
// registered there is selected with no other change, and it gets the run's
// inputs, the listing's axle layout among them, through RailRun.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/rail/reference_tracks.hpp"

namespace railcar {
namespace {

TEST(BuiltinRails, EveryRegistryHasThemBesideThePluginsGeneratorsWithWhatTheyDeclare) {
  PluginRegistry r({RAILCAR_TEST_PLUGIN_DIR});
  EXPECT_EQ(r.rail_names(), (std::vector<std::string>{"listing_random", "harmonic", "flat"}));
  const BuiltinRail* flat = r.find_rail("flat");
  ASSERT_TRUE(flat);
  EXPECT_FALSE(flat->needs_axles);
  EXPECT_TRUE(flat->level);
  for (const char* name : {"listing_random", "harmonic"}) {
    const BuiltinRail* b = r.find_rail(name);
    ASSERT_TRUE(b) << name;
    EXPECT_TRUE(b->needs_axles) << name;
    EXPECT_FALSE(b->level) << name;
  }
  EXPECT_EQ(r.find_rail("term_random"), nullptr);  // a plugin's generator is no type
  // `type = "harmonic"` and `generator = "harmonic"` are two entries of the one registry.
  r.load("harmonic");
  ASSERT_TRUE(r.find_generator("harmonic"));
  EXPECT_TRUE(r.find_rail("harmonic"));
  try {
    r.add_rail({"flat", false, true, flat->make});
    ADD_FAILURE() << "a second 'flat' was registered";
  } catch (const PluginError& e) {
    EXPECT_STREQ(e.what(), "built-in rail 'flat' is registered twice");
  }
}

// What the test rail below was given, and its height.
std::optional<RailRun> given;
constexpr double kRise = 0.004;

class RaisedRail : public RailInput {
 public:
  explicit RaisedRail(int channels) : channels_(channels) {}
  void update(double, bool, double* z, double* zd) override {
    for (int c = 0; c < channels_; ++c) z[c] = kRise, zd[c] = 0.0;
  }

 private:
  int channels_;
};

std::unique_ptr<RailInput> make_raised(const RailSpec&, const RailRun& run) {
  given = run;
  return std::make_unique<RaisedRail>(run.rail_channels);
}

TEST(BuiltinRails, ARailRegisteredInTheRegistryIsWhatTypeSelectsWithTheRunsInputs) {
  plugin_registry().add_rail({"test_raised", true, false, &make_raised});
  LoadOptions o;
  o.sets = {"rail.type=\"test_raised\"", "solver.duration=2.5"};
  LoadResult r = load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  ASSERT_EQ(r.spec.rail.type, "test_raised");
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  const auto rail = make_rail_input(r.spec, *m);
  std::vector<double> z(static_cast<size_t>(m->rail_channels)), zd(z.size());
  rail->update(0.0, true, z.data(), zd.data());
  for (double h : z) EXPECT_EQ(h, kRise);
  ASSERT_TRUE(given);
  EXPECT_EQ(given->speed, 7.0);
  EXPECT_EQ(given->step, 1e-4);
  EXPECT_EQ(given->duration, 2.5);
  EXPECT_EQ(given->axle_x, m->axle_x);
  EXPECT_EQ(given->rail_channels, 8);
  EXPECT_EQ(given->start_distance, m->axle_x.front() - m->axle_x.back());
  // The listing car's layout: LS = 1.78 m (its trucks' wheelbase), LCEN = 11.89 m.
  const auto trucks = given->listing_trucks();
  ASSERT_TRUE(trucks);
  EXPECT_NEAR(trucks->axle_spacing, 1.78, 1e-12);
  EXPECT_NEAR(trucks->truck_centres, 11.89, 1e-12);
  // Any other layout: none (three axles; four of two wheelbases).
  RailRun other;
  other.axle_x = {7.0, 5.0, -5.0};
  EXPECT_FALSE(other.listing_trucks());
  other.axle_x = {7.0, 5.0, -5.0, -8.0};
  EXPECT_FALSE(other.listing_trucks());
  other.axle_x = {7.0, 5.0, -5.0, -7.0};
  EXPECT_TRUE(other.listing_trucks());
}

TEST(BuiltinRails, AnUnknownTypeNamesTheKeyTheBuiltInRailsAndTheLoadedGenerators) {
  // As `railcar run` reports it (tests/cli/run_test.cpp: exit status 2).
  LoadOptions o;
  o.sets = {"rail.type=\"fra_psd\""};
  plugin_registry().load(RAILCAR_TEST_PLUGIN_DIR "/fra_psd.so");
  LoadResult r = load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", o);
  ASSERT_FALSE(r.ok());
  const std::string text = r.diagnostics.text();
  EXPECT_NE(text.find("--set:1:11: error: rail: key 'type': 'fra_psd' is not one of listing_random, harmonic, flat"),
            std::string::npos) << text;
  EXPECT_NE(text.find("(plugin track generators: generator = \"NAME\"; loaded: "), std::string::npos) << text;
  EXPECT_NE(text.find("fra_psd"), text.rfind("fra_psd")) << text;  // named again among the loaded ones
}

}  // namespace
}  // namespace railcar
