#include "core/util/exact_number.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace railcar {

namespace {

/// printf's "%.17g" of v by std::to_chars with chars_format::general and
/// precision 17, which is specified as that printf conversion in the "C"
/// locale; both are exact (correctly rounded), so the text is the same byte
/// for byte (ExactNumber.CsvTextIsPrintfs17gByteForByte,
/// tests/run_metrics/json_text_test.cpp). write_g17's fallback.
char* to_chars_g17(char* out, double v) {
  return std::to_chars(out, out + kCsvNumberChars, v, std::chars_format::general, 17).ptr;
}

// GCC's and Clang's 128-bit integer (__extension__: no -Wpedantic note).
__extension__ using u128 = unsigned __int128;

// 5^p for 0 <= p <= 55, exactly (5^55 < 2^128).
constexpr int kMaxPow5 = 55;
constexpr std::array<u128, kMaxPow5 + 1> kPow5 = [] {
  std::array<u128, kMaxPow5 + 1> a{};
  a[0] = 1;
  for (int i = 1; i <= kMaxPow5; ++i) a[static_cast<size_t>(i)] = a[static_cast<size_t>(i) - 1] * 5;
  return a;
}();
constexpr std::uint64_t kTen16 = 10000000000000000ULL, kTen17 = 100000000000000000ULL;

/// floor(m 5^p 2^t) (t = e + p: m 2^e 10^p) in exact integer arithmetic, and
/// whether the rest is a half or more (half) and more than a half (half and
/// sticky); false if the floor does not fit in 64 bits.
bool scaled(std::uint64_t m, int p, int t, std::uint64_t& q, bool& half, bool& sticky) {
  // P = m 5^p as three 64-bit words, w[0] the lowest (m < 2^53: P < 2^181).
  const u128 f = kPow5[static_cast<size_t>(p)];
  const u128 lo = static_cast<u128>(m) * static_cast<std::uint64_t>(f);
  const u128 hi = static_cast<u128>(m) * static_cast<std::uint64_t>(f >> 64);
  const u128 mid = (lo >> 64) + static_cast<std::uint64_t>(hi);  // no overflow: < 2^65
  const std::uint64_t w[4] = {static_cast<std::uint64_t>(lo), static_cast<std::uint64_t>(mid),
                              static_cast<std::uint64_t>(hi >> 64) + static_cast<std::uint64_t>(mid >> 64), 0};
  if (t >= 0) {  // P 2^t, exact
    if (w[1] != 0 || w[2] != 0 || t >= 64 || (w[0] >> (63 - t)) >> 1 != 0) return false;
    q = w[0] << t;
    half = sticky = false;
    return true;
  }
  const int s = -t;  // q = P >> s
  if (s > 128) return false;
  const int i = s / 64, off = s % 64;
  if (i + 1 < 3 && (off == 0 ? w[i + 1] != 0 : (w[i + 1] >> off) != 0)) return false;  // the floor needs more than 64 bits
  if (i + 2 < 4 && w[i + 2] != 0) return false;
  q = off == 0 ? w[i] : (w[i] >> off) | (w[i + 1] << (64 - off));
  const int h = s - 1, hi_word = h / 64, hi_off = h % 64;  // the half's bit, and the bits below it
  half = (w[hi_word] >> hi_off) & 1;
  bool below = (w[hi_word] & ((std::uint64_t{1} << hi_off) - 1)) != 0;
  for (int j = 0; j < hi_word; ++j) below = below || w[j] != 0;
  sticky = below;
  return true;
}

// "00" "01" ... "99": two digits a lookup.
constexpr std::array<char, 200> kPairs = [] {
  std::array<char, 200> a{};
  for (int i = 0; i < 100; ++i) a[static_cast<size_t>(2 * i)] = static_cast<char>('0' + i / 10), a[static_cast<size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
  return a;
}();

/// x < 10000 as four digits at p.
inline void put4(char* p, std::uint32_t x) {
  std::memcpy(p, kPairs.data() + 2 * (x / 100), 2);
  std::memcpy(p + 2, kPairs.data() + 2 * (x % 100), 2);
}

/// printf's "%.17g" of v: v's 17 significant digits correctly rounded (to
/// nearest, ties to even, as glibc's printf and to_chars), by exact integer
/// arithmetic on v = m 2^e for 1e-39 < |v| < 1e17 (every value a run's history
/// holds but its exact zeros: a quarter of to_chars' cost), to_chars outside
/// that range and for zeros, infinities and NaN; then printf's choice of %f
/// or %e style by the rounded exponent X (%f for -4 <= X < 17), trailing
/// zeros and a bare point removed. The same text as to_chars and printf for
/// every double (ExactNumber.TheFastCsvTextIsPrintfs17gInEveryRangeAndTie).
char* write_g17(char* out, double v) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0 || biased == 0x7ff) return to_chars_g17(out, v);  // zeros, subnormals, infinities, NaN
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  const int e = biased - 1075;  // |v| = m 2^e, 2^52 <= m < 2^53
  // floor((e + 52) log10 2) <= X0 = floor(log10 |v|) <= that + 1 (|v| < 2^(e + 53)).
  int k = ((e + 52) * 78913) >> 18;
  std::uint64_t q = 0;
  bool half = false, sticky = false, found = false;
  for (int pass = 0; pass < 2 && !found; ++pass) {
    const int p = 16 - k;  // q = floor(|v| 10^p): 17 digits when k = X0
    if (p < 0 || p > kMaxPow5 || !scaled(m, p, e + p, q, half, sticky)) return to_chars_g17(out, v);
    if (q < kTen16) return to_chars_g17(out, v);  // not expected: k above X0
    if (q >= kTen17) ++k;
    else found = true;
  }
  if (!found) return to_chars_g17(out, v);
  std::uint64_t n = q + (half && (sticky || (q & 1)));
  // Rounded up to the next power of ten (v within 5e-18 of it, relatively):
  // the double nearest 1e-14 is below it, 9.99999999999999998...e-15.
  if (n == kTen17) n = kTen16, ++k;
  // The 17 digits in four independent groups of four (and the first), each
  // group as two pairs from a table: no chain of 17 dependent divisions. The
  // rest of d is '0's, so that the copies below can be of fixed lengths.
  char d[48];
  std::memset(d, '0', sizeof d);
  d[0] = static_cast<char>('0' + n / kTen16);
  const std::uint64_t r = n % kTen16;
  const auto hi = static_cast<std::uint32_t>(r / 100000000), lo = static_cast<std::uint32_t>(r % 100000000);
  put4(d + 1, hi / 10000), put4(d + 5, hi % 10000), put4(d + 9, lo / 10000), put4(d + 13, lo % 10000);
  int last = 16;  // the last digit kept: trailing zeros go
  while (last > 0 && d[last] == '0') --last;
  if (v < 0) *out++ = '-';
  if (k < -4 || k >= 17) {  // %e style: d.dddde+XX
    out[0] = d[0], out[1] = '.';
    std::memcpy(out + 2, d + 1, 16);
    out += last > 0 ? last + 2 : 1;
    *out++ = 'e';
    *out++ = k < 0 ? '-' : '+';
    const int x = k < 0 ? -k : k;
    if (x >= 100) *out++ = static_cast<char>('0' + x / 100);
    *out++ = static_cast<char>('0' + x / 10 % 10);
    *out++ = static_cast<char>('0' + x % 10);
    return out;
  }
  if (k >= 0) {  // %f style, digits 0..k before the point
    std::memcpy(out, d, 17);
    out[k + 1] = '.';
    std::memcpy(out + k + 2, d + k + 1, 16);
    return out + (last > k ? last + 2 : k + 1);
  }
  std::memcpy(out, "0.000", 5);  // 0.ddd for k = -1 up to 0.000ddd for k = -4
  std::memcpy(out + 1 - k, d, 17);
  return out + 2 - k + last;
}

std::string g17(double v) {
  char buf[kCsvNumberChars];
  return std::string(buf, write_g17(buf, v));
}

}  // namespace

std::string exact_number(double v, NumberForm form) {
  switch (form) {
    case NumberForm::csv:
      if (std::isnan(v)) return "nan";  // not "-nan": a NaN's sign means nothing
      return g17(v);
    case NumberForm::gnuplot: return std::isfinite(v) ? g17(v) : "NaN";
    case NumberForm::shortest: {
      if (std::isnan(v)) return "nan";
      char buf[40];
      const auto r = std::to_chars(buf, buf + sizeof buf, v);
      return std::string(buf, r.ptr);
    }
    case NumberForm::json: return nlohmann::json(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr)).dump();
  }
  return g17(v);
}

char* write_csv_number(char* out, double v) {
  if (std::isnan(v)) {  // not "-nan": a NaN's sign means nothing
    std::memcpy(out, "nan", 3);
    return out + 3;
  }
  return write_g17(out, v);
}

std::optional<double> read_exact_number(std::string_view text) {
  const std::string s(text);  // strtod needs the terminating NUL
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0') return std::nullopt;
  return v;
}

}  // namespace railcar
