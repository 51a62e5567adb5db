// Plugin loading (issue 4, "Checks: Loading"): every way a plugin library can be
// wrong gives a PluginError naming the file, and `railcar run` turns it into a
// message and exit status 2 (a load error), never a crash; the shipped plugins load and
// provide what they say; a plugin connector law is validated like a built-in.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/loader/toml_loader.hpp"
#include "core/plugins/plugin_connectors.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "hydraulic_damper/hydraulic_damper.hpp"
#include "tests/cli/command.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

const std::string kBad = RAILCAR_BAD_PLUGIN_DIR;
const std::string kShipped = RAILCAR_TEST_PLUGIN_DIR;
const std::string kListingCar = RAILCAR_ASSEMBLIES_DIR "/listing_car.toml";

/// A registry that sees only the given folders (not the user's RAILCAR_PLUGIN_PATH).
PluginRegistry registry(std::vector<fs::path> dirs = {kShipped, kBad}) { return PluginRegistry(std::move(dirs)); }

std::string load_error(PluginRegistry& r, const std::string& what) {
  try {
    r.load(what);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Command {
  bool exited = false;  // false: killed by a signal (a crash)
  int status = -1;
  std::string err;
};

/// Runs the railcar command with `args` (an argument vector, no shell) and,
/// for it only, RAILCAR_PLUGIN_PATH = `plugin_path`.
Command railcar(const std::vector<std::string>& args, const std::string& plugin_path = kBad) {
  // One folder per test process: ctest -j runs the tests of this executable in parallel.
  const fs::path dir = fs::path(RAILCAR_TEST_TMP) / ("command." + std::to_string(getpid()));
  fs::create_directories(dir);
  const cli_test::Result r = cli_test::railcar(args, dir, "", {"RAILCAR_PLUGIN_PATH=" + plugin_path});
  Command c;
  c.exited = r.status >= 0;  // -1: a signal ended it (or it never started)
  c.status = r.status;
  c.err = r.err;
  return c;
}

/// The words of `args` joined by spaces (for a failure message).
std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

/// A car file: the listing car for 0.01 s plus `extra` TOML.
std::string car_file(const std::string& name, const std::string& extra) {
  fs::create_directories(RAILCAR_TEST_TMP);
  const std::string path = std::string(RAILCAR_TEST_TMP) + "/" + name + ".toml";
  std::ofstream(path) << "extends = \"" RAILCAR_ASSEMBLIES_DIR "/listing_car.toml\"\n"
                      << "[solver]\nduration = 0.01\n"
                      << extra;
  return path;
}

// ---- The registry: each failure names the file and what is wrong.

TEST(PluginLoading, MissingLibraryNamesItAndTheSearchPath) {
  auto r = registry();
  EXPECT_EQ(load_error(r, "no_such_plugin"),
            "plugin library 'no_such_plugin' not found: no no_such_plugin.so or libno_such_plugin.so in " + kShipped +
                ", " + kBad + " (set RAILCAR_PLUGIN_PATH or give a path)");
  EXPECT_EQ(load_error(r, "/nowhere/libx.so"), "plugin library '/nowhere/libx.so': no such file");
}

TEST(PluginLoading, LibraryWithoutTheAliasIsNotAPlugin) {
  auto r = registry();
  EXPECT_EQ(load_error(r, "no_alias"), "plugin library '" + kBad +
                                           "/no_alias.so': not a railcar plugin (it exports no "
                                           "'railcar_plugin_abi_version'; build it with RAILCAR_PLUGIN, docs/plugins.md)");
}

TEST(PluginLoading, AFileThatIsNoLibraryIsRailcarsMessageNotTheLoadersErrno) {
  // Issue 23: boost::dll's "Bad file descriptor" reached the user for a text file named as a plugin.
  fs::create_directories(RAILCAR_TEST_TMP);
  const std::string text = std::string(RAILCAR_TEST_TMP) + "/not_a_library." + std::to_string(getpid()) + ".so";
  std::ofstream(text) << "not a shared library\n";
  auto r = registry();
  const std::string err = load_error(r, text), shown = fs::weakly_canonical(text).string();
  fs::remove(text);
  EXPECT_EQ(err, "plugin library '" + shown +
                     "': cannot load: not a shared library (no ELF header; a plugin is a .so built with RAILCAR_PLUGIN, "
                     "docs/plugins.md)");
}

TEST(PluginLoading, AbiMismatchNamesTheFileAndBothVersionsBeforeCallingAnything) {
  // bad_abi's manifest aborts the process if called: passing means it was not.
  auto r = registry();
  EXPECT_EQ(load_error(r, "bad_abi"), "plugin library '" + kBad +
                                          "/bad_abi.so': plugin ABI version 999, but this railcar needs ABI version " +
                                          std::to_string(plugin::kAbiVersion) + " (rebuild the plugin against this railcar)");
}

// ABI 6 added a virtual function to RailProfile (sample_lane_rows), as ABI 5
// did (sample_lanes): a plugin built against ABI 5 has the old table of
// virtual functions and is refused.
TEST(PluginLoading, APluginOfThePreviousAbiIsRefused) {
  static_assert(plugin::kAbiVersion == 6);
  auto r = registry();
  EXPECT_EQ(load_error(r, "old_abi"), "plugin library '" + kBad +
                                          "/old_abi.so': plugin ABI version 5, but this railcar needs ABI version 6 "
                                          "(rebuild the plugin against this railcar)");
}

TEST(PluginLoading, DuplicateGeneratorNameNamesBothPlugins) {
  auto r = registry();
  EXPECT_EQ(r.load("dup_a"), kBad + "/dup_a.so");
  EXPECT_EQ(load_error(r, "dup_b"), "plugin 'dup_b' 0.1 (" + kBad +
                                        "/dup_b.so): track generator 'dup' collides with track generator 'dup' "
                                        "(plugin 'dup_a' 0.1, " + kBad + "/dup_a.so)");
  // The first one stays; the refused library registered nothing.
  ASSERT_NE(r.find_generator("dup"), nullptr);
  EXPECT_EQ(r.find_generator("dup")->library, kBad + "/dup_a.so");
  EXPECT_EQ(r.generator_names(), std::vector<std::string>{"dup"});
  // Loading the same file again (by path) is not a collision.
  EXPECT_NO_THROW(r.load(kBad + "/dup_a.so"));
}

TEST(PluginLoading, NameOfABuiltInComponentIsRefused) {
  auto r = registry();
  EXPECT_EQ(load_error(r, "clash_builtin"),
            "plugin 'clash_builtin' 0.1 (" + kBad +
                "/clash_builtin.so): connector law 'linear_spring' collides with the built-in component type "
                "'linear_spring' (components/registry.cpp)");
}

TEST(PluginLoading, DeclaredSizesAndSchemasAreCheckedAtLoadNamingThePlugin) {
  auto r = registry();
  const std::string who = "plugin 'bad_schema' 0.1 (" + kBad + "/bad_schema_";
  const std::string law = ".so): connector law 'bad_schema_law'";
  EXPECT_EQ(load_error(r, "bad_schema_1"), who + "1" + law + " declares memory_slots = 2000000000, outside [0, 64]");
  EXPECT_EQ(load_error(r, "bad_schema_2"),
            who + "2" + law + ": parameter 'stiffness' has the default 2e+09, outside its own range [0, 1e+09]");
  EXPECT_EQ(load_error(r, "bad_schema_3"),
            who + "3" + law + ": parameter 'stiffness' has the range [0, nan] (NaN or min > max)");
  EXPECT_EQ(load_error(r, "bad_schema_4"), who + "4" + law + ": parameter key 'stiffness' is declared twice");
  EXPECT_EQ(load_error(r, "bad_schema_5"),
            who + "5" + law + ": parameter key 'point' is reserved (a structural key of its table)");
  EXPECT_EQ(r.find_connector_law("bad_schema_law"), nullptr);  // nothing of a refused plugin is registered
}

TEST(PluginLoading, ExceptionsFromPluginCodeAreReportedNamingThePlugin) {
  auto r = registry();
  EXPECT_EQ(load_error(r, "throwing_manifest"),
            "plugin library '" + kBad + "/throwing_manifest.so': manifest: manifest exploded on purpose");
  const PluginTrackGenerator* g = r.generator("throwing_generator");
  ASSERT_NE(g, nullptr);
  const std::string who = "track generator 'throwing_generator' (plugin 'throwing_generator' 0.1, " + kBad +
                          "/throwing_generator.so)";
  for (double kind : {0.0, 1.0}) {
    ParameterValues v;
    v.numbers["kind"] = kind;
    try {
      g->make(v, {});
      ADD_FAILURE() << "no exception";
    } catch (const PluginError& e) {
      EXPECT_EQ(e.what(), who + (kind == 0 ? ": generator exploded on purpose"
                                           : ": threw an exception that is not a std::exception"));
    }
  }
}

TEST(PluginLoading, ShippedPluginsProvideTheirGeneratorsAndLaw) {
  auto r = registry({kShipped});
  for (const std::string name : {"term_random", "fra_psd", "harmonic", "measured", "defect"}) {
    const PluginTrackGenerator* g = r.generator(name);  // loaded by name on demand
    ASSERT_NE(g, nullptr) << name;
    EXPECT_EQ(g->library, kShipped + "/" + name + ".so");
    EXPECT_EQ(g->schema.type, name);
    EXPECT_EQ(g->schema.kind, ComponentKind::track_generator);
  }
  ASSERT_NE(r.connector_law("hydraulic_damper"), nullptr);
  EXPECT_EQ(r.generator("hydraulic_damper"), nullptr);  // it provides a law, not a generator
  EXPECT_EQ(r.generator("no_such_generator"), nullptr);
}

// ---- The hydraulic damper through its manifest.

TEST(PluginConnectorLaw, HydraulicDamperLawEvaluatesThroughTheManifestAsTheLibraryFunction) {
  auto r = registry({kShipped});
  const PluginConnectorLaw* l = r.connector_law("hydraulic_damper");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->law->memory_slots, 0);
  ASSERT_EQ(l->schema.parameters.size(), 6u);
  EXPECT_EQ(l->schema.parameters[0].key, "c1_rebound");
  EXPECT_EQ(l->schema.parameters[5].key, "blowoff_compression");
  // Asymmetric: rebound C1 = 2e4, C2 = 5e3, Fb = 3e3; compression 1e4, 2e3, 1.5e3.
  const std::vector<double> p = {2e4, 5e3, 3e3, 1e4, 2e3, 1.5e3};
  const auto o = hydraulic_damper::HydraulicDamperOptions{2e4, 5e3, 3e3, 1e4, 2e3, 1.5e3};
  for (double v : {-0.5, -0.15, -0.1, 0.0, 0.1, 0.15, 0.5}) {
    // Same function, same numbers: equal bit for bit.
    EXPECT_EQ(l->law->force(p.data(), 0.0, v, nullptr), hydraulic_damper::hydraulic_damper_force(o, v)) << v;
  }
  // Hand values: below blow-off F = C1 v; beyond Fb + C2 (v - Fb/C1).
  EXPECT_DOUBLE_EQ(l->law->force(p.data(), 0.0, 0.1, nullptr), 2000.0);
  EXPECT_DOUBLE_EQ(l->law->force(p.data(), 0.0, 0.5, nullptr), 3000.0 + 5e3 * (0.5 - 0.15));
  EXPECT_DOUBLE_EQ(l->law->force(p.data(), 0.0, -0.5, nullptr), -(1500.0 + 2e3 * (0.5 - 0.15)));
  EXPECT_EQ(l->check(p), "");
  EXPECT_EQ(l->check({2e4, 3e4, 3e3, 1e4, 2e3, 1.5e3}),
            "hydraulic_damper: option 'c2_rebound' must satisfy 0 <= c2_rebound <= c1_rebound (a lower slope "
            "beyond blow-off)");
}

// ---- The loader: plugin connectors and generators validated by their schemas.

const char* kDamper = R"(
[[connector]]
name = "damper_test"
type = "hydraulic_damper"
a = "carbody"
b = "bolster_lead"
point = [5.945, 0.0, 0.72]
direction = "vertical"
c1_rebound = 2.0e4
c2_rebound = 5.0e3
blowoff_rebound = 3.0e3
c1_compression = 1.0e4
blowoff_compression = 1.5e3
)";

