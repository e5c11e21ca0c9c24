// Starting guesses of the cable (model.md 2.5, 5.1): the steady force ODE for a rigid
// tow, integrated by RK4 from a body's end, and the catenary between two points at rest.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/frames.hpp"
#include "elements/cable/cable.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinGuessTension = 1.0;  ///< [N] tension clamp of the guesses (brief: "1 N")

/// Substeps of RK4 per segment: about 0.5 m each, at least 8, at most 1000.
int substeps(double ds) { return std::clamp(static_cast<int>(std::ceil(ds / 0.5)), 8, 1000); }

/// Solves sinh(xi)/xi = r (r > 1) for xi > 0 by bracketing and bisection.
double solve_sinhc(double r) {
  double lo = 0.0, hi = 1.0;
  while (std::sinh(hi) / hi < r && hi < 700.0) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= 0.0 || std::sinh(mid) / mid < r)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

/// Inextensible catenary of length L from the origin through d, in the vertical plane of
/// the two points, for a weight per length w > 0. In that plane u is horizontal (towards
/// d) and y = -z points up: y(u) = a [cosh((u-u0)/a) - cosh(u0/a)], s(u) = a [sinh((u-u0)/a)
/// + sinh(u0/a)], tension T = w a cosh((u-u0)/a) (horizontal tension H = w a).
struct InextensibleCatenary {
  double a = 0.0, u0 = 0.0;
  Eigen::Vector3d e_h = Eigen::Vector3d::UnitX();
  /// T t / w at arclength s (t along increasing s) [m].
  Eigen::Vector3d force_per_weight(double s) const {
    const double q = std::asinh(s / a - std::sinh(u0 / a));  // s(u) inverted for q = (u - u0)/a
    return a * (e_h - std::sinh(q) * Eigen::Vector3d::UnitZ());
  }
};

/// The catenary through d, or nullopt where there is none (L <= |d|: taut; no horizontal span).
std::optional<InextensibleCatenary> catenary_through(const Eigen::Vector3d& d, double L) {
  const double h = std::hypot(d.x(), d.y());
  const double dy = -d.z();
  if (L <= d.norm() * (1.0 + 1e-12) || h < 1e-9 * L) return std::nullopt;
  InextensibleCatenary c;
  const double xi = solve_sinhc(std::sqrt(L * L - dy * dy) / h);
  c.a = h / (2.0 * xi);
  c.u0 = 0.5 * h - c.a * std::asinh(dy / (2.0 * c.a * std::sinh(xi)));
  c.e_h = Eigen::Vector3d(d.x() / h, d.y() / h, 0.0);
  return c;
}

}  // namespace

Eigen::Vector3d Cable::steady_rhs(const Eigen::Vector3d& F, const Eigen::Vector3d& U,
                                  const Eigen::Vector3d& t_fallback) const {
  // model.md M13 at rest in the moving frame: (T t)' + w k + F_D = 0. The drag is written
  // frame-free: U_t = (U.t) t, U_perp = U - U_t, since vn n + vb b = U_perp and
  // hypot(vn, vb) = |U_perp| for the local components of U; U is the velocity through the
  // water, the tow velocity minus the current at the point (M31, M34).
  const double T = F.norm();
  const Eigen::Vector3d t = T > 1e-12 ? Eigen::Vector3d(F / T) : t_fallback;
  const double sq = std::sqrt(1.0 + T / props_.axial_stiffness);
  const double ct = 0.5 * rho_ * kPi * props_.diameter * props_.tangential_drag;
  const double cn = 0.5 * rho_ * props_.diameter * props_.normal_drag;
  const double vt = U.dot(t);
  const Eigen::Vector3d u_perp = U - vt * t;
  const Eigen::Vector3d drag = -(ct * vt * std::abs(vt) * sq) * t - (cn * u_perp.norm() * sq) * u_perp;
  return -(w_ * Eigen::Vector3d::UnitZ() + drag);
}

