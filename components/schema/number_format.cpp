#include "components/schema/number_format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace railcar {

namespace {
const char* non_finite(double v) { return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf"; }
}  // namespace

// %.6g where that reads back as v (100000, 1e+07, 0.007, -850: fewer digits
// would switch %g to exponents, 1e+03), else the fewest digits up to 17 that do.
std::string exact(double v) {
  if (!std::isfinite(v)) return non_finite(v);
  for (int digits = 6; digits < 17; ++digits) {
    std::string s = significant(v, digits);
    if (std::strtod(s.c_str(), nullptr) == v) return s;
  }
  return significant(v, 17);  // 17 significant digits round-trip every double
}

std::string significant(double v, int digits) {
  if (!std::isfinite(v)) return non_finite(v);
  char b[48];  // %.17g of any double fits
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
std::string range_text(double lo, double hi, const std::string& unit) {
  std::string s = "[";
  s += exact(lo);
  s += ", ";
  s += exact(hi);
  s += "]";
  if (!unit.empty() && unit != "1") s += " " + unit;
  return s;
}

}  // namespace railcar
