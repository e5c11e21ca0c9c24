// Independent reference: elastic catenary between two points in 3-D, still water, no drag.
//
// Written from the physics of model.md M13 (geometry dR/ds = (1+eT) t, momentum
// (T t)' + w k = 0 at rest) only; shares no code with the framework (plain C++ + <cmath>).
//
// Frame (model.md M11): z DOWN, gravity +g k. The cable has unstretched length L, weight per
// unstretched length w > 0 (sinks), axial stiffness EA; s = 0 at A, s = L at B.
//
// Derivation. Work in the vertical plane through A and B: unit horizontal e_h = (dx,dy)/h,
// h = hypot(dx,dy), and the down axis k; v = dz. The tension vector T t (the force the cable
// beyond s exerts on the part before it) has a constant horizontal part H e_h (H > 0) and an
// UPWARD vertical part V(s) (i.e. T t . k = -V), and (T t)' = -w k gives V(s) = VA + w s.
// Then T = sqrt(H^2 + V^2) and dR/ds = (1 + T/EA) (H e_h - V k) / T integrate to
//   X(s) =  H s/EA + (H/w) [asinh(V(s)/H) - asinh(VA/H)]
//   Z(s) = -(VA s + w s^2/2)/EA - (1/w) [T(s) - T(0)]
// and the end conditions X(L) = h, Z(L) = v are two equations for (H, VA), solved by damped
// Newton from the exact inextensible catenary (which solves sinh(lam)/lam = sqrt(L^2-v^2)/h,
// lam = w h/(2H)). The force balance is VB - VA = w L. For a level span VA = -wL/2 < 0:
// at A the cable leaves downwards.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ref {

/// Solution of the elastic catenary. H [N] horizontal tension (> 0); VA [N] upward vertical
/// component of the tension vector T t at A (T t . k = -VA, k down), so the cable pulls on
/// the support at A with (H e_h, -VA) and V(s) = VA + w s.
struct CatenaryResult {
  double H = 0, VA = 0;
  double L = 0, w = 0, EA = 0;
  std::array<double, 2> e_h{1.0, 0.0};  ///< horizontal unit vector from A towards B
  int iterations = 0;

  /// Upward vertical tension component [N] at arclength s [m].
  double vertical(double s) const { return VA + w * s; }
  /// Tension [N] at arclength s [m].
  double tension(double s) const { return std::hypot(H, vertical(s)); }
  /// Inclination of the tangent below the horizontal [rad] (model.md M11 phi, theta = az. e_h).
  double inclination(double s) const { return std::atan2(-vertical(s), H); }
  /// Tension vector T t [N], inertial components (z down).
  std::array<double, 3> tension_vector(double s) const { return {H * e_h[0], H * e_h[1], -vertical(s)}; }
  /// In-plane coordinates (X along e_h, Z down) [m] of arclength s, relative to A.
  std::array<double, 2> in_plane(double s) const {
    const double V = vertical(s);
    const double X = H * s / EA + (H / w) * (std::asinh(V / H) - std::asinh(VA / H));
    const double Z = -(VA * s + 0.5 * w * s * s) / EA - (tension(s) - tension(0.0)) / w;
    return {X, Z};
  }
  /// Position [m] of arclength s relative to A (inertial, z down).
  std::array<double, 3> position(double s) const {
    const auto p = in_plane(s);
    return {p[0] * e_h[0], p[0] * e_h[1], p[1]};
  }
};

namespace detail {

/// Solves sinh(lam)/lam = rho (rho > 1) for lam > 0 by safeguarded Newton in ln form.
inline double solve_sinhc(double rho) {
  auto f = [&](double lam) { return std::log(std::sinh(lam) / lam) - std::log(rho); };
  double lo = 0.0, hi = 1.0;
  while (f(hi) < 0.0) hi *= 2.0;
  double lam = std::min(std::sqrt(6.0 * (rho - 1.0)), hi);  // small-lam expansion
  if (!(lam > lo && lam < hi)) lam = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double fv = f(lam);
    if (fv > 0.0)
      hi = lam;
    else
      lo = lam;
    const double df = 1.0 / std::tanh(lam) - 1.0 / lam;  // d/dlam ln(sinh/lam)
    double next = lam - fv / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - lam) <= 1e-15 * lam) return next;
    lam = next;
  }
  return lam;
}

}  // namespace detail

