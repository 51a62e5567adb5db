// The one number formatter for messages and reports.
//   exact(v):  %.6g if that reads back as v, else %g with the fewest digits
//              that do, for
//              messages where the exact value matters: a range message shows
//              why 10000000.000000002 is beyond 1e+07; DBL_MAX is
//              1.7976931348623157e+308, not 309 digits.
//   significant(v, n): n significant digits (printf %.ng), for reports and
//              for messages about estimates where more digits mean nothing.
// Both print nan, inf and -inf for the non-finite values.
#pragma once

#include <string>

namespace railcar {

std::string exact(double v);
std::string significant(double v, int digits);
/// A valid range in messages: "[lo, hi] unit", both bounds exact(); no unit
/// for a dimensionless one (a schema's unit "1" or ""), "[0, 2]", not "[0, 2] 1".
std::string range_text(double lo, double hi, const std::string& unit);

}  // namespace railcar
