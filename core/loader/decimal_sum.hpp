// Positions along a consist add as the decimal numbers they are written as: a
// car at x = 7.8 with a truck at 5.945 puts the truck at 13.745, the double
// that "13.745" reads as, which is what the consist written out by hand gives
// (5.945 + 7.8 in binary is 13.745000000000001).
#pragma once

namespace railcar {
namespace loader_detail {

/// a + b as their shortest round-trip decimal texts, added exactly, rounded once.
double decimal_sum(double a, double b);

}  // namespace loader_detail
}  // namespace railcar
