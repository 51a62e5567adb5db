// Loader and assembler messages: every problem is collected and reported as
// file:line:col: error: <component>: <message>. Error text is part of the API.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

class LoaderErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("railcar_loader_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

const char* kBody = R"(
[[body]]
name = "ws"
type = "wheelset"
position = [0.0, 0.0, 0.46]
mass = 1427.0
roll_inertia = 850.0
)";

// kBody on its rails: a car that loads.
const std::string kCar = std::string(kBody) + R"(
[[connector]]
name = "wheel_r"
type = "wheel_rail_contact"
a = "ws"
rail = "right"
point = [0.0, -0.715, 0.0]
stiffness = 1.75e7
damping = 22500.0
)";

TEST(LoaderErrorsText, SyntaxErrorHasFileLineAndColumn) {
  const std::string f = "car.toml";
  const std::string text = "[solver]\nnumerics = \n";
  const LoadResult r = load_assembly_text(text, f);
  ASSERT_EQ(r.diagnostics.list().size(), 1u);
  EXPECT_EQ(r.diagnostics.list()[0].pos.line, 2);
  EXPECT_NE(r.diagnostics.text().find(f + ":2:"), std::string::npos) << r.diagnostics.text();
  EXPECT_NE(r.diagnostics.text().find("error: TOML syntax"), std::string::npos);
  // In our words, not TOML++'s raw "Error while parsing ...: saw '\n'".
  EXPECT_NE(r.diagnostics.text().find("error: TOML syntax: key-value pair: expected value, saw the end of the line"),
            std::string::npos)
      << r.diagnostics.text();
}

TEST(LoaderErrorsText, CollectsEveryProblemWithPositionComponentAndKey) {
  const std::string f = "car.toml";
  const std::string text = std::string(kBody) + R"(
[[connector]]
name = "wheel_r"
type = "wheel_rail_contact"
a = "ws"
rail = "right"
point = [0.0, -0.715, 0.0]
stifness = 1.75e7
damping = -5.0

[[connector]]
name = "x"
type = "stuki_damper"

[[connector]]
name = "sb"
type = "sidebearer"
a = "carbody"
b = "ws"
point = [0.0, 0.6, 0.7]
direction = "vertical"
stiffness = 1e8
gap = 0.007
law = "lisitng"

[[body]]
name = "ws"
type = "wheelset"
position = [1.0, 0.0, 0.46]
mass = 1427.0
roll_inertia = 850.0
)";
  const LoadResult r = load_assembly_text(text, f);
  const std::string t = r.diagnostics.text();
  EXPECT_NE(t.find(f + ":15:1: error: connector 'wheel_r': unknown key 'stifness' (did you mean 'stiffness'?)"),
            std::string::npos) << t;
  EXPECT_NE(t.find("error: connector 'wheel_r': missing required parameter 'stiffness' [N/m]"), std::string::npos) << t;
  EXPECT_NE(t.find(f + ":16:11: error: connector 'wheel_r': key 'damping': value -5"), std::string::npos) << t;
  EXPECT_NE(t.find("error: connector 'x': unknown connector type 'stuki_damper' (did you mean 'stucki_damper'?)"),
            std::string::npos) << t;
  EXPECT_NE(t.find("error: connector 'sb': key 'law': 'lisitng' is not one of continuous, listing"), std::string::npos) << t;
  EXPECT_NE(t.find("error: 'ws': duplicate name (first defined at " + f + ":2)"), std::string::npos) << t;
  EXPECT_EQ(r.diagnostics.list().size(), 6u) << t;
}

TEST(LoaderErrorsText, UnknownBodyIsReportedByTheAssemblerAtTheReference) {
  const std::string f = "car.toml";
  const std::string text = std::string(kBody) + R"(
[[connector]]
name = "sidebearer_L1"
type = "sidebearer"
a = "ws"
b = "bolstr_1"
point = [0.0, 0.6, 0.7]
direction = "vertical"
stiffness = 1e8
gap = 0.007
)";
  const LoadResult r = load_assembly_text(text, f);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  EXPECT_FALSE(assemble(r.spec, diag));
  EXPECT_EQ(diag.text(), f + ":13:5: error: connector 'sidebearer_L1': unknown body 'bolstr_1'\n");
}

