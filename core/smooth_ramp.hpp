#pragma once
// The C1 start of a motion or a sea (docs/model.md M21): rho(t) = (1 - cos(pi t / t_r)) / 2 on
// [0, t_r], 0 before and 1 after, so what it multiplies starts with zero value and zero rate.
#include <cmath>

namespace cablenet {

/// rho(t); 1 for every t when ramp_time <= 0 (no ramp).
inline double smooth_ramp(double t, double ramp_time) {
  constexpr double kPi = 3.14159265358979323846;
  if (ramp_time <= 0.0 || t >= ramp_time) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_time));
}

/// d rho / dt [1/s].
inline double smooth_ramp_rate(double t, double ramp_time) {
  constexpr double kPi = 3.14159265358979323846;
  if (ramp_time <= 0.0 || t >= ramp_time || t <= 0.0) return 0.0;
  return 0.5 * kPi / ramp_time * std::sin(kPi * t / ramp_time);
}

}  // namespace cablenet
