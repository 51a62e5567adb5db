// JSON literals of the output files (core/run/json_text.hpp), by hand.
#include <gtest/gtest.h>

#include <limits>

#include "core/run/json_text.hpp"

namespace railcar {
namespace {

TEST(JsonText, StringsEscapeQuotesBackslashesNewlinesAndControlCharacters) {
  EXPECT_EQ(json_string("wheel_front_right_lead"), "\"wheel_front_right_lead\"");
  EXPECT_EQ(json_string("a \"b\" \\c"), "\"a \\\"b\\\" \\\\c\"");
  EXPECT_EQ(json_string("line 1\nline 2"), "\"line 1\\nline 2\"");
  EXPECT_EQ(json_string(std::string("tab\there\x01\0", 10)), "\"tab\\u0009here\\u0001\\u0000\"");  // a NUL too
  EXPECT_EQ(json_string("0.636 \xc2\xb0"), "\"0.636 \xc2\xb0\"");  // UTF-8 passes through
}

TEST(JsonText, NumbersRoundTripAndNonFiniteValuesAreNull) {
  EXPECT_EQ(json_number(7.0), "7");
  EXPECT_EQ(json_number(0.1), "0.10000000000000001");  // %.17g: the double's exact reading
  EXPECT_EQ(json_number(-1.25e-5), "-1.2500000000000001e-05");
  EXPECT_EQ(json_number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
}

}  // namespace
}  // namespace railcar
