// Independent reference: steady in-line tow of cables with end bodies (2-D, x-z plane).
//
// Written from the physics of model.md sections 2.2, 4 and 6 only; shares NO code with the
// framework (plain C++, <cmath>, <vector>). It is the "independent integration written in the
// test" that the framework's discrete steady state is compared against.
//
// Conventions (model.md M11): inertial x horizontal, z DOWN, gravity +g k. The ship moves at
// -V0 i; every point translates rigidly (model.md M17): V = -V0 i, so in the cable frame
// (theta = 0) v_t = -V0 c_ph, v_n = V0 s_ph, v_b = 0. s is the unstretched arclength from the
// ship end; every cable points away from the ship. With d/dt = 0, rows 1 and 6 of model.md M14
// give (drag of model.md M3 with v_t|v_t| = -V0^2 c_ph|c_ph|, v_n|v_n| = V0^2 s_ph|s_ph|):
//   T'     = -w s_ph - 1/2 rho pi d Ct V0^2 c_ph|c_ph| sqrt(1+eT)
//   T phi' = -w c_ph + 1/2 rho d Cn V0^2 s_ph|s_ph| sqrt(1+eT)
//   x' = (1+eT) c_ph,  z' = (1+eT) s_ph                              (model.md M13 geometry)
// End conditions (model.md M20): a cable pulls on the body at its end with -T_N t_N, so a body
// with steady hydrodynamic force F (drag + weight in water) has T_N t_N = F.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ref {

/// Cable data. length [m] unstretched, m [kg/m] mass per unstretched length, d [m] diameter,
/// Ct, Cn drag coefficients (Ct multiplies pi d), EA [N] axial stiffness (inf = inextensible).
struct RefCable {
  double length, m, d, Ct, Cn, EA;
};

/// Water density [kg/m^3] and gravity [m/s^2].
struct RefEnv {
  double rho = 1025.0, g = 9.81;
};

/// Steady state of one cable. T0 [N], phi0 [rad] at s = 0; dx, dz [m] = position of s = L
/// minus position of s = 0. Samples (ascending s) of T [N], phi [rad], x, z [m] relative to
/// s = 0. TN, phiN = the far-end values (the given end force).
struct RefCableResult {
  double T0 = 0, phi0 = 0;
  double dx = 0, dz = 0;
  double TN = 0, phiN = 0;
  std::vector<double> s, T, phi, x, z;
};

/// Steady-tow ODE right-hand side for state (T, phi, x, z) of model.md M17.
class SteadyTowOde {
 public:
  SteadyTowOde(const RefCable& c, const RefEnv& env, double V0) {
    const double area = M_PI * c.d * c.d / 4.0;
    w_ = (c.m - env.rho * area) * env.g;
    e_ = 1.0 / c.EA;  // EA = inf gives e = 0
    qt_ = 0.5 * env.rho * M_PI * c.d * c.Ct * V0 * V0;
    qn_ = 0.5 * env.rho * c.d * c.Cn * V0 * V0;
  }
  /// d/ds of (T, phi, x, z).
  std::array<double, 4> operator()(const std::array<double, 4>& y) const {
    const double T = y[0], c = std::cos(y[1]), s = std::sin(y[1]);
    const double stretch = 1.0 + e_ * T;
    const double root = std::sqrt(stretch);
    const double dT = -w_ * s - qt_ * c * std::fabs(c) * root;
    const double dphi = (-w_ * c + qn_ * s * std::fabs(s) * root) / T;
    return {dT, dphi, stretch * c, stretch * s};
  }
  double weight_per_length() const { return w_; }

 private:
  double w_, e_, qt_, qn_;
};

/// One classical RK4 step of size h (may be negative) for the steady-tow ODE.
inline std::array<double, 4> rk4_step(const SteadyTowOde& f, const std::array<double, 4>& y, double h) {
  auto axpy = [](const std::array<double, 4>& a, double k, const std::array<double, 4>& b) {
    return std::array<double, 4>{a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2], a[3] + k * b[3]};
  };
  const auto k1 = f(y);
  const auto k2 = f(axpy(y, 0.5 * h, k1));
  const auto k3 = f(axpy(y, 0.5 * h, k2));
  const auto k4 = f(axpy(y, h, k3));
  std::array<double, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

