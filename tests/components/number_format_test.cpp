// The one number formatter (components/schema/number_format.hpp), on hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "components/schema/number_format.hpp"

namespace railcar {
namespace {

TEST(NumberFormat, ExactKeepsTheSixDigitFormWhereItReadsBack) {
  EXPECT_EQ(exact(1e7), "1e+07");
  EXPECT_EQ(exact(1e-6), "1e-06");
  EXPECT_EQ(exact(1000.0), "1000");  // not 1e+03
  EXPECT_EQ(exact(100000.0), "100000");
  EXPECT_EQ(exact(-850.0), "-850");
  EXPECT_EQ(exact(0.007), "0.007");
  EXPECT_EQ(exact(0.0), "0");
}

TEST(NumberFormat, ExactShowsEveryDigitThatTellsAValueFromItsBound) {
  const double above = std::nextafter(1e7, 2e7);  // 10000000.000000002
  EXPECT_EQ(exact(above), "10000000.000000002");
  EXPECT_EQ(std::strtod(exact(above).c_str(), nullptr), above);
  EXPECT_EQ(exact(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(exact(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(exact(1684568.3072916667), "1684568.3072916667");
}

TEST(NumberFormat, NonFiniteValuesAreWords) {
  EXPECT_EQ(exact(std::nan("")), "nan");
  EXPECT_EQ(exact(-std::nan("")), "nan");  // a NaN's sign means nothing
  EXPECT_EQ(exact(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(significant(-std::numeric_limits<double>::infinity(), 6), "-inf");
}

TEST(NumberFormat, SignificantRoundsToTheDigitsAsked) {
  EXPECT_EQ(significant(0.000120277345, 6), "0.000120277");
  EXPECT_EQ(significant(0.000120277345, 3), "0.00012");
  EXPECT_EQ(significant(1e300, 6), "1e+300");
}

}  // namespace
}  // namespace railcar