double Cable::write_node(int j, double T, const Eigen::Vector3d& t, const Eigen::Vector3d& U,
                         const double* theta_prev, double* x, const std::vector<int>& offsets) const {
  const Eigen::Matrix3d& C = opts_.angle_frame;
  const Eigen::Vector3d tl = C.transpose() * t;
  const double phi = std::asin(std::clamp(tl.z(), -1.0, 1.0));
  double theta = theta_prev ? *theta_prev : 0.0;
  if (std::hypot(tl.x(), tl.y()) > 1e-12) {
    theta = std::atan2(tl.y(), tl.x());
    // Keep theta continuous along the cable (model.md 2.1: no wrapping).
    if (theta_prev) theta += 2.0 * kPi * std::round((*theta_prev - theta) / (2.0 * kPi));
  }
  const CableFrame<double> f = cable_frame(theta, phi);
  const V3<double> ul = make_v3<double>(C.transpose() * U);
  double* y = x + offsets[nodes_[j].id];
  y[kTension] = T;
  y[kVt] = dot(f.t, ul);
  y[kVn] = dot(f.n, ul);
  y[kVb] = dot(f.b, ul);
  y[kTheta] = theta;
  y[kPhi] = phi;
  return theta;
}

Cable::MarchResult Cable::march(CableEnd from, Eigen::Vector3d F, const Eigen::Vector3d& U, double from_depth,
                                double* x, const std::vector<int>* offsets) const {
  const int n = segments();
  const bool forward = from == CableEnd::kStart;
  // Direction used while |F| is below the clamp. Seen from the towed body, the cable
  // leads towards the tow point (+U) or, at rest, rises above (w > 0) or sinks below
  // (w < 0) it. t points that way when s increases away from the body (body at the
  // start) and the opposite way when the body is at the end.
  const double sgn = forward ? -1.0 : 1.0;
  // The flow through the water at depth z (M31 with M34).
  auto flow = [&](double z) { return Eigen::Vector3d(U - current_.at_depth(z)); };
  const Eigen::Vector3d flow0 = flow(from_depth);
  Eigen::Vector3d t_last = flow0.norm() > 0.0
                               ? Eigen::Vector3d(-sgn * flow0.normalized())
                               : Eigen::Vector3d(sgn * (w_ >= 0.0 ? 1.0 : -1.0) * Eigen::Vector3d::UnitZ());
  auto clamp_force = [&](Eigen::Vector3d& f) {
    const double T = f.norm();
    if (T < kMinGuessTension) f = kMinGuessTension * (T > 1e-12 ? Eigen::Vector3d(f / T) : t_last);
    t_last = f.normalized();
  };
  // dR/ds = (1 + eT) t = (1 + |F|/EA) F/|F| (M31).
  auto tangent = [&](const Eigen::Vector3d& f) {
    const double T = f.norm();
    return T > 1e-12 ? Eigen::Vector3d((1.0 + T / props_.axial_stiffness) / T * f) : t_last;
  };
  clamp_force(F);
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  int j = forward ? 0 : n;
  double theta = x ? write_node(j, F.norm(), t_last, U, nullptr, x, *offsets) : 0.0;
  for (int step = 0; step < n; ++step) {
    const int seg = forward ? j : j - 1;
    const int m = substeps(segment_lengths_[seg]);
    const double h = (forward ? 1.0 : -1.0) * segment_lengths_[seg] / m;
    for (int i = 0; i < m; ++i) {
      // RK4 of (F, R) together: in a sheared current the drag depends on the depth (M34).
      const double z = from_depth + r.z();
      const Eigen::Vector3d k1 = steady_rhs(F, flow(z), t_last), g1 = tangent(F);
      const Eigen::Vector3d F2 = F + 0.5 * h * k1;
      const Eigen::Vector3d k2 = steady_rhs(F2, flow(z + 0.5 * h * g1.z()), t_last), g2 = tangent(F2);
      const Eigen::Vector3d F3 = F + 0.5 * h * k2;
      const Eigen::Vector3d k3 = steady_rhs(F3, flow(z + 0.5 * h * g2.z()), t_last), g3 = tangent(F3);
      const Eigen::Vector3d F4 = F + h * k3;
      const Eigen::Vector3d k4 = steady_rhs(F4, flow(z + h * g3.z()), t_last), g4 = tangent(F4);
      r += (h / 6.0) * (g1 + 2.0 * g2 + 2.0 * g3 + g4);
      F += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      clamp_force(F);
    }
    j += forward ? 1 : -1;
    if (x) theta = write_node(j, F.norm(), t_last, U, &theta, x, *offsets);
  }
  return {F, r};
}

