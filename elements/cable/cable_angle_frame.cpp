// Where a cable measures its angles (docs/model.md 5.1, "The angle frame"): when the first
// guess brings a cable's tangent near its frame's pole, the cable takes the pole most nearly
// perpendicular to all its tangents, and its unknowns are re-expressed in that frame.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "elements/cable/cable.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Largest |t . pole| on the shortest arc from tangent a to tangent b (unit vectors): the
/// cable's tangent turns along that arc between two mesh nodes, so a shape that swings
/// through the pole between nodes is seen even when no node comes near it.
double arc_alignment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& pole) {
  double best = std::max(std::abs(a.dot(pole)), std::abs(b.dot(pole)));
  const Eigen::Vector3d across = b - a.dot(b) * a;
  if (across.norm() < 1e-12) return best;
  const Eigen::Vector3d u = across.normalized();  // t(s) = cos(s) a + sin(s) u, 0 <= s <= span
  const double span = std::atan2(across.norm(), a.dot(b));
  const double pa = a.dot(pole), pu = u.dot(pole);
  // t(s) . pole = R cos(s - s0): extreme at s0 and s0 - pi, if they lie on the arc.
  const double s0 = std::atan2(pu, pa);
  for (double s : {s0, s0 - kPi, s0 + kPi})
    if (s > 0.0 && s < span) best = std::max(best, std::hypot(pa, pu));
  return best;
}

/// Largest inclination [rad] of the cable's tangent against `pole`, along the arcs between
/// consecutive mesh nodes.
double largest_inclination(const std::vector<Eigen::Vector3d>& tangents, const Eigen::Vector3d& pole) {
  double s = 0.0;
  for (std::size_t k = 0; k < tangents.size(); ++k)
    s = std::max(s, arc_alignment(tangents[k], tangents[k + 1 < tangents.size() ? k + 1 : k], pole));
  return std::asin(std::min(s, 1.0));
}

/// The unit vector whose largest |t . pole| over the tangents is least, among the principal
/// axes of sum t t^T: for a plane curve the plane's normal (every phi = 0), for a straight
/// cable any direction across it. The sign is fixed so that the choice is deterministic.
Eigen::Vector3d pole_away_from(const std::vector<Eigen::Vector3d>& tangents) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& t : tangents) scatter += t * t.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(scatter);
  Eigen::Vector3d best = axes.eigenvectors().col(0);
  for (int i = 1; i < 3; ++i)
    if (largest_inclination(tangents, axes.eigenvectors().col(i)) < largest_inclination(tangents, best))
      best = axes.eigenvectors().col(i);
  // Round-off of the eigensolver is dropped (a pole of [0, 1, 0], not [-0, 1, -8e-18]).
  for (int i = 0; i < 3; ++i)
    if (std::abs(best[i]) < 1e-12) best[i] = 0.0;
  best.normalize();
  Eigen::Index largest = 0;
  best.cwiseAbs().maxCoeff(&largest);
  return best[largest] < 0.0 ? Eigen::Vector3d(-best) : best;
}

}  // namespace

bool Cable::turn_pole_away(double* x, const std::vector<int>& offsets) {
  if (opts_.angle_frame_given) return false;
  const std::size_t n = nodes_.size();
  std::vector<Eigen::Vector3d> tangents(n), velocities(n);
  std::vector<double> tensions(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double* y = x + offsets[nodes_[k].id];
    const CableFrame<double> f = cable_frame(y[kTheta], y[kPhi]);
    tangents[k] = opts_.angle_frame * to_eigen(f.t);
    velocities[k] = opts_.angle_frame * to_eigen(from_local(f, y[kVt], y[kVn], y[kVb]));
    tensions[k] = y[kTension];
  }
  const double inclination = largest_inclination(tangents, opts_.angle_frame.col(2));
  if (inclination <= kNearPoleInclination) return false;
  const Eigen::Vector3d pole = pole_away_from(tangents);
  if (largest_inclination(tangents, pole) >= inclination) return false;
  set_angle_frame(angle_frame_from_pole(pole));
  double theta = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    theta = write_node(static_cast<int>(k), tensions[k], tangents[k], velocities[k], k > 0 ? &theta : nullptr,
                       x, offsets);
  return true;
}

void Cable::save_state(std::vector<double>& out) const {
  out.insert(out.end(), opts_.angle_frame.data(), opts_.angle_frame.data() + 9);
}

void Cable::load_state(const double*& in) {
  // The Runge-Kutta stages load the same frame again and again: leave the water's rotation be.
  const Eigen::Map<const Eigen::Matrix3d> frame(in);
  if (frame != opts_.angle_frame) set_angle_frame(frame);
  in += 9;
}

}  // namespace cablenet
