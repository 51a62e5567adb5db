// Sidebearer (listing FCBR1..FCBL2, eq. 3.4.19): a compression-only clearance
// spring between carbody and bolster. d = u_bolster - u_carbody (approach);
// no force until d exceeds the gap (CCB), then K*d (listing) or K*(d - gap).
#pragma once

#include "components/connectors/clearance_law.hpp"

namespace railcar {

inline double sidebearer_force(double stiffness, double gap, ClearanceLaw law, double d) {
  if (!(d > gap)) return 0.0;
  return law == ClearanceLaw::listing ? stiffness * d : stiffness * (d - gap);
}

}  // namespace railcar
