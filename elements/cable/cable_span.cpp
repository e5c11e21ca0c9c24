// The steady span between two placed ends (docs/model.md 5.1, M31): shooting on the steady force
// ODE. The unknown is the force T t at the start; RK4 from there (Cable::march) gives the
// far end's position, and Newton moves the start force until that end is where it must be.
// The same march writes the unknowns, so a written span ends exactly where it was found.
#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "elements/cable/cable.hpp"

namespace cablenet {

namespace {

constexpr int kMaxSpanIterations = 60;
constexpr double kSpanTolerance = 1e-11;  ///< end position error / max(L, |chord|)
constexpr double kStallTolerance = 1e-8;  ///< accepted when no step improves on it

}  // namespace

std::optional<SteadySpan> Cable::steady_span(const Eigen::Vector3d& chord, const Eigen::Vector3d& U,
                                             double start_depth, const Eigen::Vector3d* start_force_hint,
                                             std::string* why) const {
  auto fail = [&](const std::string& reason) -> std::optional<SteadySpan> {
    if (why) *why = reason;
    return std::nullopt;
  };
  const double scale = std::max(length_, chord.norm());
  // Neutrally buoyant to rounding (m = rho A computed in another order gives |w| ~ 1e-16 N/m).
  const bool weightless = std::abs(w_) <= 1e-9 * props_.mass_per_length * g_;
  const bool no_flow = !current_.sheared() && (U - current_.at_depth(start_depth)).norm() == 0.0;
  if (weightless && no_flow && chord.norm() < length_) {
    std::ostringstream m;
    m << kSlackSpan << "it weighs nothing in water and is longer (" << length_ << " m) than the "
      << chord.norm() << " m between its ends, with no flow to pull it taut: it would hang slack";
    return fail(m.str());
  }
  auto reach = [&](const Eigen::Vector3d& F0) {
    return march(CableEnd::kStart, F0, U, start_depth, nullptr, nullptr);
  };
  // d(chord)/d(F0) and d(end force)/d(F0) by central differences: the march is smooth in F0
  // away from the 1 N clamp, and each column costs two marches of a few microseconds.
  auto derivatives = [&](const Eigen::Vector3d& F0, Eigen::Matrix3d& dchord, Eigen::Matrix3d& dend) {
    const double h = 1e-6 * std::max(F0.norm(), 1.0);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = h;
      const MarchResult plus = reach(F0 + e), minus = reach(F0 - e);
      dchord.col(k) = (plus.chord - minus.chord) / (2.0 * h);
      dend.col(k) = (plus.force - minus.force) / (2.0 * h);
    }
  };
  Eigen::Vector3d F0 = start_force_hint ? *start_force_hint : span_start_force(chord);
  MarchResult at = reach(F0);
  double error = (at.chord - chord).norm();
  SteadySpan span;
  Eigen::Matrix3d dchord, dend;
  for (int it = 0;; ++it) {
    if (!std::isfinite(error)) return fail("the integration along the cable overflowed");
    if (error <= kSpanTolerance * scale) break;
    if (it == kMaxSpanIterations) {
      std::ostringstream m;
      m << "no steady shape reaches the far end after " << it << " shooting iterations (end missed by "
        << error << " m)";
      return fail(m.str());
    }
    derivatives(F0, dchord, dend);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(dchord);
    if (!lu.isInvertible()) return fail("the span's shape does not depend on its end force (a slack cable)");
    Eigen::Vector3d step = lu.solve(chord - at.chord);
    // Damped: never more than halve or double the tension in one step, then backtrack on
    // the end position error.
    const double limit = std::max(F0.norm(), 1.0);
    if (step.norm() > limit) step *= limit / step.norm();
    double lambda = 1.0;
    bool improved = false;
    for (int ls = 0; ls < 30 && !improved; ++ls, lambda *= 0.5) {
      const Eigen::Vector3d trial = F0 + lambda * step;
      const MarchResult r = reach(trial);
      const double e = (r.chord - chord).norm();
      if (e < error) {
        F0 = trial;
        at = r;
        error = e;
        improved = true;
      }
    }
    span.iterations = it + 1;
    // Stalled at rounding level: as close as the march resolves.
    if (!improved && error <= kStallTolerance * scale) break;
    if (!improved) return fail("the shooting search stalled (end missed by " + std::to_string(error) + " m)");
  }
  derivatives(F0, dchord, dend);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(dchord);
  if (!lu.isInvertible()) return fail("the span's shape does not depend on its end force (a slack cable)");
  span.start_force = F0;
  span.end_force = at.force;
  span.start_stiffness = lu.inverse();
  span.end_stiffness = dend * span.start_stiffness;
  return span;
}

void Cable::write_span(const Eigen::Vector3d& start_force, const Eigen::Vector3d& U, double start_depth,
                       double* x, const std::vector<int>& offsets) const {
  march(CableEnd::kStart, start_force, U, start_depth, x, &offsets);
}

}  // namespace cablenet
