// Independent reference: critical angle of a towed cable and the closed-form tension ratio.
//
// Written from the physics of model.md section 2.5 (M18) only; shares no code with the framework
// (plain C++ and <cmath>). Frames: model.md M11 (z down); phi = inclination of the tangent
// below the horizontal, radians.
#pragma once

#include <cmath>
#include <stdexcept>

namespace ref {

/// Normal drag "dynamic pressure" per unit length, 1/2 rho d Cn V0^2 [N/m].
inline double normal_drag_scale(double rho, double d, double Cn, double V0) {
  return 0.5 * rho * d * Cn * V0 * V0;
}

/// Tangential drag scale per unit length, 1/2 rho pi d Ct V0^2 [N/m] (Ablow-Schechter
/// convention: Ct multiplies pi d, model.md M3).
inline double tangential_drag_scale(double rho, double d, double Ct, double V0) {
  return 0.5 * rho * M_PI * d * Ct * V0 * V0;
}

/// The two roots c1 > c2 of c^2 + r c - 1 = 0 (model.md M18), r = w / (1/2 rho d Cn V0^2).
struct CriticalRoots {
  double c1, c2;
};
inline CriticalRoots critical_roots(double r) {
  const double root = std::sqrt(r * r + 4.0);
  // c1 = (-r + root)/2 written without cancellation for large r.
  return {2.0 / (r + root), 0.5 * (-r - root)};
}

/// Critical angle phi_c [rad] of a cable of submerged weight w [N/m] towed at V0 [m/s]:
/// phi' = 0 in the steady equations of model.md M17 gives w c = q s^2 sqrt(1+eT)
/// (q = 1/2 rho d Cn V0^2), i.e. cos phi_c = (-r + sqrt(r^2+4))/2 with
/// r = w / (q * stretch). `stretch` = sqrt(1 + e T) (1 for an inextensible cable).
/// w may be zero (phi_c = 0) or negative (buoyant cable: phi_c < 0, the cable rises).
inline double critical_angle(double w, double rho, double d, double Cn, double V0, double stretch = 1.0) {
  const double q = normal_drag_scale(rho, d, Cn, V0) * stretch;
  if (!(q > 0.0)) throw std::invalid_argument("critical_angle: needs rho d Cn V0^2 > 0");
  const double r = std::fabs(w) / q;
  const double phi = std::acos(critical_roots(r).c1);
  return w >= 0.0 ? phi : -phi;
}

/// Tension gradient dT/ds [N/m] along a cable lying at the critical angle (model.md M18):
/// T' = -(w s_phc + 1/2 rho pi d Ct V0^2 c_phc^2 sqrt(1+eT)).
inline double critical_tension_gradient(double w, double rho, double d, double Ct, double Cn, double V0,
                                        double stretch = 1.0) {
  const double phi = critical_angle(w, rho, d, Cn, V0, stretch);
  const double c = std::cos(phi);
  return -(w * std::sin(phi) + tangential_drag_scale(rho, d, Ct, V0) * c * c * stretch);
}

/// Closed-form ln(T(s)/T_N) for Ct = 0, e = 0 (model.md M18), as a function of the angle
/// phi at s and the angle phi_N at the far end s = L:
///   ln(T/T_N) = -(r/(c1-c2)) [ ln|(c-c1)/(c-c2)| ]_{c_N}^{c},  c = cos phi.
/// Derivation: T' = -w s_ph and T phi' = -w c_ph + q s_ph^2, so
/// d ln T / d c = -r / ((c - c1)(c - c2)). Valid for 0 <= phi < pi/2 and w > 0; phi and
/// phi_N lie on the same side of the critical angle (it is a fixed point).
inline double log_tension_ratio_no_tangential_drag(double w, double rho, double d, double Cn, double V0,
                                                   double phi_N, double phi) {
  const double r = w / normal_drag_scale(rho, d, Cn, V0);
  const CriticalRoots k = critical_roots(r);
  auto f = [&](double angle) {
    const double c = std::cos(angle);
    return std::log(std::fabs((c - k.c1) / (c - k.c2)));
  };
  return -(r / (k.c1 - k.c2)) * (f(phi) - f(phi_N));
}

}  // namespace ref
