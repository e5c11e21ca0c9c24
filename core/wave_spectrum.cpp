#include "core/wave_spectrum.hpp"

#include <cmath>
#include <random>

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Uniform in (0, 1) from the generator's raw 32-bit output (std::uniform_real_distribution's
/// values are not fixed by the standard; mt19937's sequence is).
double unit(std::mt19937& rng) { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; }

}  // namespace

double jonswap_shape(double omega, double omega_p, double gamma, double g) {
  const double sigma = omega <= omega_p ? 0.07 : 0.09;
  const double x = (omega - omega_p) / (sigma * omega_p);
  const double r = std::exp(-0.5 * x * x);
  return g * g * std::pow(omega, -5.0) * std::exp(-1.25 * std::pow(omega_p / omega, 4.0)) *
         std::pow(gamma, r);
}

std::vector<WaveComponent> discretise(const WaveSpectrum& s, double g) {
  const double omega_p = 2.0 * kPi / s.peak_period;
  const double lo = s.lowest * omega_p, width = (s.highest - s.lowest) * omega_p / s.components;
  std::mt19937 rng(s.seed);
  std::vector<WaveComponent> out;
  out.reserve(s.components);
  double variance = 0.0;
  for (int i = 0; i < s.components; ++i) {
    const double omega = lo + (i + unit(rng)) * width;
    WaveComponent c;
    c.period = 2.0 * kPi / omega;
    c.amplitude = std::sqrt(2.0 * jonswap_shape(omega, omega_p, s.gamma, g) * width);
    c.direction = s.direction;
    c.phase = 2.0 * kPi * unit(rng);
    variance += 0.5 * c.amplitude * c.amplitude;
    out.push_back(c);
  }
  // The components' variance sum a^2/2 is the sea's: Hs^2/16 (Hs = 4 sqrt(m0)).
  const double scale = 0.25 * s.significant_height / std::sqrt(variance);
  for (WaveComponent& c : out) c.amplitude *= scale;
  return out;
}

}  // namespace cablenet