TEST(PluginLoader, PluginConnectorIsValidatedByItsSchemaLikeABuiltIn) {
  // c2_compression is missing: the built-in message and format.
  const std::string f = car_file("damper_missing", kDamper);
  const LoadResult r = load_assembly(f);
  EXPECT_EQ(r.diagnostics.text(),
            f + ":5:1: error: connector 'damper_test': missing required parameter 'c2_compression' [N s/m]: C2c, <= "
                "c1_compression\n");
}

TEST(PluginLoader, ValidPluginConnectorLandsInPluginConnectorsWithParametersInSchemaOrder) {
  const std::string f = car_file("damper_ok", std::string(kDamper) + "c2_compression = 2.0e3\n");
  const LoadResult r = load_assembly(f);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  ASSERT_EQ(r.spec.plugin_connectors.size(), 1u);
  const PluginConnectorSpec& pc = r.spec.plugin_connectors[0];
  EXPECT_EQ(pc.base.name, "damper_test");
  EXPECT_EQ(pc.base.a, "carbody");
  EXPECT_EQ(pc.base.b, "bolster_lead");
  EXPECT_EQ(pc.base.direction, "vertical");
  EXPECT_EQ(pc.base.entry, nullptr);
  EXPECT_EQ(pc.params, (std::vector<double>{2e4, 5e3, 3e3, 1e4, 2e3, 1.5e3}));
  EXPECT_EQ(pc.law, find_plugin_connector_law("hydraulic_damper"));
  for (const auto& c : r.spec.connectors) EXPECT_NE(c.name, "damper_test");  // not among the built-ins
}