TEST_F(LoaderErrors, UnresolvableTruckFileAndUndeclaredTruckParameter) {
  write("truck.toml", "[parameters]\nMW = 1427.0\n" + std::string(kBody));
  const std::string f = write("car.toml", R"(
[[truck]]
name = "lead"
file = "no_such_truck.toml"

[[truck]]
name = "trailing"
file = "truck.toml"
parameters = { MX = 1.0 }
)");
  const LoadResult r = load_assembly(f);
  const std::string t = r.diagnostics.text();
  EXPECT_NE(t.find(f + ":4:8: error: cannot open assembly file '" + (dir_ / "no_such_truck.toml").string() + "'"),
            std::string::npos) << t;
  EXPECT_NE(t.find("error: truck 'trailing': parameter 'MX' is not declared in"), std::string::npos) << t;
}

// TOML text (load_assembly_text): messages name the text; a truck file it
// names is resolved in the given base folder, then in the working directory.
TEST_F(LoaderErrors, TextFindsItsTruckInTheBaseFolder) {
  write("truck.toml", "[parameters]\nMW = 1427.0\n" + kCar);
  const std::string car = "[[truck]]\nname = \"lead\"\nfile = \"truck.toml\"\nposition = [0.0, 0.0, 0.0]\n";
  const LoadResult r = load_assembly_text(car, "inline.toml", {}, dir_);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  ASSERT_EQ(r.spec.bodies.size(), 1u) << r.diagnostics.text();
  EXPECT_EQ(r.spec.bodies[0].name, "ws_lead");
  EXPECT_EQ(r.spec.bodies[0].pos.file, (dir_ / "truck.toml").string());
  // Without a base folder: the working directory, which has no truck.toml.
  const std::string t = load_assembly_text(car, "inline.toml").diagnostics.text();
  EXPECT_NE(t.find("inline.toml:3:8: error: cannot open assembly file 'truck.toml'"), std::string::npos) << t;
}

TEST(LoaderErrorsText, MisspeltTopLevelSectionAndSolverValue) {
  const std::string f = "car.toml";
  const std::string text = "[solvr]\nstep = 1e-4\n[solver]\nnumerics = \"fast\"\n";
  const std::string t = load_assembly_text(text, f).diagnostics.text();
  EXPECT_NE(t.find(f + ":1:2: error: unknown key 'solvr' (did you mean 'solver'?)"), std::string::npos) << t;
  EXPECT_NE(t.find(f + ":4:12: error: solver: key 'numerics': 'fast' is not one of exact, listing"), std::string::npos) << t;
}

