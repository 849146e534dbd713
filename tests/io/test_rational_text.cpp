// parse_rational: exact values from text, the forms it refuses, and the size
// limits that are enforced before any big number is built.

#include <chrono>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "partfeed/errors.h"
#include "partfeed/part_reader.h"

using Catch::Matchers::Contains;
using partfeed::Limit_exceeded;
using partfeed::Parse_error;
using partfeed::parse_rational;
using partfeed::Rational;

namespace {

Rational power_of_ten(unsigned long exponent) {
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, exponent);
  return Rational(power);
}

}  // namespace

TEST_CASE("decimals are exact, never rounded through binary floating point", "[io][rational]") {
  CHECK(parse_rational("0.1") == Rational(1, 10));
  CHECK(parse_rational("0.1") != Rational(0.1));  // the double 0.1 is not 1/10
  CHECK(parse_rational("12.5") == Rational(25, 2));
  CHECK(parse_rational(".5") == Rational(1, 2));
  CHECK(parse_rational("5.") == Rational(5));
  CHECK(parse_rational("-0.25") == Rational(-1, 4));
  CHECK(parse_rational("+3.0") == Rational(3));
  CHECK(parse_rational("0.50000000000000000000000000") == Rational(1, 2));
  CHECK(parse_rational("1200") == Rational(1200));
  CHECK(parse_rational("007") == Rational(7));
  CHECK(parse_rational("-0") == Rational(0));
  CHECK(parse_rational("0.000") == Rational(0));
}

TEST_CASE("exponents are exact", "[io][rational]") {
  CHECK(parse_rational("1e-30") == 1 / power_of_ten(30));
  CHECK(parse_rational("1e30") == power_of_ten(30));
  CHECK(parse_rational("2.5E+3") == Rational(2500));
  CHECK(parse_rational("1.5e-3") == Rational(3, 2000));
  CHECK(parse_rational("-12.34e1") == Rational(-617, 5));
  CHECK(parse_rational("0e99999") == Rational(0));
}

TEST_CASE("fractions p/q are exact and reduced", "[io][rational]") {
  CHECK(parse_rational("3/8") == Rational(3, 8));
  CHECK(parse_rational("-7/2") == Rational(-7, 2));
  CHECK(parse_rational("+1/3") == Rational(1, 3));
  const Rational six_quarters = parse_rational("6/4");
  CHECK(six_quarters.get_num() == 3);
  CHECK(six_quarters.get_den() == 2);
  CHECK(parse_rational("0/5") == Rational(0));
}

TEST_CASE("malformed numbers are refused with a message quoting the text", "[io][rational]") {
  struct Case {
    const char* text;
    const char* reason;
  };
  const Case cases[] = {
      {"", "the text is empty"},
      {"nan", "NaN and infinity are not finite numbers"},
      {"NaN", "NaN and infinity are not finite numbers"},
      {"inf", "NaN and infinity are not finite numbers"},
      {"-inf", "NaN and infinity are not finite numbers"},
      {"Infinity", "NaN and infinity are not finite numbers"},
      {"0x10", "hexadecimal numbers are not supported"},
      {"1/0", "the denominator is zero"},
      {"1/000", "the denominator is zero"},
      {"1e", "the exponent has no digits"},
      {"1e+", "the exponent has no digits"},
      {"1ex", "expected a digit of the exponent at character 3, found 'x'"},
      {"--1", "expected a digit at character 2, found '-'"},
      {" 1", "white space is not allowed"},
      {"1 ", "white space is not allowed"},
      {"1 /2", "white space is not allowed"},
      {"1/-2", "only the numerator p of a fraction p/q may have a sign"},
      {"1.5/2", "a fraction p/q needs integers p and q"},
      {"1e3/2", "a fraction p/q needs integers p and q"},
      {"/2", "a fraction p/q needs an integer p before '/'"},
      {"1/", "a fraction p/q needs an integer q after '/'"},
      {"1/2/3", "expected a digit of the denominator at character 4, found '/'"},
      {".", "it has no digits"},
      {"+", "it has no digits"},
      {"-.", "it has no digits"},
      {"e5", "expected a digit at character 1, found 'e'"},
      {"1.2.3", "expected a digit, '.', an exponent or the end at character 4, found '.'"},
      {"12a", "expected a digit, '.', an exponent or the end at character 3, found 'a'"},
      {"1,5", "expected a digit, '.', an exponent or the end at character 2, found ','"},
  };
  for (const Case& c : cases) {
    INFO("text: \"" << c.text << "\"");
    CHECK_THROWS_MATCHES(parse_rational(c.text), Parse_error,
                         Catch::Matchers::Message(std::string("invalid number \"") + c.text + "\": " + c.reason));
  }
}

TEST_CASE("control characters are shown escaped", "[io][rational]") {
  CHECK_THROWS_MATCHES(parse_rational("1\x01"), Parse_error,
                       Catch::Matchers::Message("invalid number \"1\\x01\": expected a digit, '.', an exponent or "
                                                "the end at character 2, found byte 0x01"));
}

