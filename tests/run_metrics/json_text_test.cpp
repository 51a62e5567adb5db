// JSON literals of the output files (core/output/json_text.hpp, nlohmann-json), by
// hand, and the round trip the bit-for-bit comparisons rely on: every double
// written reads back as the same double.
#include <gtest/gtest.h>

#include <vector>

#include <cstdio>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/output/json_text.hpp"
#include "core/util/exact_number.hpp"

namespace railcar {
namespace {

TEST(JsonText, StringsEscapeQuotesBackslashesNewlinesAndControlCharacters) {
  EXPECT_EQ(json_string("wheel_front_right_lead"), "\"wheel_front_right_lead\"");
  EXPECT_EQ(json_string("a \"b\" \\c"), "\"a \\\"b\\\" \\\\c\"");
  EXPECT_EQ(json_string("line 1\nline 2"), "\"line 1\\nline 2\"");
  EXPECT_EQ(json_string(std::string("tab\there\x01\0", 10)), "\"tab\\there\\u0001\\u0000\"");  // a NUL too
  EXPECT_EQ(json_string("0.636 \xc2\xb0"), "\"0.636 \xc2\xb0\"");  // UTF-8 passes through
  EXPECT_EQ(json_string("bad \xff byte"), "\"bad \xef\xbf\xbd byte\"");  // not UTF-8: U+FFFD, still valid JSON
}

TEST(JsonText, NumbersAreTheShortestTextThatReadsBackAndNonFiniteValuesAreNull) {
  EXPECT_EQ(exact_number(7.0, NumberForm::json), "7.0");
  EXPECT_EQ(exact_number(0.1, NumberForm::json), "0.1");
  EXPECT_EQ(exact_number(-1.25e-5, NumberForm::json), "-1.25e-05");
  EXPECT_EQ(exact_number(0.1 + 0.2, NumberForm::json), "0.30000000000000004");  // not 0.3: another double
  EXPECT_EQ(exact_number(std::numeric_limits<double>::quiet_NaN(), NumberForm::json), "null");
  EXPECT_EQ(exact_number(-std::numeric_limits<double>::infinity(), NumberForm::json), "null");
  EXPECT_TRUE(json_value(std::numeric_limits<double>::infinity()).is_null());
}

/// The bits of a double (equal bits: equal doubles, -0.0 told from 0.0).
std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(JsonText, EveryFiniteDoubleReadsBackBitForBit) {
  // Random bit patterns cover every exponent (subnormals too), plus the edges.
  std::mt19937_64 gen(17);
  std::vector<double> values = {0.0, -0.0, std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::max(),
                                124589.9, 1e-4, 5.0, 0.29999999999999999};
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t b = gen();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  for (double v : values) {
    const Json back = Json::parse(exact_number(v, NumberForm::json));
    ASSERT_TRUE(back.is_number_float()) << exact_number(v, NumberForm::json);
    ASSERT_EQ(bits(back.get<double>()), bits(v)) << exact_number(v, NumberForm::json);
  }
  // Inside an object written whole, too.
  const Json o = Json{{"b", 0.1}, {"a", 1.0 / 3.0}};
  const std::string text = json_text(o);
  EXPECT_EQ(text.substr(0, 10), "{\"b\":0.1,\"");  // insertion order kept (ordered_json)
  EXPECT_EQ(bits(Json::parse(text)["a"].get<double>()), bits(1.0 / 3.0));
}

TEST(ExactNumber, CsvTextIsPrintfs17gByteForByte) {
  // The CSV form (history.csv, ymax.csv) is "%.17g" made by std::to_chars: the
  // same text as snprintf for every kind of double (random bit patterns over
  // every exponent, subnormals, powers of two and their neighbours, halfway
  // cases of 17 digits, zeros and infinities).
  auto printf17 = [](double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-300, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                0.13080000000000191, 123456789012345678.0, 1e16, 1e17, 9.9999999999999995e-5};
  for (int e = -1074; e <= 1023; e += 7) {
    const double p = std::ldexp(1.0, e);
    values.insert(values.end(), {p, std::nextafter(p, 0.0), std::nextafter(p, 2 * p + 1)});
  }
  std::mt19937_64 rng(26);
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isnan(v)) values.push_back(v);
  }
  for (int i = 0; i < 20000; ++i) values.push_back(std::ldexp(static_cast<double>(rng() >> 11), -60 + i % 80));
  for (double v : values) ASSERT_EQ(exact_number(v, NumberForm::csv), printf17(v)) << printf17(v);
}

