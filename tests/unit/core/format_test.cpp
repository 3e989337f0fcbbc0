// The number formatter against strings derived by hand: the decimal expansion of each double (the
// comments give it), rounded as the header documents (to nearest, ties to even).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "occnav/core/format.hpp"

namespace occnav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Format, FixedRoundsTheExactBinaryValue) {
  EXPECT_EQ(format_fixed(3.14159, 2), "3.14");
  EXPECT_EQ(format_fixed(0.125, 2), "0.12");   // 0.125 is exact: a tie, to even
  EXPECT_EQ(format_fixed(0.375, 2), "0.38");   // exact tie, 7 is odd: up
  EXPECT_EQ(format_fixed(2.675, 2), "2.67");   // the double is 2.67499999999999982236431605997495353221893310546875
  EXPECT_EQ(format_fixed(1.005, 2), "1.00");   // 1.00499999999999989341858963598497211933135986328125
  EXPECT_EQ(format_fixed(1234.5, 0), "1234");  // tie to even
  EXPECT_EQ(format_fixed(1235.5, 0), "1236");
  EXPECT_EQ(format_fixed(0.05, 1), "0.1");  // 0.05000000000000000277: above the tie
  EXPECT_EQ(format_fixed(7.0, 3), "7.000");
  EXPECT_EQ(format_fixed(1e20, 1), "100000000000000000000.0");
  EXPECT_EQ(format_fixed(-2.5, 0), "-2");
}

TEST(Format, FixedKeepsTheSignOfZero) {
  EXPECT_EQ(format_fixed(0.0, 2), "0.00");
  EXPECT_EQ(format_fixed(-0.0, 2), "-0.00");
  EXPECT_EQ(format_fixed(-0.001, 2), "-0.00");
  EXPECT_EQ(format_fixed(-0.004, 0), "-0");
}

TEST(Format, NonFiniteVariants) {
  EXPECT_EQ(format_fixed(kNaN, 2), "nan");
  EXPECT_EQ(format_fixed(-kNaN, 2), "-nan");
  EXPECT_EQ(format_fixed(kInf, 2), "inf");
  EXPECT_EQ(format_fixed(-kInf, 2), "-inf");
  EXPECT_EQ(format_fixed(kNaN, 2, NonFinite::na), "n/a");
  EXPECT_EQ(format_fixed(-kInf, 2, NonFinite::na), "n/a");
  EXPECT_EQ(format_fixed(1.5, 2, NonFinite::na), "1.50");
  EXPECT_EQ(format_general(kInf, 6, NonFinite::empty), "");
  EXPECT_EQ(format_general(kNaN, 4, NonFinite::na), "n/a");
  EXPECT_EQ(format_general(kInf, 4), "inf");
  EXPECT_EQ(format_percent(kNaN), "nan%");
  EXPECT_EQ(format_percent(kNaN, 0, NonFinite::na), "n/a");
  EXPECT_EQ(format_percent(kInf, 0, NonFinite::empty), "");
}

TEST(Format, GeneralSignificantDigits) {
  EXPECT_EQ(format_general(0.0001234, 4), "0.0001234");  // exponent -4: still fixed
  EXPECT_EQ(format_general(0.00001234, 4), "1.234e-05");
  EXPECT_EQ(format_general(123456.0, 4), "1.235e+05");  // 1.23456 -> 1.235 (above the tie)
  EXPECT_EQ(format_general(1234.0, 4), "1234");         // exponent 3 < 4: fixed
  EXPECT_EQ(format_general(12345.0, 4), "1.234e+04");   // 1.2345 is a tie: to even
  EXPECT_EQ(format_general(2.5, 6), "2.5");             // trailing zeros dropped
  EXPECT_EQ(format_general(100.0, 6), "100");
  EXPECT_EQ(format_general(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(format_general(-0.0, 6), "-0");
  EXPECT_EQ(format_general(1e100, 10), "1e+100");
  EXPECT_EQ(format_general(0.5, 1), "0.5");
}

TEST(Format, Percent) {
  EXPECT_EQ(format_percent(0.25), "25%");
  EXPECT_EQ(format_percent(0.125), "12%");  // 12.5: tie to even
  EXPECT_EQ(format_percent(1.0), "100%");
  EXPECT_EQ(format_percent(0.3333, 1), "33.3%");
  EXPECT_EQ(format_percent(-0.0), "-0%");
}

TEST(Format, RoundtripGIsTheShortestExactG) {
  EXPECT_EQ(format_roundtrip_g(0.1), "0.1");
  EXPECT_EQ(format_roundtrip_g(1.5), "1.5");
  EXPECT_EQ(format_roundtrip_g(100000.0), "1e+05");
  EXPECT_EQ(format_roundtrip_g(123456.0), "123456");
  EXPECT_EQ(format_roundtrip_g(1.0 / 3.0), "0.3333333333333333");   // 16 digits suffice
  EXPECT_EQ(format_roundtrip_g(0.1 + 0.2), "0.30000000000000004");  // 17 needed
  EXPECT_EQ(format_roundtrip_g(0.0001), "0.0001");
  EXPECT_EQ(format_roundtrip_g(-0.0), "-0");
  EXPECT_EQ(format_roundtrip_g(kInf), "inf");
  EXPECT_EQ(format_roundtrip_g(-kInf), "-inf");
  EXPECT_EQ(format_roundtrip_g(kNaN), "nan");
  for (double v : {0.1, 2.0 / 3.0, 1e-300, 6.02214076e23, -7.25, 5e-324})
    EXPECT_EQ(std::strtod(format_roundtrip_g(v).c_str(), nullptr), v) << v;
}

TEST(Format, NumberForScenarioText) {
  EXPECT_EQ(format_number(100000.0), "100000");
  EXPECT_EQ(format_number(-3.0), "-3");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  EXPECT_EQ(format_number(0.0001), "1e-04");  // to_chars: shorter than "0.0001"
  EXPECT_EQ(format_number(1e20), "1e+20");    // whole, but not below 1e15
  EXPECT_EQ(format_number(1e15), "1e+15");
  EXPECT_EQ(format_number(999999999999999.0), "999999999999999");
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(kNaN), "nan");
  EXPECT_EQ(format_number(-kNaN), "nan");
  EXPECT_EQ(format_number(kInf), "inf");
  EXPECT_EQ(format_number(-kInf), "-inf");
}

}  // namespace
}  // namespace occnav