TEST(PluginLoader, PluginLawCheckAndRangesGiveFileLineColumn) {
  const std::string f = car_file("damper_bad", std::string(kDamper) + "c2_compression = 2.0e4\nc1_rebound = -1\n");
  const LoadResult r = load_assembly(f);
  // c1_rebound appears twice: TOML itself refuses that first.
  EXPECT_NE(r.diagnostics.text().find("TOML syntax"), std::string::npos) << r.diagnostics.text();
  const std::string g = car_file("damper_bad2", std::string(kDamper) + "c2_compression = 2.0e4\n");
  EXPECT_EQ(load_assembly(g).diagnostics.text(),
            g + ":5:1: error: connector 'damper_test': hydraulic_damper: option 'c2_compression' must satisfy 0 <= "
                "c2_compression <= c1_compression (a lower slope beyond blow-off)\n");
}

TEST(PluginLoader, GeneratorParametersAreValidatedWithPositions) {
  const std::string f = car_file("gen_bad", "[rail]\ngenerator = \"fra_psd\"\ntrack_class = 7\nsed = 3\n"
                                            "vertical = \"maybe\"\n");
  const LoadResult r = load_assembly(f);
  EXPECT_EQ(r.diagnostics.text(),
            f + ":7:1: error: rail: unknown key 'sed' (did you mean 'seed'?)\n" + f +
                ":6:15: error: rail: key 'track_class': value 7 out of range [1, 6]\n" + f +
                ":8:12: error: rail: key 'vertical': 'maybe' is not one of true, false\n");
}

