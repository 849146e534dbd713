// Exact rationals from text. The digits go straight into GMP integers; no
// value ever passes through a double, so "0.1" is 1/10 and not
// 3602879701896397/36028797018963968.
//
// Size limits are enforced from the digit counts before any big number is
// built: "1e999999" is refused after scanning seven characters, not after
// computing a million-digit power of ten.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "io/quoted.h"
#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

namespace partfeed {
namespace {

// Larger exponents cannot be meant as coordinates, and capping them keeps the
// exponent arithmetic below far from overflow whatever the text length.
constexpr std::int64_t max_exponent = 100000;

// Bounds on log2(10) and log2(5) chosen so that the bit estimates below are
// never larger than the exact bit counts: a value is refused early only when
// it certainly exceeds the limit.
constexpr double log2_10_below = 3.3219;
constexpr double log2_10_above = 3.3220;
constexpr double log2_5_above = 2.3220;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string describe_character(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte > 0x20 && byte < 0x7f) return std::string("'") + c + "'";
  static const char* const hex = "0123456789abcdef";
  return std::string("byte 0x") + hex[byte >> 4] + hex[byte & 0xf];
}

bool has_white_space(const std::string& text) { return text.find_first_of(" \t\n\r\f\v") != std::string::npos; }

// White space is never part of a number, so any text holding some is refused
// somewhere; saying so is clearer than naming the first character that failed.
[[noreturn]] void reject(const std::string& text, const std::string& reason) {
  throw Parse_error("invalid number " + io::quoted(text) + ": " +
                    (has_white_space(text) ? std::string("white space is not allowed") : reason));
}

[[noreturn]] void reject_at(const std::string& text, std::size_t index, const std::string& expected) {
  reject(text, "expected " + expected + " at character " + std::to_string(index + 1) + ", found " +
                   describe_character(text[index]));
}

[[noreturn]] void refuse_size(const std::string& text, const std::string& what, double bits, std::size_t max_bits) {
  throw Limit_exceeded("number " + io::quoted(text) + " " + what + " " + std::to_string(static_cast<std::uint64_t>(bits)) +
                       " bits (numerator plus denominator), more than the limit of " + std::to_string(max_bits));
}

// Bits of a positive integer x, at least, given a lower bound on log2(x):
// the bit count is floor(log2(x)) + 1.
double bits_at_least(double log2_lower_bound) {
  return log2_lower_bound > 0 ? std::floor(log2_lower_bound) + 1 : 1;
}

// log2 of an integer with `digits` significant decimal digits, at least.
double log2_at_least(std::size_t digits) { return static_cast<double>(digits - 1) * log2_10_below; }

std::size_t bits_of(const mpz_class& n) { return mpz_sizeinbase(n.get_mpz_t(), 2); }

std::size_t bits_of(const Rational& q) { return bits_of(q.get_num()) + bits_of(q.get_den()); }

std::string_view strip_leading_zeros(std::string_view digits) {
  const std::size_t first = digits.find_first_not_of('0');
  return first == std::string_view::npos ? std::string_view() : digits.substr(first);
}

mpz_class integer_from_digits(std::string_view digits) {
  mpz_class n;
  if (!digits.empty()) n.set_str(std::string(digits), 10);
  return n;
}

// The decimal exponent; refuses huge ones before they are ever used.
std::int64_t exponent_value(const std::string& text, bool negative, std::string_view digits) {
  const std::string_view significant = strip_leading_zeros(digits);
  std::int64_t value = 0;
  for (char c : significant) {
    value = value * 10 + (c - '0');
    if (value > max_exponent)
      throw Limit_exceeded("number " + io::quoted(text) + " has an exponent beyond -" + std::to_string(max_exponent) +
                           " .. " + std::to_string(max_exponent));
  }
  return negative ? -value : value;
}

// Most coordinates have a few digits: they are built in machine words,
// without temporary big numbers (a million-vertex file is mostly these).
constexpr std::size_t fast_digits = std::numeric_limits<unsigned long>::digits10;

unsigned long power_of_ten(std::size_t exponent) {
  unsigned long power = 1;
  for (std::size_t i = 0; i < exponent; ++i) power *= 10;
  return power;
}

// M * 10^scale with M of at most fast_digits digits and |scale| at most fast_digits.
Rational small_decimal_value(const std::string& text, bool negative, std::string_view m, std::int64_t scale,
                             std::size_t max_bits) {
  unsigned long value_of_m = 0;
  for (char c : m) value_of_m = value_of_m * 10 + static_cast<unsigned long>(c - '0');
  Rational value;
  mpz_set_ui(value.get_num_mpz_t(), value_of_m);
  if (scale >= 0) {
    mpz_mul_ui(value.get_num_mpz_t(), value.get_num_mpz_t(), power_of_ten(static_cast<std::size_t>(scale)));
  } else {
    mpz_set_ui(value.get_den_mpz_t(), power_of_ten(static_cast<std::size_t>(-scale)));
    value.canonicalize();
  }
  const std::size_t bits = bits_of(value);
  if (bits > max_bits) refuse_size(text, "needs", static_cast<double>(bits), max_bits);
  if (negative) mpq_neg(value.get_mpq_t(), value.get_mpq_t());
  return value;
}

// sign * (integer_digits.fraction_digits) * 10^exponent, exactly.
Rational decimal_value(const std::string& text, bool negative, std::string_view integer_digits,
                       std::string_view fraction_digits, std::int64_t exponent, std::size_t max_bits) {
  // value = M * 10^scale, with M the digits without leading or trailing
  // zeros. Copying the digits costs no more than the text already did.
  std::string all_digits;
  all_digits.reserve(integer_digits.size() + fraction_digits.size());
  all_digits.append(integer_digits).append(fraction_digits);
  const std::size_t first = all_digits.find_first_not_of('0');
  if (first == std::string::npos) {
    constexpr std::size_t zero_bits = 2;  // numerator 0 and denominator 1
    if (zero_bits > max_bits) refuse_size(text, "needs", zero_bits, max_bits);
    return Rational(0);
  }
  const std::size_t last = all_digits.find_last_not_of('0');
  const std::size_t trailing_zeros = all_digits.size() - 1 - last;
  const std::size_t digits = last + 1 - first;
  const std::int64_t scale =
      exponent - static_cast<std::int64_t>(fraction_digits.size()) + static_cast<std::int64_t>(trailing_zeros);

  // For scale < 0 the reduced denominator is 10^k / g with g = gcd(M, 10^k).
  // M is not divisible by 10, so g is at most 5^k, and g is at most M: the
  // denominator is at least 2^k and at least 10^k / M, the numerator at
  // least M / 5^k.
  double estimate = 0;
  if (scale >= 0) {
    estimate = bits_at_least(log2_at_least(digits) + static_cast<double>(scale) * log2_10_below) + 1;
  } else {
    const double k = -static_cast<double>(scale);
    const double log2_m_above = static_cast<double>(digits) * log2_10_above;
    const double denominator = std::max(k, k * log2_10_below - log2_m_above);
    estimate = bits_at_least(denominator) + bits_at_least(log2_at_least(digits) - k * log2_5_above);
  }
  if (estimate > static_cast<double>(max_bits)) refuse_size(text, "needs at least", estimate, max_bits);

  const std::string_view significant = std::string_view(all_digits).substr(first, digits);
  if (digits <= fast_digits && scale >= -static_cast<std::int64_t>(fast_digits) &&
      scale <= static_cast<std::int64_t>(fast_digits))
    return small_decimal_value(text, negative, significant, scale, max_bits);
  const mpz_class m = integer_from_digits(significant);
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(scale >= 0 ? scale : -scale));
  Rational value;
  if (scale >= 0) {
    value = Rational(m * power);
  } else {
    value = Rational(m, power);
    value.canonicalize();
  }
  const std::size_t bits = bits_of(value);
  if (bits > max_bits) refuse_size(text, "needs", static_cast<double>(bits), max_bits);
  return negative ? Rational(-value) : value;
}