TEST(ExactNumber, TheFastCsvTextIsPrintfs17gInEveryRangeAndTie) {
  // write_csv_number computes the 17 digits by integer arithmetic for
  // 1e-39 < |v| < 1e17 and hands the rest to to_chars: the same text as
  // snprintf's "%.17g" (and as exact_number's string) in every binade of that
  // range and across its edges, at every power of ten and its neighbours
  // (where the rounding can carry into a new digit: the double nearest 1e-14,
  // 9.99999999999999998...e-15, is "1e-14"), and
  // on exact ties of the 17th digit (v = n / 2^j whose exact decimal text has
  // 18 significant digits ending in 5: rounded to even), counted so that the
  // test cannot pass without them.
  auto printf17 = [](double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  auto written = [](double v) {
    char buf[kCsvNumberChars];
    return std::string(buf, write_csv_number(buf, v));
  };
  std::vector<double> values = {0.0, -0.0, 1.0, 0.5, 1e-4, 9.9999999999999991e-05, 1e17, 99999999999999984.0,
                                1e16, 9999999999999998.0, 1e-39, 1e-40, 0.13080000000000191,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::mt19937_64 rng(2612);
  for (int e = -140; e <= 60; ++e)  // every binade from 2^-140 (1.4e-42) to 2^60 (1.2e18), 400 mantissas each
    for (int i = 0; i < 400; ++i) values.push_back(std::ldexp(1.0 + static_cast<double>(rng() >> 12) * 0x1p-52, e));
  for (int k = -45; k <= 20; ++k) {
    double p = std::strtod(("1e" + std::to_string(k)).c_str(), nullptr);
    for (int j = 0; j < 4; ++j) values.push_back(p), p = std::nextafter(p, 0.0);
    p = std::strtod(("1e" + std::to_string(k)).c_str(), nullptr);
    for (int j = 0; j < 4; ++j) p = std::nextafter(p, 1e300), values.push_back(p);
  }
  int ties = 0;
  for (int i = 0; i < 40000; ++i) {
    // n odd, 2^51 <= n < 2^53, j in 1..12: n / 2^j has j decimals (its text is exact at %.40g).
    const std::uint64_t n = ((rng() >> 11) | (std::uint64_t{1} << 51)) | 1;
    const double v = std::ldexp(static_cast<double>(n), -(1 + i % 12));
    char exact[64];
    std::snprintf(exact, sizeof exact, "%.40g", v);
    std::string digits;
    for (const char* c = exact; *c; ++c)
      if (*c >= '0' && *c <= '9') digits += *c;
    digits.erase(0, digits.find_first_not_of('0'));
    digits.erase(digits.find_last_not_of('0') + 1);
    if (digits.size() == 18 && digits.back() == '5') ++ties;
    values.push_back(v);
  }
  EXPECT_GT(ties, 1000);
  {  // the carry: 1e-14's double is below 10^-14, and its 17 digits round up to it
    char exact[40];
    std::snprintf(exact, sizeof exact, "%.20g", 1e-14);
    EXPECT_EQ(std::string(exact), "9.9999999999999999882e-15");
    EXPECT_EQ(written(1e-14), "1e-14");
  }
  for (double v : std::vector<double>(values)) values.push_back(-v);
  for (double v : values) {
    ASSERT_EQ(written(v), printf17(v)) << printf17(v);
    ASSERT_EQ(exact_number(v, NumberForm::csv), printf17(v)) << printf17(v);
  }
  EXPECT_EQ(written(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(written(-std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace railcar