// --set names one key: a whole table, the overlay chain or an entry's name is
// an error at the option (issue #12), not a silent replacement.
TEST(LoaderErrorsText, SetRefusesWholeTablesAndStructuralKeys) {
  const std::string car = kCar + "\n[solver]\nnumerics = \"listing\"\n";
  auto error_of = [&](const std::string& set) {
    LoadOptions o;
    o.sets = {set};
    return load_assembly_text(car, "car.toml", o).diagnostics.text();
  };
  EXPECT_EQ(error_of("solver={step=1e-4}"),
            "--set:1:1: error: 'solver' is a whole table: give a key inside it (solver.<key>=value)\n");
  EXPECT_EQ(error_of("rail={}"), "--set:1:1: error: 'rail' is a whole table: give a key inside it (rail.<key>=value)\n");
  EXPECT_EQ(error_of("extends=base.toml"),
            "--set:1:1: error: 'extends' cannot be set: the base file is read before any --set applies (write an "
            "overlay file that extends this one instead)\n");
  EXPECT_EQ(error_of("body.ws.name=other"),
            "--set:1:9: error: 'body.ws.name': an entry is addressed by its name; --set cannot rename it\n");
  EXPECT_EQ(error_of("options.set={\"sidebearer.law\"=\"continuous\"}"),
            "--set:1:9: error: 'options.set': a --set value is one key's value, not a table (set the keys inside it "
            "one by one: options.set.<key>=value)\n");
  // A key inside a table is still an override.
  LoadOptions o;
  o.sets = {"solver.step=2e-4"};
  const LoadResult r = load_assembly_text(car, "car.toml", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  EXPECT_EQ(r.spec.solver.step, 2e-4);
  EXPECT_EQ(r.spec.solver.numerics, "listing");
}

// A path set on the command line (issue 28: scripts/warp_stop_curving.sh gave
// the worn wheel as an absolute path because `profiles/...`, relative to the
// car file, was not found) is relative to the working directory, as every
// command-line path (docs/lateral.md); one that is not there is refused at the
// option, saying so, not later at the connector that reads it.
TEST(LoaderErrorsText, ACommandLinePathIsRelativeToTheWorkingDirectoryAndRefusedAtTheOption) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("railcar_set_path_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "profiles");
  std::ofstream(dir / "profiles" / "w.csv") << "# kind: wheel\n";
  std::ofstream(dir / "car.toml") << kCar;
  LoadOptions o;
  o.sets = {"options.set.\"wheel_rail_profile.wheel_profile\"=profiles/w.csv"};
  const std::string t = load_assembly(dir / "car.toml", o).diagnostics.text();
  EXPECT_EQ(t.rfind("--set:1:", 0), 0u) << t;  // at the option
  EXPECT_NE(t.find("error: options: key 'wheel_rail_profile.wheel_profile': no file 'profiles/w.csv': a path given "
                   "on the command line is relative to the working directory ("),
            std::string::npos) << t;
  EXPECT_NE(t.find("not to the car file (the car file's folder has it: " + (dir / "profiles/w.csv").string() + ")"),
            std::string::npos) << t;
  EXPECT_EQ(t.find('\n'), t.size() - 1) << t;  // one message
  // Given from the working directory (here absolute, as the test's working directory is not known) it is read.
  o.sets = {"options.set.\"wheel_rail_profile.wheel_profile\"=" + (dir / "profiles/w.csv").string()};
  const LoadResult fine = load_assembly(dir / "car.toml", o);
  EXPECT_TRUE(fine.ok()) << fine.diagnostics.text();
  std::filesystem::remove_all(dir);
}

// An `extends` chain is read in a loop (no recursion: 20 000 files overflowed
// the stack) and is at most kMaxExtendsChain = 100 files long (docs/assembly-format.md).
TEST_F(LoaderErrors, ExtendsChainHasADocumentedLimit) {
  write("base0.toml", kCar);
  for (int k = 1; k < 100; ++k)
    write("base" + std::to_string(k) + ".toml", "extends = \"base" + std::to_string(k - 1) + ".toml\"\n");
  const LoadResult fine = load_assembly(dir_ / "base99.toml");  // 100 files: the limit
  EXPECT_TRUE(fine.ok()) << fine.diagnostics.text();
  write("base100.toml", "extends = \"base99.toml\"\n");
  const std::string t = load_assembly(dir_ / "base100.toml").diagnostics.text();
  EXPECT_NE(t.find(":1:11: error: key 'extends': the chain of overlays has more than 100 files (the limit)"),
            std::string::npos) << t;
  EXPECT_EQ(t.find('\n'), t.size() - 1) << t;  // one message
}

// Integers beyond 2^53 are refused at the key (TOML++ gives them no double).
TEST(LoaderErrorsText, IntegerBeyondTwoToThe53IsRefusedAtTheKey) {
  std::string car = kBody;
  car.replace(car.find("mass = 1427.0"), 13, "mass = 9007199254740993");
  const std::string t = load_assembly_text(car, "car.toml").diagnostics.text();
  EXPECT_EQ(t, "car.toml:6:8: error: body 'ws': key 'mass': integer 9007199254740993 is beyond +-2^53 = "
               "9007199254740992 (not exactly a double); expected a number within the key's range\n");
  car.replace(car.find("9007199254740993"), 16, "9007199254740992");  // 2^53 itself is exact: a range error
  EXPECT_NE(load_assembly_text(car, "car.toml").diagnostics.text().find("key 'mass': value 9007199254740992 out of range"),
            std::string::npos);
}

// A value that is out of range because a --set changed the parameter it reads
// is reported at its use, naming the option that set it (issue #12: such errors
// were blamed on the file alone).
TEST(LoaderErrorsText, RangeErrorFromASetParameterNamesTheOption) {
  std::string car = "[parameters]\nMW = 1427.0\n" + kCar;
  car.replace(car.find("mass = 1427.0"), 13, "mass = \"$MW\"");
  LoadOptions o;
  o.sets = {"parameters.MW=-5"};
  const std::string t = load_assembly_text(car, "car.toml", o).diagnostics.text();
  EXPECT_NE(t.find("car.toml:8:8: error: body 'ws': key 'mass': value -5 out of range [1e-06, 1e+07] kg (MW = -5 "
                   "from --set:1:15)"),
            std::string::npos) << t;
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

// Removing keys (docs/assembly-format.md, "Removing a key"): an overlay's
// `remove` and the --unset option erase a key, a table or a named entry; a
// path that is not there is an error at its position.
const std::string kTwoWheels = kCar + R"(
[[connector]]
name = "wheel_l"
type = "wheel_rail_contact"
a = "ws"
rail = "left"
point = [0.0, 0.715, 0.0]
stiffness = 1.75e7
damping = 22500.0

[solver]
numerics = "listing"
)";

TEST_F(LoaderErrors, OverlayRemovesAKeyAndANamedEntry) {
  write("base.toml", kTwoWheels);
  const LoadResult r = load_assembly(
      write("over.toml", "extends = \"base.toml\"\nremove = [\"solver.numerics\", \"connector.wheel_l\"]\n"));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  EXPECT_EQ(r.spec.solver.numerics, "exact");  // the schema default, once the base's is gone
  ASSERT_EQ(r.spec.connectors.size(), 1u);
  EXPECT_EQ(r.spec.connectors[0].name, "wheel_r");
}

TEST_F(LoaderErrors, OverlayRemoveThenSetsTheKeyAgain) {
  write("base.toml", kTwoWheels);
  // remove applies to the base before the overlay's own tables: the overlay's [solver] wins.
  const LoadResult r = load_assembly(write("over.toml", "extends = \"base.toml\"\nremove = ['solver']\n"
                                                        "[solver]\nstep = 2e-4\n"));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  EXPECT_EQ(r.spec.solver.numerics, "exact");
  EXPECT_EQ(r.spec.solver.step, 2e-4);
}

TEST_F(LoaderErrors, OverlayRemoveOfAMissingKeyIsAnErrorAtThePath) {
  write("base.toml", kTwoWheels);
  const std::string over = write("over.toml", "extends = \"base.toml\"\nremove = [\"solver.numerix\", \"body.wz.mass\", 3]\n");
  const std::string t = load_assembly(over).diagnostics.text();
  EXPECT_NE(t.find(over + ":2:11: error: key 'remove': cannot remove 'solver.numerix': the base has no key 'numerix' there"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(over + ":2:29: error: key 'remove': cannot remove 'body.wz.mass': the base's [[body]] has no entry "
                          "named 'wz' (it has: ws"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(over + ":2:45: error: key 'remove': expected a dotted key path"), std::string::npos) << t;
}

TEST(LoaderErrorsText, RemoveOutsideAnOverlayIsAnError) {
  const std::string t = load_assembly_text(kTwoWheels + "\n", "car.toml").diagnostics.text();
  EXPECT_EQ(t, "");
  const std::string u = load_assembly_text("remove = [\"solver.step\"]\n" + kTwoWheels, "car.toml").diagnostics.text();
  EXPECT_EQ(u, "car.toml:1:10: error: key 'remove': only an overlay (a file with `extends`) removes keys, from its base\n");
}

TEST(LoaderErrorsText, UnsetRemovesAKeyBeforeTheSets) {
  auto load = [&](std::vector<std::string> unsets, std::vector<std::string> sets = {}) {
    LoadOptions o;
    o.unsets = std::move(unsets);
    o.sets = std::move(sets);
    return load_assembly_text(kTwoWheels, "car.toml", o);
  };
  const LoadResult r = load({"solver.numerics", "connector.wheel_l"});
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  EXPECT_EQ(r.spec.solver.numerics, "exact");
  EXPECT_EQ(r.spec.connectors.size(), 1u);
  const LoadResult s = load({"solver"}, {"solver.step=2e-4"});  // the whole table, then one key in a new one
  ASSERT_TRUE(s.ok()) << s.diagnostics.text();
  EXPECT_EQ(s.spec.solver.numerics, "exact");
  EXPECT_EQ(s.spec.solver.step, 2e-4);
  EXPECT_EQ(load({"solver.numerix"}).diagnostics.text(),
            "--unset:1:8: error: cannot unset 'solver.numerix': the file has no key 'numerix' there\n");
  EXPECT_EQ(load({"rail.seed"}).diagnostics.text(), "--unset:1:1: error: cannot unset 'rail.seed': the file has no 'rail'\n");
  EXPECT_EQ(load({"body.wz.mass"}).diagnostics.text(), "--unset:1:6: error: no [[body]] named 'wz' (did you mean 'ws'?)\n");
  EXPECT_EQ(load({"solver.step=1"}).diagnostics.text().rfind("--unset:1:1: error: expected a dotted.path", 0), 0u);
}

}  // namespace
}  // namespace railcar
