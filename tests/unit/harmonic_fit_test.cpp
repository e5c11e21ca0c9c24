// The least-squares harmonic fit behind the summary's `heave_amplitude_wave_frequency [m]`
// (io/harmonic_fit.hpp) against analytic signals, and the wave frequency a model exposes.
#include "io/harmonic_fit.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "elements/prescribed/motion.hpp"
#include "io/results.hpp"
#include "tests/support/fixtures.hpp"

namespace {

using cablenet::fit_harmonic;

constexpr double kPi = 3.14159265358979323846;
constexpr double kOmega = 1.749;  // head-sea encounter frequency of the paper's case [rad/s]

/// Samples f at t0, t0 + dt, ..., t1.
template <class F>
void sample(double t0, double t1, double dt, F f, std::vector<double>& t, std::vector<double>& v) {
  t.clear();
  v.clear();
  for (long k = 0; t0 + k * dt <= t1 + 1e-9; ++k) {
    t.push_back(t0 + k * dt);
    v.push_back(f(t.back()));
  }
}

}  // namespace

TEST_CASE("harmonic fit recovers trend, amplitude and phase of an exact signal", "[unit]") {
  std::vector<double> t, v;
  // 300-600 s at dt = 0.3 s, the summary's window of the shipped run, far from t = 0 so the
  // trend and the sinusoid's absolute phase are both exercised.
  sample(
      300.0, 600.0, 0.3,
      [](double s) { return 86.3 + 1e-3 * s + 0.3 * std::cos(kOmega * s) - 0.4 * std::sin(kOmega * s); }, t,
      v);
  const auto f = fit_harmonic(t, v, kOmega);
  REQUIRE(f);
  CHECK(f->amplitude() == Approx(0.5).margin(1e-10));
  CHECK(f->cos_coefficient == Approx(0.3).margin(1e-10));
  CHECK(f->sin_coefficient == Approx(-0.4).margin(1e-10));
  CHECK(f->offset == Approx(86.3).margin(1e-8));
  CHECK(f->slope == Approx(1e-3).margin(1e-12));
  // 0.3 cos(w t) - 0.4 sin(w t) = 0.5 cos(w t + phase), phase = atan2(0.4, 0.3).
  CHECK(f->phase() == Approx(std::atan2(0.4, 0.3)).margin(1e-10));
}

TEST_CASE("harmonic fit separates the wave part from a slow sway and a harmonic", "[unit]") {
  // What the vehicle's heave looks like: a small wave-frequency part under a larger slow part
  // at the path's 150 s sway period (twice its frequency in heave) and a second harmonic.
  const double slow = 2.0 * kPi / 75.0;
  std::vector<double> t, v;
  sample(
      300.0, 600.0, 0.3,
      [&](double s) {
        return 0.031 * std::cos(kOmega * s + 0.7) + 0.042 * std::cos(slow * s + 0.3) +
               0.003 * std::sin(2.0 * kOmega * s);
      },
      t, v);
  const auto f = fit_harmonic(t, v, kOmega);
  REQUIRE(f);
  // Leakage of the other components into the fit is of order amplitude / (omega window).
  CHECK(f->amplitude() == Approx(0.031).margin(5e-4));
  CHECK(f->phase() == Approx(0.7).margin(1e-2));
  // The half peak-to-peak holds all three; the wave part alone is well below it.
  CHECK(cablenet::detrended_half_range(t, v) > 2.0 * f->amplitude());
  // At another frequency the same signal has almost nothing.
  const auto off = fit_harmonic(t, v, 1.3);
  REQUIRE(off);
  CHECK(off->amplitude() < 2e-3);
}

TEST_CASE("harmonic fit gives nothing where no amplitude can be fitted", "[unit]") {
  std::vector<double> t, v;
  auto wave = [](double s) { return std::cos(kOmega * s); };
  sample(0.0, 30.0, 0.3, wave, t, v);
  REQUIRE(fit_harmonic(t, v, kOmega));
  CHECK_FALSE(fit_harmonic(t, v, 0.0));
  CHECK_FALSE(fit_harmonic(t, v, -kOmega));
  CHECK_FALSE(fit_harmonic(t, v, std::numeric_limits<double>::quiet_NaN()));
  std::vector<double> short_v(v.begin(), v.end() - 1);
  CHECK_FALSE(fit_harmonic(t, short_v, kOmega));  // lengths differ
  std::vector<double> t4(t.begin(), t.begin() + 4), v4(v.begin(), v.begin() + 4);
  CHECK_FALSE(fit_harmonic(t4, v4, kOmega));  // fewer than 5 samples
  // A window shorter than one period (3.59 s): the trend and the sinusoid trade off.
  sample(0.0, 3.0, 0.3, wave, t, v);
  CHECK_FALSE(fit_harmonic(t, v, kOmega));
  // omega dt = pi: every sample on a zero of the sine, and the cosine alternates.
  const double dt = kPi / kOmega;
  sample(0.0, 100.0 * dt, dt, wave, t, v);
  CHECK_FALSE(fit_harmonic(t, v, kOmega));
  // A non-finite sample.
  sample(0.0, 30.0, 0.3, wave, t, v);
  v[7] = std::numeric_limits<double>::infinity();
  CHECK_FALSE(fit_harmonic(t, v, kOmega));
}

TEST_CASE("the wave path exposes its encounter frequency; a path without waves none", "[unit]") {
  cablenet::WavePathParams p;
  p.speed = 6.28;
  p.wave_amplitude = 1.0;
  p.encounter_frequency = cablenet::encounter_frequency(6.28, 6.0, cablenet::Sea::kHead, 9.81);
  p.sway_amplitude = 8.0;
  CHECK(cablenet::WavePathMotion(p).excitation_frequency().value() == Approx(1.749).margin(5e-4));
  p.heave_ratio = 0.0;  // surge only is still a wave
  CHECK(cablenet::WavePathMotion(p).excitation_frequency());
  p.surge_ratio = 0.0;
  CHECK_FALSE(cablenet::WavePathMotion(p).excitation_frequency());
  p.surge_ratio = p.heave_ratio = 0.1;
  p.wave_amplitude = 0.0;  // sway only: a manoeuvre, not a wave
  CHECK_FALSE(cablenet::WavePathMotion(p).excitation_frequency());
  CHECK_FALSE(cablenet::ConstantVelocityMotion(Eigen::Vector3d(-1, 0, 0)).excitation_frequency());
  CHECK_FALSE(cablenet::FixedMotion().excitation_frequency());

  // A model's wave frequency is its ship's (the shipped head sea), none in still water.
  cablenet::Json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  CHECK(cablenet::wave_excitation_frequency(*cablenet::testing::build(j).model).value() ==
        Approx(p.encounter_frequency).epsilon(1e-12));
  for (auto& n : j["nodes"])
    if (n["id"] == "ship") n["motion"]["wave_amplitude"] = 0.0;
  CHECK_FALSE(cablenet::wave_excitation_frequency(*cablenet::testing::build(j).model));
}
