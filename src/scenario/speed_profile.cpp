// SpeedProfile: the time warp of a format 2 mover's motion (scenario.hpp).
#include <algorithm>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

double SpeedProfile::warp(double t) const {
  double tau = 0.0;
  for (std::size_t k = 0; k < times.size() && times[k] < t; ++k) {
    const double end = k + 1 < times.size() ? std::min(t, times[k + 1]) : t;
    tau += scale[k] * (end - times[k]);
  }
  return tau;
}

double SpeedProfile::scale_at(double t) const {
  double s = scale.empty() ? 1.0 : scale.front();
  for (std::size_t k = 0; k < times.size() && times[k] <= t; ++k) s = scale[k];
  return s;
}

}  // namespace occnav
