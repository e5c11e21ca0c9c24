#include "core/waves.hpp"

#include <algorithm>
#include <cmath>

#include "core/fast_trig.hpp"
#include "core/smooth_ramp.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;

double frequency(const WaveComponent& c) { return 2.0 * kPi / c.period; }

}  // namespace

bool Waves::calm() const {
  return std::none_of(components.begin(), components.end(),
                      [](const WaveComponent& c) { return c.amplitude != 0.0; });
}

void Waves::kinematics(const Eigen::Vector3d& r, double t, Eigen::Vector3d& velocity,
                       Eigen::Vector3d& acceleration) const {
  velocity.setZero();
  acceleration.setZero();
  Eigen::Vector3d u_same = Eigen::Vector3d::Zero(), a_same = Eigen::Vector3d::Zero();
  WaveStep(*this, t, t).add(r, velocity, acceleration, u_same, a_same);
}

double Waves::elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (const WaveComponent& c : components) {
    if (c.amplitude == 0.0) continue;
    const double omega = frequency(c), k = omega * omega / gravity;
    eta += c.amplitude *
           std::cos(k * (x * std::cos(c.direction) + y * std::sin(c.direction)) - omega * t + c.phase);
  }
  return smooth_ramp(t, ramp_time) * eta;
}

WaveStep::WaveStep(const Waves& waves, double t_old, double t_new)
    : ramp_old_(smooth_ramp(t_old, waves.ramp_time)),
      rate_old_(smooth_ramp_rate(t_old, waves.ramp_time)),
      ramp_new_(smooth_ramp(t_new, waves.ramp_time)),
      rate_new_(smooth_ramp_rate(t_new, waves.ramp_time)) {
  for (const WaveComponent& c : waves.components) {
    if (c.amplitude == 0.0) continue;
    Part p;
    p.omega = frequency(c);
    p.k = p.omega * p.omega / waves.gravity;  // deep-water dispersion (M44)
    p.cb = std::cos(c.direction);
    p.sb = std::sin(c.direction);
    p.kx = p.k * p.cb;
    p.ky = p.k * p.sb;
    p.speed = c.amplitude * p.omega;
    p.phase_old = c.phase - p.omega * t_old;
    p.turn_cos = std::cos(p.omega * (t_new - t_old));
    p.turn_sin = std::sin(p.omega * (t_new - t_old));
    parts_.push_back(p);
  }
}

void WaveStep::add(const Eigen::Vector3d& r, Eigen::Vector3d& velocity_old, Eigen::Vector3d& acceleration_old,
                   Eigen::Vector3d& velocity_new, Eigen::Vector3d& acceleration_new) const {
  const double depth = std::max(r.z(), 0.0);
  Eigen::Vector3d u_old = Eigen::Vector3d::Zero(), a_old = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_new = Eigen::Vector3d::Zero(), a_new = Eigen::Vector3d::Zero();
  for (const Part& p : parts_) {
    double s, c;
    sincos_fast(p.kx * r.x() + p.ky * r.y() + p.phase_old, s, c);
    // chi_new = chi_old - omega dt.
    const double c_new = c * p.turn_cos + s * p.turn_sin, s_new = s * p.turn_cos - c * p.turn_sin;
    const double decay = p.speed * std::exp(-p.k * depth);
    // (M44): horizontal along the direction, a w e^{-kz} cos chi; vertical (z down)
    // -a w e^{-kz} sin chi; their time derivatives at a fixed point.
    u_old += decay * Eigen::Vector3d(c * p.cb, c * p.sb, -s);
    a_old += (decay * p.omega) * Eigen::Vector3d(s * p.cb, s * p.sb, c);
    u_new += decay * Eigen::Vector3d(c_new * p.cb, c_new * p.sb, -s_new);
    a_new += (decay * p.omega) * Eigen::Vector3d(s_new * p.cb, s_new * p.sb, c_new);
  }
  // The ramp multiplies the field; its rate adds rho' U to the acceleration.
  velocity_old += ramp_old_ * u_old;
  acceleration_old += ramp_old_ * a_old + rate_old_ * u_old;
  velocity_new += ramp_new_ * u_new;
  acceleration_new += ramp_new_ * a_new + rate_new_ * u_new;
}

}  // namespace cablenet
