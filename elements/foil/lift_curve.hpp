#pragma once
// A foil's lift coefficient against its angle of attack, from a table (elements/foil/README.md,
// docs/model.md M40): a monotone cubic Hermite interpolant (Fritsch & Carlson 1980).
//
// Why this one: Newton needs dCL/dalpha continuous wherever the PD law may move the angle during
// the iteration. Linear interpolation jumps in slope at every point of the table (the Jacobian
// then changes discontinuously and Newton can cycle across a point); a natural cubic spline is C2
// but overshoots between points (spurious extrema past the stall, where a table has its sharp
// turn); the monotone Hermite interpolant is C1, local, monotone wherever the data are, and
// reproduces data that are linear (two points, or a straight segment between equal slopes) exactly.
// Outside the table CL continues linearly with the end slope (C1 there too).
#include <cstddef>
#include <vector>

#include "core/dual.hpp"

namespace cablenet {

class LiftCurve {
 public:
  /// angles [rad], strictly increasing (at least 2), and CL at them.
  LiftCurve(std::vector<double> angles, std::vector<double> cl);

  /// CL(alpha) and, through S, its exact derivative.
  template <class S>
  S operator()(const S& alpha) const {
    const double a = value_of(alpha);
    const std::size_t n = angles_.size();
    if (a <= angles_.front()) return cl_.front() + slope_.front() * (alpha - angles_.front());
    if (a >= angles_.back()) return cl_.back() + slope_.back() * (alpha - angles_.back());
    std::size_t k = 0;
    while (k + 2 < n && a >= angles_[k + 1]) ++k;
    const double h = angles_[k + 1] - angles_[k];
    const S s = (alpha - angles_[k]) * (1.0 / h);
    const S s2 = s * s, s3 = s2 * s;
    // Cubic Hermite basis on [0, 1].
    const S h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = s3 - 2.0 * s2 + s;
    const S h01 = -2.0 * s3 + 3.0 * s2, h11 = s3 - s2;
    return h00 * cl_[k] + h10 * (h * slope_[k]) + h01 * cl_[k + 1] + h11 * (h * slope_[k + 1]);
  }

  const std::vector<double>& angles() const { return angles_; }
  const std::vector<double>& values() const { return cl_; }
  /// dCL/dalpha at the table's points [1/rad].
  const std::vector<double>& slopes() const { return slope_; }

 private:
  std::vector<double> angles_, cl_, slope_;
};

}  // namespace cablenet
