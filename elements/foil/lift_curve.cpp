#include "elements/foil/lift_curve.hpp"

#include <cmath>
#include <utility>

namespace cablenet {

LiftCurve::LiftCurve(std::vector<double> angles, std::vector<double> cl)
    : angles_(std::move(angles)), cl_(std::move(cl)), slope_(angles_.size(), 0.0) {
  const std::size_t n = angles_.size();
  std::vector<double> secant(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) secant[k] = (cl_[k + 1] - cl_[k]) / (angles_[k + 1] - angles_[k]);
  // Fritsch-Carlson: the ends take their segment's secant, inner points the mean of the two
  // secants, or 0 at a local extremum of the data (the curve then stays monotone there).
  slope_.front() = secant.front();
  slope_.back() = secant.back();
  for (std::size_t k = 1; k + 1 < n; ++k)
    slope_[k] = secant[k - 1] * secant[k] <= 0.0 ? 0.0 : 0.5 * (secant[k - 1] + secant[k]);
  // Limit the slopes so that the cubic on each segment is monotone (alpha^2 + beta^2 <= 9).
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (secant[k] == 0.0) {
      slope_[k] = slope_[k + 1] = 0.0;
      continue;
    }
    const double a = slope_[k] / secant[k], b = slope_[k + 1] / secant[k];
    const double r = a * a + b * b;
    if (r > 9.0) {
      const double tau = 3.0 / std::sqrt(r);
      slope_[k] = tau * a * secant[k];
      slope_[k + 1] = tau * b * secant[k];
    }
  }
}

}  // namespace cablenet