// sign * p / q. The limit applies to p and q as written: checking the
// reduced form would mean computing a gcd of numbers of any size first.
Rational fraction_value(const std::string& text, bool negative, std::string_view p_digits, std::string_view q_digits,
                        std::size_t max_bits) {
  const std::string_view p = strip_leading_zeros(p_digits);
  const std::string_view q = strip_leading_zeros(q_digits);
  if (q.empty()) reject(text, "the denominator is zero");
  const double estimate = (p.empty() ? 1 : bits_at_least(log2_at_least(p.size()))) + bits_at_least(log2_at_least(q.size()));
  if (estimate > static_cast<double>(max_bits)) refuse_size(text, "as written needs at least", estimate, max_bits);
  const mpz_class numerator = integer_from_digits(p);
  const mpz_class denominator = integer_from_digits(q);
  const std::size_t bits = bits_of(numerator) + bits_of(denominator);
  if (bits > max_bits) refuse_size(text, "as written needs", static_cast<double>(bits), max_bits);
  Rational value(numerator, denominator);
  value.canonicalize();
  return negative ? Rational(-value) : value;
}

bool is_non_finite_word(const std::string& text) {
  std::string word;
  for (char c : text) word += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.erase(0, 1);
  return word == "nan" || word == "inf" || word == "infinity";
}

}  // namespace

