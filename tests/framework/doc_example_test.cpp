// The worked example of docs/assembly-format.md is a real assembly: the test
// extracts the two files from the page itself (the ```toml block after the
// line "`simple_truck.toml`:" and the one after "`simple_car.toml`:"), writes
// them to a temporary folder, loads, assembles and runs them for 0.5 s with
// both numerics; then it makes the page's constraint variant by the edit the
// page describes (delete the four pedestal_* connectors, add the
// [[constraint]] block) and runs that too. Editing the page so that the loader
// rejects it, or so that the DOF counts it states are wrong, fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>  // getpid

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"

namespace fs = std::filesystem;

namespace railcar {
namespace {

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << text;
  ASSERT_TRUE(f.good()) << p;
}

/// The body of the first ```toml block at or after `from` (empty if none).
std::string toml_block(const std::string& page, size_t from) {
  const std::string open = "```toml\n", close = "\n```";
  const size_t a = page.find(open, from);
  if (a == std::string::npos) return {};
  const size_t b = page.find(close, a + open.size());
  if (b == std::string::npos) return {};
  return page.substr(a + open.size(), b - a - open.size()) + "\n";
}

/// The ```toml block following the line that names `file` ("`file`:").
std::string named_block(const std::string& page, const std::string& file) {
  const size_t at = page.find("\n`" + file + "`:\n");
  return at == std::string::npos ? std::string{} : toml_block(page, at);
}

/// Removes every [[connector]] table whose name starts with `prefix`.
std::string without_connectors(const std::string& toml, const std::string& prefix, int& removed) {
  std::string out;
  size_t pos = 0;
  removed = 0;
  while (pos < toml.size()) {
    size_t next = toml.find("\n[", pos + 1);  // the next table header (or comment-free end)
    if (next == std::string::npos) next = toml.size();
    else ++next;
    const std::string table = toml.substr(pos, next - pos);
    if (table.rfind("[[connector]]", 0) == 0 && table.find("name = \"" + prefix) != std::string::npos) {
      ++removed;
    } else {
      out += table;
    }
    pos = next;
  }
  return out;
}

struct Expect {
  int nq, ni;
};

void load_and_run(const fs::path& car, Expect e) {
  LoadResult r = load_assembly(car);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  for (const char* numerics : {"listing", "exact"}) {
    r.spec.solver.numerics = numerics;
    Diagnostics diag;
    const auto m = assemble(r.spec, diag);
    ASSERT_TRUE(m) << diag.text();
    EXPECT_EQ(m->nq, e.nq);
    EXPECT_EQ(m->ni, e.ni);
    EXPECT_EQ(m->axle_x.size(), 4u);
    auto rail = make_rail_input(r.spec.rail, *m, r.spec.solver.speed, r.spec.solver.step);
    RunSettings s;
    s.step = r.spec.solver.step;
    s.duration = 0.5;
    const RunOutput out = run(*m, *rail, s);
    EXPECT_EQ(out.steps, 5000);
    for (size_t i = 0; i < out.y.size(); ++i) ASSERT_TRUE(std::isfinite(out.y[i])) << numerics << " state " << i;
    // Started near rest on a 12.7 mm input at 20 m/s: the carbody moves, but by
    // centimetres, not metres (a sign error in the example would throw it off).
    const int zc = m->dof("carbody.vertical");
    ASSERT_GE(zc, 0);
    EXPECT_GT(std::abs(out.ymax[zc]), 1e-4) << numerics;
    EXPECT_LT(std::abs(out.ymax[zc]), 0.05) << numerics;
  }
}

class DocExample : public ::testing::Test {
 protected:
  void SetUp() override {
    page_ = read(fs::path(RAILCAR_DOCS_DIR) / "assembly-format.md");
    ASSERT_FALSE(page_.empty());
    truck_ = named_block(page_, "simple_truck.toml");
    car_ = named_block(page_, "simple_car.toml");
    ASSERT_NE(truck_.find("[truck]"), std::string::npos) << "no simple_truck.toml block in docs/assembly-format.md";
    ASSERT_NE(car_.find("[car]"), std::string::npos) << "no simple_car.toml block in docs/assembly-format.md";
    dir_ = fs::temp_directory_path() / ("railcar_doc_example_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string page_, truck_, car_;
  fs::path dir_;
};

TEST_F(DocExample, WorkedExampleLoadsAndRunsHalfASecond) {
  write(dir_ / "simple_truck.toml", truck_);
  write(dir_ / "simple_car.toml", car_);
  load_and_run(dir_ / "simple_car.toml", {28, 28});  // "6 + 2 x 11 = 28 DOFs, all independent"
}

TEST_F(DocExample, ConstraintVariantLoadsAndRunsHalfASecond) {
  const size_t at = page_.find("\n`simple_car.toml`:\n");
  const std::string constraint = toml_block(page_, page_.find("```toml", at) + 1);
  ASSERT_NE(constraint.find("[[constraint]]"), std::string::npos) << "no constraint block after the car file";
  int removed = 0;
  const std::string truck = without_connectors(truck_, "pedestal_", removed);
  EXPECT_EQ(removed, 4);
  write(dir_ / "simple_truck.toml", truck + "\n" + constraint);
  write(dir_ / "simple_car.toml", car_);
  load_and_run(dir_ / "simple_car.toml", {28, 20});  // "28 - 8 = 20 independent DOFs"
}

}  // namespace
}  // namespace railcar
