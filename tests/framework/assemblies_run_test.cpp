// Every car file in assemblies/ (the truck sub-assemblies in assemblies/trucks/
// are read through them) loads, assembles and runs 0.5 s without NaN, with both
// numerics. New files are picked up by themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"

namespace railcar {
namespace {

TEST(Assemblies, EveryCarFileLoadsAndRunsHalfASecondWithoutNaN) {
  int cars = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RAILCAR_ASSEMBLIES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++cars;
    LoadResult r = load_assembly(entry.path());
    ASSERT_TRUE(r.ok()) << r.diagnostics.text();
    for (const char* numerics : {"listing", "exact"}) {
      r.spec.solver.numerics = numerics;
      Diagnostics diag;
      const auto m = assemble(r.spec, diag);
      ASSERT_TRUE(m) << entry.path() << "\n" << diag.text();
      auto rail = make_rail_input(r.spec.rail, *m, r.spec.solver.speed, r.spec.solver.step);
      RunSettings s;
      s.step = r.spec.solver.step;
      s.duration = 0.5;
      const RunOutput out = run(*m, *rail, s);
      EXPECT_EQ(out.steps, 5000) << entry.path();  // t_new = t + h by repeated addition stays just under 0.5
      for (size_t i = 0; i < out.y.size(); ++i)
        ASSERT_TRUE(std::isfinite(out.y[i])) << entry.path() << " " << numerics << " state " << i;
    }
  }
  EXPECT_GE(cars, 6);
}

}  // namespace
}  // namespace railcar
