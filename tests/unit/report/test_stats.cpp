// Wilson and Student-t intervals against closed-form and tabulated values.
#include <gtest/gtest.h>

#include <cmath>

#include "occnav/report/stats.hpp"

namespace occnav {
namespace {

TEST(Stats, NormalQuantile) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-10);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-12);
}

TEST(Stats, StudentTQuantilesMatchTables) {
  // t_{0.975, df} from standard tables.
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652730, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776445105, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262157163, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 29), 2.045229642, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 99), 1.984216952, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.262157163, 1e-7);
  // df = 1 is Cauchy: closed form tan(π (p − 1/2)).
  EXPECT_NEAR(student_t_quantile(0.9, 1), std::tan(3.14159265358979 * 0.4), 1e-6);
}

TEST(Stats, WilsonClosedForm) {
  const double z = 1.959963984540054;
  // 0/10: [0, z²/(n + z²)].
  Interval a = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(a.estimate, 0.0);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_NEAR(a.hi, z * z / (10 + z * z), 1e-12);
  EXPECT_NEAR(a.hi, 0.2775327, 1e-6);
  // 5/10: symmetric about 0.5.
  Interval b = wilson_interval(5, 10);
  EXPECT_NEAR(b.lo, 0.2365931, 1e-6);
  EXPECT_NEAR(b.hi, 0.7634069, 1e-6);
  // 10/10 mirrors 0/10.
  Interval c = wilson_interval(10, 10);
  EXPECT_DOUBLE_EQ(c.hi, 1.0);
  EXPECT_NEAR(c.lo, 1.0 - a.hi, 1e-12);
  // n = 0: no information.
  Interval d = wilson_interval(0, 0);
  EXPECT_EQ(d.lo, 0.0);
  EXPECT_EQ(d.hi, 1.0);
}

TEST(Stats, MeanInterval) {
  // {1, 2, 3, 4, 5}: mean 3, sd √2.5, half-width t_{0.975,4}·sd/√5.
  const Interval m = mean_interval({1, 2, 3, 4, 5});
  const double half = 2.776445105 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_DOUBLE_EQ(m.estimate, 3.0);
  EXPECT_NEAR(m.lo, 3.0 - half, 1e-7);
  EXPECT_NEAR(m.hi, 3.0 + half, 1e-7);
  EXPECT_EQ(m.n, 5u);
  const Interval one = mean_interval({2.5});
  EXPECT_EQ(one.lo, 2.5);
  EXPECT_EQ(one.hi, 2.5);
  EXPECT_EQ(mean_interval({}).n, 0u);
}

}  // namespace
}  // namespace occnav