TEST(PluginLoader, CommandLineTrackOptionsAreValidatedWithTheirPositions) {
  LoadOptions o;
  o.track = "fra_psd";
  o.track_params = {"seed=2", "track_class=4.5", "crosslevel=false"};
  const LoadResult r = load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", o);
  EXPECT_EQ(r.diagnostics.text(), "--track-param:2:13: error: rail: key 'track_class': expected a whole number, got 4.5\n");
  o.track_params = {"seed=2", "crosslevel=false"};
  const LoadResult ok = load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", o);
  ASSERT_TRUE(ok.ok()) << ok.diagnostics.text();
  EXPECT_EQ(ok.spec.rail.generator, "fra_psd");
  EXPECT_EQ(ok.spec.rail.generator_values.at("seed"), 2.0);
  EXPECT_EQ(ok.spec.rail.generator_values.word("crosslevel"), "false");
  EXPECT_EQ(ok.spec.rail.generator_values.at("track_class"), 4.0);  // the default
}

// ---- `railcar run`: a message and exit status 2 (a load error: the plugin
// libraries load, and generators make their profile, when the car is loaded and
// assembled), never a crash.

void expect_failure(const Command& c, const std::string& message) {
  EXPECT_TRUE(c.exited) << "crashed: " << c.err;
  EXPECT_EQ(c.status, 2) << c.err;
  EXPECT_NE(c.err.find(message), std::string::npos) << c.err;
}