Rational parse_rational(const std::string& text, std::size_t max_bits) {
  if (text.empty()) reject(text, "the text is empty");

  const std::size_t n = text.size();
  std::size_t i = 0;
  bool negative = false;
  if (text[i] == '+' || text[i] == '-') {
    negative = text[i] == '-';
    ++i;
  }
  if (i < n && (text[i] == 'n' || text[i] == 'N' || text[i] == 'i' || text[i] == 'I') && is_non_finite_word(text))
    reject(text, "NaN and infinity are not finite numbers");
  const std::size_t integer_begin = i;
  while (i < n && is_digit(text[i])) ++i;
  const std::string_view integer_digits = std::string_view(text).substr(integer_begin, i - integer_begin);

  if (i < n && text[i] == '/') {
    if (integer_digits.empty()) reject(text, "a fraction p/q needs an integer p before '/'");
    const std::size_t q_begin = i + 1;
    if (q_begin == n) reject(text, "a fraction p/q needs an integer q after '/'");
    if (text[q_begin] == '+' || text[q_begin] == '-') reject(text, "only the numerator p of a fraction p/q may have a sign");
    for (std::size_t j = q_begin; j < n; ++j)
      if (!is_digit(text[j])) reject_at(text, j, "a digit of the denominator");
    return fraction_value(text, negative, integer_digits, std::string_view(text).substr(q_begin), max_bits);
  }

  std::string_view fraction_digits;
  if (i < n && text[i] == '.') {
    const std::size_t fraction_begin = ++i;
    while (i < n && is_digit(text[i])) ++i;
    fraction_digits = std::string_view(text).substr(fraction_begin, i - fraction_begin);
  }
  if (integer_digits.empty() && fraction_digits.empty()) {
    if (i == n) reject(text, "it has no digits");
    reject_at(text, i, "a digit");
  }

  std::int64_t exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
      exponent_negative = text[i] == '-';
      ++i;
    }
    const std::size_t exponent_begin = i;
    while (i < n && is_digit(text[i])) ++i;
    if (i == exponent_begin) {
      if (i == n) reject(text, "the exponent has no digits");
      reject_at(text, i, "a digit of the exponent");
    }
    if (i == n)
      exponent = exponent_value(text, exponent_negative,
                                std::string_view(text).substr(exponent_begin, i - exponent_begin));
  }

  if (i < n) {
    if (text[i] == '/') reject(text, "a fraction p/q needs integers p and q");
    if ((text[i] == 'x' || text[i] == 'X') && integer_digits == "0" && i == integer_begin + 1)
      reject(text, "hexadecimal numbers are not supported");
    reject_at(text, i, "a digit, '.', an exponent or the end");
  }
  return decimal_value(text, negative, integer_digits, fraction_digits, exponent, max_bits);
}

}  // namespace partfeed