/// Solves the elastic catenary of unstretched length L [m], weight w [N/m] (> 0), stiffness
/// EA [N] (may be huge for the inextensible limit) between A and B, AB = B - A [m] (z down).
/// Needs a horizontal span h > 0. Throws std::runtime_error if Newton does not converge.
inline CatenaryResult solve_catenary(double L, double w, double EA, std::array<double, 3> AB) {
  CatenaryResult c;
  c.L = L, c.w = w, c.EA = EA;
  const double h = std::hypot(AB[0], AB[1]);
  const double v = AB[2];
  if (!(h > 0.0) || !(w > 0.0) || !(L > 0.0) || !(EA > 0.0))
    throw std::invalid_argument("solve_catenary: needs h > 0, w > 0, L > 0, EA > 0");
  c.e_h = {AB[0] / h, AB[1] / h};
  const double span = std::hypot(h, v);

  // Start: the exact inextensible catenary when slack, else a taut chord estimate.
  const double rho = std::sqrt(std::max(L * L - v * v, 0.0)) / h;
  if (rho > 1.0 + 1e-12) {
    const double lam = detail::solve_sinhc(rho);
    c.H = w * h / (2.0 * lam);
    // (H/w)(cosh xiB - cosh xiA) = -v (height gain), xiB - xiA = 2 lam.
    const double xi_mid = std::asinh(-v * w / (2.0 * c.H * std::sinh(lam)));
    c.VA = c.H * std::sinh(xi_mid - lam);
  } else {
    const double T0 = EA * std::max(span / L - 1.0, 1e-6) + w * L;
    c.H = T0 * h / span;
    c.VA = -T0 * v / span - 0.5 * w * L;
  }

  auto residual = [&](const CatenaryResult& r) {
    const auto p = r.in_plane(L);
    return std::array<double, 2>{p[0] - h, p[1] - v};
  };
  auto res = residual(c);
  const double tol = 1e-13 * std::max(span, L);
  for (int it = 0; it < 100; ++it) {
    c.iterations = it;
    if (std::fabs(res[0]) < tol && std::fabs(res[1]) < tol) return c;
    const double H = c.H, VA = c.VA, VB = c.vertical(L);
    const double TA = c.tension(0.0), TB = c.tension(L);
    // Analytic Jacobian of (X(L), Z(L)) w.r.t. (H, VA).
    const double dXdH = L / EA + (std::asinh(VB / H) - std::asinh(VA / H)) / w - (VB / TB - VA / TA) / w;
    const double dXdV = (H / w) * (1.0 / TB - 1.0 / TA);
    const double dZdH = -(H / TB - H / TA) / w;
    const double dZdV = -L / EA - (VB / TB - VA / TA) / w;
    const double det = dXdH * dZdV - dXdV * dZdH;
    const double dH = -(dZdV * res[0] - dXdV * res[1]) / det;
    const double dV = -(-dZdH * res[0] + dXdH * res[1]) / det;
    // Damping: keep H > 0 and decrease the residual norm.
    const double norm0 = std::hypot(res[0], res[1]);
    double step = 1.0;
    for (int ls = 0; ls < 60; ++ls, step *= 0.5) {
      CatenaryResult trial = c;
      trial.H = H + step * dH;
      trial.VA = VA + step * dV;
      if (!(trial.H > 0.0)) continue;
      const auto r2 = residual(trial);
      if (std::hypot(r2[0], r2[1]) < norm0 || ls == 59) {
        c = trial;
        res = r2;
        break;
      }
    }
  }
  if (std::fabs(res[0]) < 1e3 * tol && std::fabs(res[1]) < 1e3 * tol) return c;
  throw std::runtime_error("solve_catenary: Newton did not converge");
}

}  // namespace ref