TEST(PluginRun, EveryLoadingFailureExitsWithStatusTwoAndAMessage) {
  expect_failure(railcar({"run", car_file("load_missing", "[plugins]\nload = [\"no_such_plugin\"]\n")}),
                 "load_missing.toml:5:9: error: plugins: plugin library 'no_such_plugin' not found");
  expect_failure(railcar({"run", car_file("load_path", "[plugins]\nload = [\"../nowhere/libx.so\"]\n")}),
                 "load_path.toml:5:9: error: plugins: plugin library '" + std::string(RAILCAR_TEST_TMP) +
                     "/../nowhere/libx.so': no such file");
  expect_failure(railcar({"run", car_file("load_no_alias", "[plugins]\nload = [\"no_alias\"]\n")}),
                 "not a railcar plugin");
  expect_failure(railcar({"run", car_file("load_abi", "[plugins]\nload = [\"bad_abi\"]\n")}),
                 "plugin ABI version 999, but this railcar needs ABI version " +
                     std::to_string(railcar::plugin::kAbiVersion));
  expect_failure(railcar({"run", car_file("load_dup", "[plugins]\nload = [\"dup_a\", \"dup_b\"]\n")}),
                 "load_dup.toml:5:18: error: plugins: plugin 'dup_b' 0.1 (" + kBad +
                     "/dup_b.so): track generator 'dup' collides with track generator 'dup' (plugin 'dup_a' 0.1, " +
                     kBad + "/dup_a.so)");
  expect_failure(railcar({"run", car_file("load_clash", "[plugins]\nload = [\"clash_builtin\"]\n")}),
                 "collides with the built-in component type 'linear_spring'");
  expect_failure(railcar({"run", car_file("load_throw", "[plugins]\nload = [\"throwing_manifest\"]\n")}),
                 "manifest: manifest exploded on purpose");
  expect_failure(railcar({"run", kListingCar, "--duration", "0.01", "--track", "throwing_generator"}),
                 "--track:1:13: error: rail: track generator 'throwing_generator' (plugin 'throwing_generator' 0.1, " +
                     kBad + "/throwing_generator.so): generator exploded on purpose");
  expect_failure(railcar({"run", kListingCar, "--duration", "0.01", "--track", "throwing_generator", "--track-param",
                          "kind=1"}),
                 "threw an exception that is not a std::exception");
}

TEST(PluginRun, GeneratorErrorsBeforeTheRunExitWithStatusTwo) {
  expect_failure(railcar({"run", kListingCar, "--duration", "0.01", "--track", "nope"}),
                 "--track:1:13: error: rail: unknown track generator 'nope'");
  expect_failure(railcar({"run", kListingCar, "--duration", "0.01", "--track", "measured", "--track-param",
                          "file=/no/such.csv"}),
                 "/no/such.csv: error: cannot open file (option 'file')");
}

TEST(PluginRun, APluginConnectorRunsFromTheCommandLine) {
  const Command c =
      railcar({"run", car_file("damper_run", std::string(kDamper) + "c2_compression = 2.0e3\n"), "--duration", "0.05"});
  EXPECT_TRUE(c.exited);
  EXPECT_EQ(c.status, 0) << c.err;
}

TEST(PluginRun, ShippedGeneratorsRunTheListingCar) {
  const std::vector<std::vector<std::string>> tracks = {
      {"--track", "fra_psd", "--track-param", "track_class=6"},
      {"--track", "harmonic"},
      {"--track", "term_random", "--numerics", "exact"},
      {"--track", "term_random", "--numerics", "listing"},
      {"--track", "defect", "--track-param", "at=14", "--track-param", "shape=dip"}};
  for (const auto& track : tracks) {
    std::vector<std::string> args = {"run", kListingCar, "--duration", "0.05"};
    args.insert(args.end(), track.begin(), track.end());
    const Command c = railcar(args);
    EXPECT_TRUE(c.exited) << joined(track);
    EXPECT_EQ(c.status, 0) << joined(track) << ": " << c.err;
  }
}

TEST(PluginRun, ShippedAxleLayoutsRunFiveSecondsAndDescribe) {
  // Issue 13's acceptance for the six-axle car, the rigid-carbody listing car, the
  // articulated two-unit car and the two-car consist
  // (docs/layouts.md): 5 s on listing_random (their own rail) and on fra_psd, and describe.
  for (const std::string car : {"six_axle_car.toml", "listing_car_rigid.toml", "articulated_two_unit_car.toml",
                                "two_car_consist.toml"}) {
    const std::vector<std::vector<std::string>> commands = {
        {"run", "--duration", "5"}, {"run", "--duration", "5", "--track", "fra_psd"}, {"describe"}};
    for (std::vector<std::string> args : commands) {
      args.push_back(RAILCAR_ASSEMBLIES_DIR "/" + car);
      const Command c = railcar(args);
      EXPECT_TRUE(c.exited) << joined(args);
      EXPECT_EQ(c.status, 0) << joined(args) << ": " << c.err;
    }
  }
}

}  // namespace
}  // namespace railcar
