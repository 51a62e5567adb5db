// Clearance spring (suspension bottoming, lateral stops; listing CFSR1V, CFSR1L):
// no force inside -compression_clearance <= d <= tension_clearance; outside it,
// K*d (listing law) or K*(d - clearance) (continuous law). The names follow the
// listing's test `D > CSVT (tensile) .OR. D < -CSVC (compressive)`.
#pragma once

#include "components/connectors/clearance_law.hpp"

namespace railcar {

inline double clearance_spring_force(double stiffness, double tension_clearance, double compression_clearance,
                                     ClearanceLaw law, double d) {
  if (d > tension_clearance) return law == ClearanceLaw::listing ? stiffness * d : stiffness * (d - tension_clearance);
  if (d < -compression_clearance)
    return law == ClearanceLaw::listing ? stiffness * d : stiffness * (d + compression_clearance);
  return 0.0;
}

}  // namespace railcar
