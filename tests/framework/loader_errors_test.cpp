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

TEST_F(LoaderErrors, SyntaxErrorHasFileLineAndColumn) {
  const std::string f = write("car.toml", "[solver]\nnumerics = \n");
  const LoadResult r = load_assembly(f);
  ASSERT_EQ(r.diagnostics.list().size(), 1u);
  EXPECT_EQ(r.diagnostics.list()[0].pos.line, 2);
  EXPECT_NE(r.diagnostics.text().find(f + ":2:"), std::string::npos) << r.diagnostics.text();
  EXPECT_NE(r.diagnostics.text().find("error: TOML syntax"), std::string::npos);
}

TEST_F(LoaderErrors, CollectsEveryProblemWithPositionComponentAndKey) {
  const std::string f = write("car.toml", std::string(kBody) + R"(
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
)");
  const LoadResult r = load_assembly(f);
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

TEST_F(LoaderErrors, UnknownBodyIsReportedByTheAssemblerAtTheReference) {
  const std::string f = write("car.toml", std::string(kBody) + R"(
[[connector]]
name = "sidebearer_L1"
type = "sidebearer"
a = "ws"
b = "bolstr_1"
point = [0.0, 0.6, 0.7]
direction = "vertical"
stiffness = 1e8
gap = 0.007
)");
  const LoadResult r = load_assembly(f);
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

TEST_F(LoaderErrors, MisspeltTopLevelSectionAndSolverValue) {
  const std::string f = write("car.toml", "[solvr]\nstep = 1e-4\n[solver]\nnumerics = \"fast\"\n");
  const std::string t = load_assembly(f).diagnostics.text();
  EXPECT_NE(t.find(f + ":1:2: error: unknown key 'solvr' (did you mean 'solver'?)"), std::string::npos) << t;
  EXPECT_NE(t.find(f + ":4:12: error: solver: key 'numerics': 'fast' is not one of exact, listing"), std::string::npos) << t;
}

}  // namespace
}  // namespace railcar