/// Integrates ONE cable from its far end (s = L) back to s = 0 with RK4, given the tension
/// vector the cable has at s = L, T_N t_N = (Fx_end, Fz_end) [N] (x forward-aft, z down).
/// n_steps = RK4 steps over the whole length. If sample_s is empty, the result holds every
/// RK4 node; otherwise exactly the given s values (each in [0, L], any order) in ascending
/// order, hit exactly (the step grid is split at them).
inline RefCableResult integrate_cable_up(const RefCable& cable, const RefEnv& env, double V0, double Fx_end,
                                         double Fz_end, int n_steps, std::vector<double> sample_s = {}) {
  const double L = cable.length;
  const double TN = std::hypot(Fx_end, Fz_end);
  if (!(TN > 0.0)) throw std::invalid_argument("integrate_cable_up: zero end tension");
  if (!(L > 0.0) || n_steps < 1) throw std::invalid_argument("integrate_cable_up: bad length");
  const SteadyTowOde ode(cable, env, V0);
  const bool every_node = sample_s.empty();
  std::sort(sample_s.begin(), sample_s.end());
  for (double s : sample_s)
    if (s < 0.0 || s > L) throw std::invalid_argument("integrate_cable_up: sample outside [0,L]");

  // Breakpoints from L down to 0: every RK4 node, or the samples plus the two ends.
  std::vector<double> breaks;
  if (every_node) {
    for (int i = n_steps; i >= 0; --i) breaks.push_back(L * i / n_steps);
  } else {
    breaks.push_back(L);
    for (auto it = sample_s.rbegin(); it != sample_s.rend(); ++it) breaks.push_back(*it);
    breaks.push_back(0.0);
  }

  std::array<double, 4> y{TN, std::atan2(Fz_end, Fx_end), 0.0, 0.0};  // x, z relative to s = L
  std::vector<std::array<double, 5>> rec;                             // (s, T, phi, x, z), descending s
  auto record = [&](double s) { rec.push_back({s, y[0], y[1], y[2], y[3]}); };
  if (every_node || sample_s.back() == L) record(L);
  std::size_t next_sample = sample_s.size();  // samples consumed from the back
  if (!every_node && sample_s.back() == L) --next_sample;
  for (std::size_t b = 1; b < breaks.size(); ++b) {
    const double a = breaks[b - 1], s_end = breaks[b];
    const int sub = std::max(1, static_cast<int>(std::ceil(n_steps * (a - s_end) / L - 1e-9)));
    const double h = (s_end - a) / sub;
    for (int k = 0; k < sub; ++k) y = rk4_step(ode, y, h);
    if (every_node) {
      record(s_end);
    } else {
      // A sample equal to s_end (several equal samples are all recorded).
      while (next_sample > 0 && sample_s[next_sample - 1] == s_end) {
        record(s_end);
        --next_sample;
      }
    }
  }
  RefCableResult out;
  out.T0 = y[0];
  out.phi0 = y[1];
  out.dx = -y[2];
  out.dz = -y[3];
  out.TN = TN;
  out.phiN = std::atan2(Fz_end, Fx_end);
  for (auto it = rec.rbegin(); it != rec.rend(); ++it) {
    out.s.push_back((*it)[0]);
    out.T.push_back((*it)[1]);
    out.phi.push_back((*it)[2]);
    out.x.push_back((*it)[3] - y[2]);
    out.z.push_back((*it)[4] - y[3]);
  }
  return out;
}

/// State of a cable at arclength s from a dense result (every RK4 node), by 4-point Lagrange
/// interpolation (error O(ds^4), ~1e-10 relative for 20 000 steps).
struct RefPoint {
  double T, phi, x, z;
};
inline RefPoint interpolate(const RefCableResult& r, double s) {
  const std::size_t n = r.s.size();
  if (n < 4) throw std::invalid_argument("interpolate: needs a dense result");
  std::size_t i = std::upper_bound(r.s.begin(), r.s.end(), s) - r.s.begin();
  std::size_t lo = i < 2 ? 0 : std::min(i - 2, n - 4);
  double wgt[4];
  for (int a = 0; a < 4; ++a) {
    wgt[a] = 1.0;
    for (int b = 0; b < 4; ++b)
      if (a != b) wgt[a] *= (s - r.s[lo + b]) / (r.s[lo + a] - r.s[lo + b]);
  }
  RefPoint p{0, 0, 0, 0};
  for (int a = 0; a < 4; ++a) {
    p.T += wgt[a] * r.T[lo + a];
    p.phi += wgt[a] * r.phi[lo + a];
    p.x += wgt[a] * r.x[lo + a];
    p.z += wgt[a] * r.z[lo + a];
  }
  return p;
}

/// A point body with steady force 1/2 rho Cd area V0^2 i (drag) + weight k (weight in water,
/// > 0 sinks). Cd [-], area [m^2] projected (reference) area, weight [N].
struct RefBall {
  double Cd, area, weight;
};
/// A sphere of diameter D [m]: projected area pi D^2/4 (model.md M23, S_D).
inline RefBall sphere_ball(double D, double weight_in_water, double Cd) {
  return {Cd, M_PI * D * D / 4.0, weight_in_water};
}
/// Steady force of the body (model.md M17 "depressor ball"): (Fx, Fz) [N].
inline std::array<double, 2> ball_force(const RefBall& b, const RefEnv& env, double V0) {
  return {0.5 * env.rho * b.Cd * b.area * V0 * V0, b.weight};
}

