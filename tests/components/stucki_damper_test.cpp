// Stucki stabiliser: region 1, region 2, the breakpoint and the compression-only cut.
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double C1 = 3.5e6, C2 = 146000.0, C0 = 89000.0, VB = 0.0254;  // listing CSUSV1, CSUSV2, C0

TEST(StuckiDamper, RegionOneBelowTheBreakpoint) {
  EXPECT_DOUBLE_EQ(stucki_damper_force(C1, C2, C0, VB, 0.01), 3.5e4);  // 3.5e6 * 0.01
}

TEST(StuckiDamper, RegionTwoFromTheBreakpointOn) {
  EXPECT_DOUBLE_EQ(stucki_damper_force(C1, C2, C0, VB, 0.1), 14600.0 + 89000.0);
  // At v = v_b exactly the listing takes region 2 (IF VBS .LT. .0254 ... ELSE).
  EXPECT_DOUBLE_EQ(stucki_damper_force(C1, C2, C0, VB, VB), 146000.0 * 0.0254 + 89000.0);
}

TEST(StuckiDamper, NoForceInExtension) {
  EXPECT_EQ(stucki_damper_force(C1, C2, C0, VB, 0.0), 0.0);
  EXPECT_EQ(stucki_damper_force(C1, C2, C0, VB, -0.2), 0.0);
}

}  // namespace
}  // namespace railcar
