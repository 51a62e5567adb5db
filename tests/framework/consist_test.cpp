// A consist's [[car]] entries (core/loader/car_reader.cpp, docs/assembly-format.md,
// "Several cars in one file"): whole car files placed along the consist, their
// names given the car's name at their place (or its prefix in front), positions added as written, --set
// reaching a car's parameters, the files read recorded, errors in the file at fault.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/assembler/assembler.hpp"
#include "core/loader/decimal_sum.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "core/util/file_text.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;
const fs::path kCars = RAILCAR_ASSEMBLIES_DIR;

const ComponentSpec* find(const std::vector<ComponentSpec>& list, const std::string& name) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const ComponentSpec& c) { return c.name == name; });
  return it == list.end() ? nullptr : &*it;
}

/// A scratch folder with `files` written in it, removed at the end of the test.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("railcar_consist_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  explicit Scratch(const std::vector<std::pair<std::string, std::string>>& files) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& [name, text] : files) std::ofstream(dir / name) << text;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const char* const kWheelsetCar = R"(
[parameters]
MW = 1427.0
[[body]]
name = "ws"
type = "wheelset"
position = [0.1, 0.0, 0.46]
mass = "$MW"
roll_inertia = 850.0
[[connector]]
name = "wheel_right"
type = "wheel_rail_contact"
a = "ws"
rail = "right"
point = [0.1, -0.715, 0.0]
stiffness = 1.75e7
damping = 22500.0
[[connector]]
name = "wheel_left"
type = "wheel_rail_contact"
a = "ws"
rail = "left"
point = [0.1, 0.715, 0.0]
stiffness = 1.75e7
damping = 22500.0
)";

TEST(DecimalSum, PositionsAddAsWritten) {
  using loader_detail::decimal_sum;
  EXPECT_EQ(decimal_sum(5.945, 7.8), 13.745);  // in binary 13.745000000000001
  EXPECT_EQ(decimal_sum(-5.945, 7.8), 1.855);
  EXPECT_EQ(decimal_sum(5.945, -7.8), -1.855);
  EXPECT_EQ(decimal_sum(-5.945, -7.8), -13.745);
  EXPECT_EQ(decimal_sum(0.1, 0.2), 0.3);
  EXPECT_EQ(decimal_sum(1e-5, 1.0), 1.00001);
  EXPECT_EQ(decimal_sum(7.8, -7.8), 0.0);
  EXPECT_EQ(decimal_sum(0.0, 7.8), 7.8);
  EXPECT_EQ(decimal_sum(123456.789, 0.000211), 123456.789211);
}

TEST(Consist, TheShippedConsistIncludesTheListingCarUnderTheNamesItHad) {
  const LoadResult r = load_assembly(kCars / "two_car_consist.toml");
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  const LoadResult single = load_assembly(kCars / "listing_car.toml");
  ASSERT_TRUE(single.ok()) << single.diagnostics.text();
  EXPECT_EQ(r.spec.bodies.size(), 2 * single.spec.bodies.size());
  EXPECT_EQ(r.spec.connectors.size(), 2 * single.spec.connectors.size() + 1);  // and the coupler
  // The order of the consist written out car by car: carbodies, then the trucks car after car.
  ASSERT_GE(r.spec.bodies.size(), 3u);
  EXPECT_EQ(r.spec.bodies[0].name, "carbody_front");
  EXPECT_EQ(r.spec.bodies[1].name, "carbody_rear");
  EXPECT_EQ(r.spec.bodies[2].name, "bolster_front_lead");
  EXPECT_EQ(r.spec.connectors[16].name, "coupler");
  // Names at their place, references following; positions added as written.
  const ComponentSpec* cp = find(r.spec.connectors, "centreplate_right_front_lead");
  ASSERT_NE(cp, nullptr);
  EXPECT_EQ(cp->a, "carbody_front");
  EXPECT_EQ(cp->b, "bolster_front_lead");
  EXPECT_EQ(cp->position.x(), 13.745);
  ASSERT_NE(find(r.spec.bodies, "wheelset_front_front_lead"), nullptr);
  EXPECT_EQ(find(r.spec.bodies, "carbody_rear")->position.x(), -7.8);
  EXPECT_EQ(find(r.spec.bodies, "bolster_rear_lead")->position.x(), -1.855);
  const ComponentSpec* tie = find(r.spec.constraints, "sideframe_right_on_wheelsets_rear_trailing");
  ASSERT_NE(tie, nullptr);
  EXPECT_EQ(tie->sideframe, "sideframe_right_rear_trailing");
  EXPECT_EQ(tie->wheelsets, (std::vector<std::string>{"wheelset_front_rear_trailing", "wheelset_rear_rear_trailing"}));
  // The car file's [initial_state], renamed; the consist's start governs.
  EXPECT_EQ(r.spec.initial_state.count("carbody_front.vertical"), 1u);
  EXPECT_EQ(r.spec.solver.start, "rest");
  EXPECT_EQ(r.spec.description, "two TERM listing cars coupled (type F coupler: vertical and roll, with slack)");
  // The run record's files: the included car file and its truck file among them.
  auto read = [&](const std::string& tail) {
    return std::count_if(r.source_files.begin(), r.source_files.end(),
                         [&](const std::string& f) { return f.ends_with(tail); });
  };
  EXPECT_EQ(read("listing_car.toml"), 2);  // read once per car
  EXPECT_GE(read("three_piece_truck.toml"), 4);
}