/// Ship -> cable -> end body. T0 [N], phi0 [rad] at the ship; depth, layback [m] of the body
/// (s = L) relative to the ship tow point (layback = x_body - x_ship > 0 behind the ship).
struct RefSingleTow {
  double T0, phi0, TN, phiN, depth, layback;
  RefCableResult cable;
};
inline RefSingleTow single_tow(const RefCable& cable, const RefEnv& env, double V0, const RefBall& body,
                               int n_steps = 20000) {
  const auto F = ball_force(body, env, V0);
  RefSingleTow out;
  out.cable = integrate_cable_up(cable, env, V0, F[0], F[1], n_steps);
  out.T0 = out.cable.T0;
  out.phi0 = out.cable.phi0;
  out.TN = out.cable.TN;
  out.phiN = out.cable.phiN;
  out.depth = out.cable.dz;
  out.layback = out.cable.dx;
  return out;
}

/// Two-part tow (model.md section 5): primary P ship -> junction, depressor cable D junction -> ball,
/// secondary S junction -> vehicle tow point. Tensions [N] and angles [rad] at each cable end;
/// depths and laybacks [m] relative to the ship tow point.
struct RefTwoPartTow {
  double T_P0, T_PN, T_D0, T_DN, T_S0, T_SN;
  double phi_P0, phi_PN, phi_D0, phi_DN, phi_S0, phi_SN;
  double junction_depth, junction_layback;
  double ball_depth, ball_layback;
  double vehicle_depth, vehicle_layback;  // vehicle tow point (end of S)
  RefCableResult primary, depressor, secondary;
};
/// vehicle_axial_drag_Xuu [kg/m]: the neutral vehicle's steady force is X_uu V0^2 i, so
/// T_SN = X_uu V0^2, phi_SN = 0. Junction (massless, model.md M7):
/// T_PN t_PN = T_D0 t_D0 + T_S0 t_S0.
inline RefTwoPartTow two_part_tow(const RefCable& primary, const RefCable& depressor_cable,
                                  const RefCable& secondary, const RefEnv& env, double V0,
                                  const RefBall& ball, double vehicle_axial_drag_Xuu, int n_steps = 20000) {
  RefTwoPartTow o;
  const auto Fb = ball_force(ball, env, V0);
  o.depressor = integrate_cable_up(depressor_cable, env, V0, Fb[0], Fb[1], n_steps);
  o.secondary = integrate_cable_up(secondary, env, V0, vehicle_axial_drag_Xuu * V0 * V0, 0.0, n_steps);
  const auto& D = o.depressor;
  const auto& S = o.secondary;
  const double Fx = D.T0 * std::cos(D.phi0) + S.T0 * std::cos(S.phi0);
  const double Fz = D.T0 * std::sin(D.phi0) + S.T0 * std::sin(S.phi0);
  o.primary = integrate_cable_up(primary, env, V0, Fx, Fz, n_steps);
  const auto& P = o.primary;
  o.T_P0 = P.T0, o.T_PN = P.TN, o.T_D0 = D.T0, o.T_DN = D.TN, o.T_S0 = S.T0, o.T_SN = S.TN;
  o.phi_P0 = P.phi0, o.phi_PN = P.phiN, o.phi_D0 = D.phi0, o.phi_DN = D.phiN;
  o.phi_S0 = S.phi0, o.phi_SN = S.phiN;
  o.junction_depth = P.dz;
  o.junction_layback = P.dx;
  o.ball_depth = P.dz + D.dz;
  o.ball_layback = P.dx + D.dx;
  o.vehicle_depth = P.dz + S.dz;
  o.vehicle_layback = P.dx + S.dx;
  return o;
}

/// Primary length [m] that puts the vehicle tow point at target_depth [m] (paper Fig. 12),
/// by bisection on [L_lo, L_hi] (vehicle depth grows monotonically with the primary length).
inline double primary_length_for_vehicle_depth(RefCable primary, const RefCable& depressor_cable,
                                               const RefCable& secondary, const RefEnv& env, double V0,
                                               const RefBall& ball, double Xuu, double target_depth,
                                               double L_lo, double L_hi, int n_steps = 4000) {
  auto depth = [&](double L) {
    primary.length = L;
    return two_part_tow(primary, depressor_cable, secondary, env, V0, ball, Xuu, n_steps).vehicle_depth -
           target_depth;
  };
  double f_lo = depth(L_lo);
  if (f_lo * depth(L_hi) > 0.0)
    throw std::invalid_argument("primary_length_for_vehicle_depth: target not bracketed");
  for (int it = 0; it < 100 && L_hi - L_lo > 1e-10 * L_hi; ++it) {
    const double mid = 0.5 * (L_lo + L_hi);
    const double f_mid = depth(mid);
    if ((f_mid > 0.0) == (f_lo > 0.0)) {
      L_lo = mid;
      f_lo = f_mid;
    } else {
      L_hi = mid;
    }
  }
  return 0.5 * (L_lo + L_hi);
}

}  // namespace ref
