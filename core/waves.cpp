#include "core/waves.hpp"

#include <algorithm>
#include <cmath>

#include "core/smooth_ramp.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ComponentPhase {
  double omega, k, chi;  ///< frequency [rad/s], wave number [1/m], phase angle [rad]
  double cb, sb;         ///< cos and sin of the direction
};

ComponentPhase phase_of(const WaveComponent& c, double g, double x, double y, double t) {
  ComponentPhase p;
  p.omega = 2.0 * kPi / c.period;
  p.k = p.omega * p.omega / g;  // deep-water dispersion (M44)
  p.cb = std::cos(c.direction);
  p.sb = std::sin(c.direction);
  p.chi = p.k * (x * p.cb + y * p.sb) - p.omega * t + c.phase;
  return p;
}

}  // namespace

bool Waves::calm() const {
  return std::none_of(components.begin(), components.end(),
                      [](const WaveComponent& c) { return c.amplitude != 0.0; });
}

void Waves::kinematics(const Eigen::Vector3d& r, double t, Eigen::Vector3d& velocity,
                       Eigen::Vector3d& acceleration) const {
  velocity.setZero();
  acceleration.setZero();
  const double depth = std::max(r.z(), 0.0);
  for (const WaveComponent& c : components) {
    if (c.amplitude == 0.0) continue;
    const ComponentPhase p = phase_of(c, gravity, r.x(), r.y(), t);
    const double decay = c.amplitude * p.omega * std::exp(-p.k * depth);
    const double cc = std::cos(p.chi), sc = std::sin(p.chi);
    // (M44): horizontal along the direction, a w e^{-kz} cos chi; vertical (z down)
    // -a w e^{-kz} sin chi; their time derivatives at a fixed point.
    velocity += decay * Eigen::Vector3d(cc * p.cb, cc * p.sb, -sc);
    acceleration += decay * p.omega * Eigen::Vector3d(sc * p.cb, sc * p.sb, cc);
  }
  // The ramp multiplies the field; its rate adds rho' U to the acceleration.
  const double rho = smooth_ramp(t, ramp_time), rate = smooth_ramp_rate(t, ramp_time);
  acceleration = rho * acceleration + rate * velocity;
  velocity *= rho;
}

double Waves::elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (const WaveComponent& c : components)
    if (c.amplitude != 0.0) eta += c.amplitude * std::cos(phase_of(c, gravity, x, y, t).chi);
  return smooth_ramp(t, ramp_time) * eta;
}

}  // namespace cablenet