TEST_CASE("a long rejected text is cut short in the message", "[io][rational]") {
  const std::string text = std::string(5000, '1') + "x";
  CHECK_THROWS_WITH(parse_rational(text), Contains("...\" (5001 bytes)") && !Contains(std::string(100, '1')));
}

TEST_CASE("huge exponents are refused before anything is computed", "[io][rational]") {
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_MATCHES(parse_rational("1e999999"), Limit_exceeded,
                       Catch::Matchers::Message("number \"1e999999\" has an exponent beyond -100000 .. 100000"));
  CHECK_THROWS_AS(parse_rational("1e-999999", 1u << 30), Limit_exceeded);
  CHECK_THROWS_AS(parse_rational("0e100001"), Limit_exceeded);
  CHECK_THROWS_AS(parse_rational("1e99999999999999999999999999999"), Limit_exceeded);
  // Within the exponent cap but far beyond the bit limit: refused from the
  // digit count, so this stays instant too.
  CHECK_THROWS_WITH(parse_rational("1e100000"), Contains("needs at least") && Contains("the limit of 4096"));
  CHECK_THROWS_AS(parse_rational("1e-100000"), Limit_exceeded);
  CHECK_THROWS_AS(parse_rational(std::string(1'000'000, '7')), Limit_exceeded);
  CHECK_THROWS_AS(parse_rational("0." + std::string(1'000'000, '3')), Limit_exceeded);
  CHECK_THROWS_AS(parse_rational(std::string(1'000'000, '7') + "/3"), Limit_exceeded);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  CHECK(std::chrono::duration_cast<std::chrono::milliseconds>(elapsed).count() < 500);
}

TEST_CASE("the bit limit counts numerator plus denominator bits of the value", "[io][rational]") {
  CHECK(parse_rational("511", 10) == Rational(511));  // 9 + 1 bits
  CHECK_THROWS_MATCHES(parse_rational("512", 10), Limit_exceeded,
                       Catch::Matchers::Message("number \"512\" needs 11 bits (numerator plus denominator), more than "
                                                "the limit of 10"));
  CHECK(parse_rational("1/256", 10) == Rational(1, 256));
  CHECK_THROWS_AS(parse_rational("1/512", 10), Limit_exceeded);
  CHECK(parse_rational("0.5", 3) == Rational(1, 2));   // 5/10 reduces to 1/2
  CHECK(parse_rational("0.50", 3) == Rational(1, 2));  // trailing zeros cost nothing
  CHECK_THROWS_AS(parse_rational("0.001", 10), Limit_exceeded);  // 1/1000: 1 + 10 bits
  CHECK(parse_rational(std::string(1000, '9')) == Rational(mpz_class(std::string(1000, '9'))));  // 3322 bits
  CHECK_THROWS_AS(parse_rational(std::string(1300, '9')), Limit_exceeded);                        // 4319 bits
  // Fractions are limited as written, before the gcd is computed.
  CHECK_THROWS_WITH(parse_rational("512/512", 10), Contains("as written needs at least 14 bits"));
  CHECK(parse_rational("512/512", 20) == Rational(1));
  CHECK_THROWS_WITH(parse_rational("512/512", 19), Contains("as written needs 20 bits"));
}

TEST_CASE("the early size estimate never refuses a value within the limit", "[io][rational]") {
  // Against an independent computation: the value must be accepted with a
  // limit of exactly its bit count and refused one bit below.
  std::mt19937 random(20240613);
  std::uniform_int_distribution<int> digit(0, 9);
  std::uniform_int_distribution<int> length(1, 200);
  std::uniform_int_distribution<int> exponent(-600, 600);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string digits;
    const int n = length(random);
    for (int i = 0; i < n; ++i) digits += static_cast<char>('0' + digit(random));
    // Bias toward mantissas full of factors 2 and 5, where reduction matters.
    if (trial % 3 == 0) digits = mpz_class(mpz_class(1) << (trial % 700)).get_str();
    if (trial % 3 == 1) {
      mpz_class five;
      mpz_ui_pow_ui(five.get_mpz_t(), 5, static_cast<unsigned long>(trial % 500));
      digits = five.get_str();
    }
    // Sometimes a decimal point somewhere among the digits, too.
    const std::size_t point = std::uniform_int_distribution<std::size_t>(0, digits.size())(random);
    const bool with_point = trial % 2 == 0;
    const int e = exponent(random);
    const std::string text = (with_point ? digits.substr(0, point) + "." + digits.substr(point) : digits) + "e" +
                             std::to_string(e);
    const int scale = e - (with_point ? static_cast<int>(digits.size() - point) : 0);
    Rational expected{mpz_class(digits, 10)};
    expected *= scale >= 0 ? power_of_ten(static_cast<unsigned long>(scale))
                           : 1 / power_of_ten(static_cast<unsigned long>(-scale));
    const std::size_t bits =
        mpz_sizeinbase(expected.get_num_mpz_t(), 2) + mpz_sizeinbase(expected.get_den_mpz_t(), 2);
    INFO(text << " needs " << bits << " bits");
    REQUIRE(parse_rational(text, bits) == expected);
    REQUIRE_THROWS_AS(parse_rational(text, bits - 1), Limit_exceeded);
  }
}
