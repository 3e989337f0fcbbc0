// Interval estimates for tables and checks: the Wilson score interval for a rate (collisions)
// and the Student-t interval for a mean, both at 95% by default.
#pragma once

#include <cstddef>
#include <vector>

namespace occnav {

struct Interval {
  double estimate = 0.0;  // point estimate (rate or mean)
  double lo = 0.0;
  double hi = 0.0;
  std::size_t n = 0;      // observations
};

// Wilson score interval for `successes` out of `n` at confidence `level` (n = 0: [0, 1]).
Interval wilson_interval(std::size_t successes, std::size_t n, double level = 0.95);
// Mean with a Student-t interval at `level`; n = 1 gives lo = hi = the value, n = 0 all zeros.
Interval mean_interval(const std::vector<double>& values, double level = 0.95);

// Quantile of Student's t distribution with `df` degrees of freedom (p in (0, 1), df ≥ 1).
double student_t_quantile(double p, double df);
// Quantile of the standard normal distribution.
double normal_quantile(double p);
// Regularised incomplete beta function I_x(a, b).
double incomplete_beta(double a, double b, double x);

}  // namespace occnav