TEST(Consist, SetReachesOneCarsParametersAndPlace) {
  LoadOptions o;
  o.sets = {"car.front.parameters.MC=90000", "car.rear.position=-8.0"};
  const LoadResult r = load_assembly(kCars / "two_car_consist.toml", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  EXPECT_EQ(find(r.spec.bodies, "carbody_front")->values.numbers.at("mass"), 90000.0);
  EXPECT_EQ(find(r.spec.bodies, "carbody_rear")->values.numbers.at("mass"), 92915.0);
  EXPECT_EQ(find(r.spec.bodies, "carbody_rear")->position.x(), -8.0);
  EXPECT_EQ(find(r.spec.bodies, "bolster_rear_trailing")->position.x(), -13.945);
  // A parameter the car file does not declare: at the option.
  o.sets = {"car.front.parameters.MCC=90000"};
  const LoadResult bad = load_assembly(kCars / "two_car_consist.toml", o);
  EXPECT_NE(bad.diagnostics.text().find("--set:1:22: error: car 'front': parameter 'MCC' is not declared in"),
            std::string::npos)
      << bad.diagnostics.text();
  o.sets = {"car.middle.parameters.MC=90000"};
  const LoadResult none = load_assembly(kCars / "two_car_consist.toml", o);
  EXPECT_NE(none.diagnostics.text().find("no [[car]] named 'middle'"), std::string::npos) << none.diagnostics.text();
}

/// The shipped consist written with `prefix` (docs/layouts.md): each name of a car takes the prefix in front.
std::string prefixed_consist() {
  std::string text = read_file_text(kCars / "two_car_consist.toml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("name = \"front\"", "prefix = \"front_\"");
  replace("name = \"rear\"", "prefix = \"rear_\"");
  replace("a = \"carbody_front\"", "a = \"front_carbody\"");
  replace("b = \"carbody_rear\"", "b = \"rear_carbody\"");
  const std::string car = (kCars / "listing_car.toml").string();
  const std::string file = "file = \"listing_car.toml\"";
  for (size_t at; (at = text.find(file)) != std::string::npos;) text.replace(at, file.size(), "file = \"" + car + "\"");
  return text;
}

TEST(Consist, APrefixedConsistLoadsAndRunsUnderThePrefixedNames) {
  const Scratch s({{"prefixed.toml", prefixed_consist()}});
  LoadOptions o;
  o.sets = {"car.rear.parameters.MC=90000"};  // a prefixed car is addressed by its prefix without the '_'
  const LoadResult r = load_assembly(s.dir / "prefixed.toml", o);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  const LoadResult named = load_assembly(kCars / "two_car_consist.toml");
  ASSERT_TRUE(named.ok()) << named.diagnostics.text();
  ASSERT_EQ(r.spec.bodies.size(), named.spec.bodies.size());
  EXPECT_EQ(r.spec.bodies[0].name, "front_carbody");
  EXPECT_EQ(r.spec.bodies[1].name, "rear_carbody");
  EXPECT_EQ(r.spec.bodies[2].name, "front_bolster_lead");
  ASSERT_NE(find(r.spec.bodies, "rear_wheelset_front_trailing"), nullptr);
  EXPECT_EQ(find(r.spec.bodies, "rear_carbody")->values.numbers.at("mass"), 90000.0);
  EXPECT_EQ(find(r.spec.bodies, "front_carbody")->values.numbers.at("mass"), 92915.0);
  // References and [initial_state] keys follow; the places are those of the named consist.
  const ComponentSpec* cp = find(r.spec.connectors, "front_centreplate_right_lead");
  ASSERT_NE(cp, nullptr);
  EXPECT_EQ(cp->a, "front_carbody");
  EXPECT_EQ(cp->b, "front_bolster_lead");
  EXPECT_EQ(cp->position.x(), find(named.spec.connectors, "centreplate_right_front_lead")->position.x());
  const ComponentSpec* tie = find(r.spec.constraints, "rear_sideframe_right_on_wheelsets_trailing");
  ASSERT_NE(tie, nullptr);
  EXPECT_EQ(tie->wheelsets, (std::vector<std::string>{"rear_wheelset_front_trailing", "rear_wheelset_rear_trailing"}));
  EXPECT_EQ(r.spec.initial_state.count("front_carbody.vertical"), 1u);
  EXPECT_EQ(r.spec.initial_state.count("rear_bolster_lead.vertical"), 1u);
  // It assembles and runs, its DOFs under the prefixed names.
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  EXPECT_NE(std::find(m->dof_names.begin(), m->dof_names.end(), "front_carbody.vertical"), m->dof_names.end());
  auto rail = make_rail_input(r.spec.rail, *m, r.spec.solver.speed, r.spec.solver.step);
  RunSettings settings;
  settings.step = r.spec.solver.step;
  settings.duration = 0.01;
  const RunOutput out = run(*m, *rail, settings);
  EXPECT_EQ(out.steps, 100);
  for (const double y : out.y) ASSERT_TRUE(std::isfinite(y));
}

TEST(Consist, ConsistsNestAndTheirPlacesAdd) {
  const Scratch s({{"ws_car.toml", kWheelsetCar},
                   {"pair.toml", "[[car]]\nname = \"a\"\nfile = \"ws_car.toml\"\nposition = 1.2\n"
                                 "[[car]]\nname = \"b\"\nfile = \"ws_car.toml\"\nposition = -1.2\n"},
                   {"train.toml", "[[car]]\nname = \"one\"\nfile = \"pair.toml\"\nposition = 5.945\n"
                                  "[[car]]\nname = \"two\"\nfile = \"pair.toml\"\nposition = -5.945\n"
                                  "parameters = {}\n"}});
  const LoadResult r = load_assembly(s.dir / "train.toml");
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  ASSERT_EQ(r.spec.bodies.size(), 4u);
  EXPECT_EQ(r.spec.bodies[0].name, "ws_a_one");
  EXPECT_EQ(r.spec.bodies[0].position.x(), 7.245);  // 0.1 + 1.2 + 5.945, as written
  EXPECT_EQ(r.spec.bodies[3].name, "ws_b_two");
  EXPECT_EQ(r.spec.bodies[3].position.x(), -7.045);
  EXPECT_EQ(r.spec.connectors[0].a, "ws_a_one");
}

TEST(Consist, ErrorsPointIntoTheFileAtFault) {
  const Scratch s({{"bad_car.toml", std::string(kWheelsetCar) + "[solver]\nstep = \"small\"\n"},
                   {"consist.toml", "[[car]]\nname = \"front\"\nfile = \"bad_car.toml\"\nposition = 0.0\n\n"
                                    "[[car]]\nname = \"rear\"\nfile = \"missing.toml\"\nposition = -3.0\n"}});
  const LoadResult r = load_assembly(s.dir / "consist.toml");
  ASSERT_FALSE(r.ok());
  const std::string text = r.diagnostics.text();
  // In the car file, at its line; the missing file at the consist's `file` key.
  EXPECT_NE(text.find("bad_car.toml:27:8: error: solver: key 'step'"), std::string::npos) << text;
  EXPECT_NE(text.find("consist.toml:8:8: error: cannot open assembly file"), std::string::npos) << text;
}

/// The ```toml block that follows `after` in `page`.
std::string block_after(const std::string& page, const std::string& after) {
  const size_t at = page.find(after);
  if (at == std::string::npos) return {};
  const size_t a = page.find("```toml\n", at);
  const size_t b = a == std::string::npos ? a : page.find("```", a + 8);
  return b == std::string::npos ? std::string{} : page.substr(a + 8, b - a - 8);
}

TEST(Consist, TheDocsExamplesArePartOfTheShippedConsist) {
  // docs/assembly-format.md and docs/layouts.md quote their [[car]] example from the shipped file,
  // which the tests above load.
  const std::string consist = read_file_text(kCars / "two_car_consist.toml");
  for (const auto& [page, heading] : {std::pair<std::string, std::string>{"assembly-format.md", "## Several cars in one file"},
                                      {"layouts.md", "## Articulated two-unit car and two-car consist"}}) {
    const std::string block = block_after(read_file_text(fs::path(RAILCAR_DOCS_DIR) / page), heading);
    ASSERT_NE(block.find("[[car]]"), std::string::npos) << page;
    EXPECT_NE(consist.find(block), std::string::npos) << page << ":\n" << block;
  }
}

}  // namespace
}  // namespace railcar