Eigen::Vector3d Cable::guess_from(CableEnd from, const Eigen::Vector3d& pull, const Eigen::Vector3d& U,
                                  double from_depth, double* x, const std::vector<int>& offsets) const {
  const bool forward = from == CableEnd::kStart;
  // At a start the cable pulls with +T t, at an end with -T t (model.md M20).
  const Eigen::Vector3d F =
      march(from, forward ? pull : Eigen::Vector3d(-pull), U, from_depth, x, &offsets).force;
  // Pull on what is attached at the other end: +T t at a start, -T t at an end.
  return forward ? Eigen::Vector3d(-F) : F;
}

void Cable::guess_straight(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double* x,
                           const std::vector<int>& offsets) const {
  const Eigen::Vector3d chord = end - start;
  const Eigen::Vector3d t =
      chord.norm() > 0.0 ? Eigen::Vector3d(chord.normalized()) : Eigen::Vector3d::UnitZ();
  const double T = std::max(1.0, std::abs(w_) * length_);
  double theta = 0.0;
  for (int j = 0; j <= segments(); ++j)
    theta = write_node(j, T, t, Eigen::Vector3d::Zero(), j ? &theta : nullptr, x, offsets);
}

void Cable::guess_between(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double* x,
                          const std::vector<int>& offsets) const {
  const std::optional<InextensibleCatenary> c =
      w_ > 0.0 ? catenary_through(end - start, length_) : std::nullopt;
  if (!c) {
    guess_straight(start, end, x, offsets);
    return;
  }
  double s = 0.0, theta = 0.0;
  for (int j = 0; j <= segments(); ++j) {
    if (j > 0) s += segment_lengths_[j - 1];
    const Eigen::Vector3d f = c->force_per_weight(s);
    const double T = std::max(kMinGuessTension, w_ * f.norm());
    theta = write_node(j, T, f.normalized(), Eigen::Vector3d::Zero(), j ? &theta : nullptr, x, offsets);
  }
}

Eigen::Vector3d Cable::span_start_force(const Eigen::Vector3d& chord) const {
  // A buoyant cable (w < 0) hangs upwards: the catenary of |w| through the mirrored chord,
  // mirrored back.
  const double sz = w_ < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d mirror(1.0, 1.0, sz);
  if (w_ != 0.0) {
    if (const std::optional<InextensibleCatenary> c = catenary_through(mirror.cwiseProduct(chord), length_))
      return std::abs(w_) * mirror.cwiseProduct(c->force_per_weight(0.0));
  }
  // Taut (or weightless): straight, stretched by the chord, the start carrying half the
  // weight (dF/ds = -w k, M31).
  const double d = chord.norm();
  const Eigen::Vector3d t = d > 0.0 ? Eigen::Vector3d(chord / d) : Eigen::Vector3d::UnitZ();
  const double T = props_.axial_stiffness * std::max(d / length_ - 1.0, 1e-4) + 0.5 * std::abs(w_) * length_;
  return T * t + 0.5 * w_ * length_ * Eigen::Vector3d::UnitZ();
}

}  // namespace cablenet
