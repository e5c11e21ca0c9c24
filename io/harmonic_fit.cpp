#include "io/harmonic_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/model.hpp"
#include "elements/prescribed/prescribed_node.hpp"

namespace cablenet {

double HarmonicFit::amplitude() const { return std::hypot(cos_coefficient, sin_coefficient); }

double HarmonicFit::phase() const { return std::atan2(-sin_coefficient, cos_coefficient); }

std::optional<HarmonicFit> fit_harmonic(const std::vector<double>& t, const std::vector<double>& v,
                                        double omega) {
  const std::size_t n = t.size();
  if (n != v.size() || n < 5 || !(omega > 0.0) || !std::isfinite(omega)) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(t[i]) || !std::isfinite(v[i])) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  const double mid = 0.5 * (*lo + *hi), half = 0.5 * (*hi - *lo);
  // Less than one period holds no amplitude worth the name (a trend and a sinusoid then
  // trade off against each other).
  constexpr double kTwoPi = 6.28318530717958647692;
  if (!(2.0 * half * omega >= kTwoPi)) return std::nullopt;
  // The trend in the centred, scaled time tau in [-1, 1], so that the columns are of one
  // size whatever the window's position; the sinusoid in the absolute time (phase from t = 0).
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    a.row(i) << 1.0, (t[i] - mid) / half, std::cos(omega * t[i]), std::sin(omega * t[i]);
    b[i] = v[i];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  // Columns of unit size: a relative pivot below 1e-9 means no independent sinusoid here.
  qr.setThreshold(1e-9);
  if (qr.rank() < 4) return std::nullopt;
  const Eigen::Vector4d c = qr.solve(b);
  HarmonicFit f;
  f.slope = c[1] / half;
  f.offset = c[0] - f.slope * mid;
  f.cos_coefficient = c[2];
  f.sin_coefficient = c[3];
  return f;
}

std::optional<double> wave_excitation_frequency(const Model& model) {
  std::optional<double> found;
  for (const auto& node : model.nodes) {
    const auto* prescribed = dynamic_cast<const PrescribedNode*>(node.get());
    if (!prescribed) continue;
    const std::optional<double> w = prescribed->excitation_frequency();
    if (!w) continue;
    if (found && std::abs(*found - *w) > 1e-12 * std::max(1.0, std::abs(*w))) return std::nullopt;
    found = w;
  }
  return found;
}

}  // namespace cablenet
