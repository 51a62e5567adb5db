#include "core/loader/decimal_sum.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/exact_number.hpp"

namespace railcar {
namespace loader_detail {

namespace {

/// digits x 10^exponent, with a sign.
struct Decimal {
  bool negative = false;
  std::string digits;  // no leading zeros but "0"
  int exponent = 0;
};

/// The shortest text of a finite double ("-13.745", "1e-05") as a Decimal.
Decimal decimal_of(double v) {
  const std::string text = exact_number(v, NumberForm::shortest);
  Decimal d;
  size_t i = 0;
  if (text[i] == '-') d.negative = true, ++i;
  int fraction = 0;
  bool after_point = false;
  for (; i < text.size() && text[i] != 'e'; ++i) {
    if (text[i] == '.') {
      after_point = true;
      continue;
    }
    d.digits += text[i];
    if (after_point) ++fraction;
  }
  d.exponent = (i < text.size() ? std::stoi(text.substr(i + 1)) : 0) - fraction;
  d.digits.erase(0, std::min(d.digits.find_first_not_of('0'), d.digits.size() - 1));
  return d;
}

/// |x| >= |y| for digit strings of equal exponent.
bool not_smaller(const std::string& x, const std::string& y) {
  return x.size() != y.size() ? x.size() > y.size() : x >= y;
}

std::string added(const std::string& x, const std::string& y) {  // x + y, digit strings
  std::string out;
  int carry = 0;
  for (size_t i = 0; i < std::max(x.size(), y.size()) || carry; ++i) {
    const int s = carry + (i < x.size() ? x[x.size() - 1 - i] - '0' : 0) + (i < y.size() ? y[y.size() - 1 - i] - '0' : 0);
    out += static_cast<char>('0' + s % 10);
    carry = s / 10;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::string subtracted(const std::string& x, const std::string& y) {  // x - y, x >= y
  std::string out;
  int borrow = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    int s = (x[x.size() - 1 - i] - '0') - borrow - (i < y.size() ? y[y.size() - 1 - i] - '0' : 0);
    borrow = s < 0;
    out += static_cast<char>('0' + s + 10 * borrow);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace

double decimal_sum(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b) || a == 0.0 || b == 0.0) return a + b;  // exact, or nothing to keep
  Decimal x = decimal_of(a), y = decimal_of(b);
  const int exponent = std::min(x.exponent, y.exponent);
  x.digits.append(static_cast<size_t>(x.exponent - exponent), '0');
  y.digits.append(static_cast<size_t>(y.exponent - exponent), '0');
  std::string digits;
  bool negative = x.negative;
  if (x.negative == y.negative) {
    digits = added(x.digits, y.digits);
  } else if (not_smaller(x.digits, y.digits)) {
    digits = subtracted(x.digits, y.digits);
  } else {
    digits = subtracted(y.digits, x.digits);
    negative = y.negative;
  }
  const auto v = read_exact_number((negative ? "-" : "") + digits + "e" + std::to_string(exponent));
  return v ? *v : a + b;
}

}  // namespace loader_detail
}  // namespace railcar
