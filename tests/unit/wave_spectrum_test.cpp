// An irregular sea from a JONSWAP spectrum (docs/model.md M46): the components carry the sea's
// variance Hs^2/16 exactly, follow the spectrum's shape band by band (Pierson-Moskowitz in
// closed form at gamma = 1), peak at Tp, stay in their bands, and are the same for the same seed.
#include "core/wave_spectrum.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

namespace cablenet {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

WaveSpectrum sea(double gamma, int n, unsigned seed = 7) {
  WaveSpectrum s;
  s.significant_height = 3.0;
  s.peak_period = 9.0;
  s.gamma = gamma;
  s.direction = 0.4;
  s.components = n;
  s.seed = seed;
  return s;
}

double variance(const std::vector<WaveComponent>& c) {
  double v = 0.0;
  for (const WaveComponent& w : c) v += 0.5 * w.amplitude * w.amplitude;
  return v;
}

/// Pierson-Moskowitz in Hs and Tp: 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4), whose integral over
/// 0..infinity is Hs^2/16, and over [a, b] omega_p Hs^2/16 [exp(-5/4 / b^4) - exp(-5/4 / a^4)].
double pierson_moskowitz(double omega, double hs, double omega_p) {
  return 5.0 / 16.0 * hs * hs * std::pow(omega_p, 4.0) * std::pow(omega, -5.0) *
         std::exp(-1.25 * std::pow(omega_p / omega, 4.0));
}

TEST_CASE("JONSWAP components: the variance, the bands, the peak, the seed", "[waves]") {
  const WaveSpectrum s = sea(3.3, 100);
  const std::vector<WaveComponent> c = discretise(s, kG);
  REQUIRE(c.size() == 100);
  CHECK(variance(c) == Approx(3.0 * 3.0 / 16.0).epsilon(1e-13));
  const double omega_p = 2.0 * kPi / 9.0, width = 2.5 * omega_p / 100.0;
  std::size_t peak = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double omega = 2.0 * kPi / c[i].period;
    CHECK(omega > (0.5 * omega_p + i * width));  // inside band i
    CHECK(omega < (0.5 * omega_p + (i + 1) * width));
    CHECK(c[i].direction == 0.4);
    CHECK(c[i].phase >= 0.0);
    CHECK(c[i].phase < 2.0 * kPi);
    if (c[i].amplitude > c[peak].amplitude) peak = i;
  }
  // The largest component is in the band of omega_p or next to it (its frequency is random within).
  CHECK(std::abs(2.0 * kPi / c[peak].period - omega_p) < 1.5 * width);
  // Deterministic in the seed; another seed draws other phases.
  const std::vector<WaveComponent> again = discretise(s, kG), other = discretise(sea(3.3, 100, 8), kG);
  CHECK(again[37].phase == c[37].phase);
  CHECK(again[37].period == c[37].period);
  CHECK(other[37].phase != c[37].phase);
}

TEST_CASE("JONSWAP at gamma = 1 is Pierson-Moskowitz, band by band", "[waves]") {
  const int n = 400;
  const std::vector<WaveComponent> c = discretise(sea(1.0, n), kG);
  const double omega_p = 2.0 * kPi / 9.0, width = 2.5 * omega_p / n;
  // a_i^2/2 = S(omega_i) d omega times one normalising constant: the ratio to the closed form is
  // the same in every band (to rounding) ...
  std::vector<double> ratio;
  for (const WaveComponent& w : c)
    ratio.push_back(0.5 * w.amplitude * w.amplitude /
                    (pierson_moskowitz(2.0 * kPi / w.period, 3.0, omega_p) * width));
  const auto [lo, hi] = std::minmax_element(ratio.begin(), ratio.end());
  CHECK(*hi / *lo - 1.0 < 1e-12);
  // ... and that constant is 1 / (the share of the variance inside [0.5, 3] omega_p), in closed
  // form exp(-5/4 / 3^4) - exp(-5/4 / 0.5^4) = 0.98469, up to the jittered midpoint sum's error
  // (measured 1.0e-4 at 400 bands, 1.9e-3 at 100, 1.9e-5 at 1600).
  const double share = std::exp(-1.25 / 81.0) - std::exp(-1.25 / 0.0625);
  CHECK(ratio.front() * share == Approx(1.0).epsilon(1e-3));
}

}  // namespace
}  // namespace cablenet
