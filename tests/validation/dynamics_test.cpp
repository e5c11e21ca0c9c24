// Dynamic validation of the framework's spine: box scheme (model.md M2, M4) + boundary
// conditions (model.md M20) + Newton (model.md section 7), run end to end through the JSON loader and
// the Simulation (tests/support/fixtures.hpp). Each test asserts a property of the physics or
// of the discretisation that a wrong implementation breaks:
//   1. observed second order in dt and in dS (model.md M2: the box scheme is Taylor-consistent
//      to second order in both);
//   2. a speed step at dt = 20 s: bounded ringing with alpha = 0.5, decay to the new steady
//      tow with alpha = 0.55 (model.md M2);
//   3. transverse waves on a taut line travel at sqrt(T/m1) (model.md M14, rows 3 and 6);
//   4. rigid translation is an exact discrete steady state (model.md M4);
//   5. the integrated body position equals the position reconstructed along the cable
//      (model.md M5, M4).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "tests/validation/dynamics_cases.hpp"

namespace cablenet::testing::dynamics {
namespace {

// ------------------------------------------------------------------ 1. observed order

/// Second order: observed orders inside this band (the brief's acceptance band; a
/// first-order scheme gives ~1, a wrong consistency term ~0).
constexpr double kOrderLow = 1.8;
constexpr double kOrderHigh = 2.2;

/// Depressor depth [m] of the single tow on the eq. 37 path (model.md M21), sampled every
/// `sample_dt` seconds (a multiple of dt) over (0, horizon].
std::vector<double> depth_history(int segments, double dt, double horizon, double sample_dt) {
  Run run(single_tow(segments, paper_wave_path()));
  std::vector<double> depth;
  const long steps = std::lround(horizon / dt);
  const long every = std::lround(sample_dt / dt);
  for (long n = 1; n <= steps; ++n) {
    run.sim->step(dt);
    if (n % every == 0) depth.push_back(run.node("depressor").position().z());
  }
  return depth;
}

// The quantity is the RMS over the history of the depressor depth, an integral of the
// velocities and hence smooth in time. The top tension is not used: the ship's acceleration
// jumps at t = 0 (eq. 37's wave part starts with full acceleration), which excites axial
// modes (omega >= pi sqrt(EA/m1)/L ~ 27 rad/s) that the trapezoidal rule cannot resolve at
// these dt and does not damp, so the tension carries a non-converging near-Nyquist part.
// The final-time depth is reported too but not asserted: at a single instant the error may
// pass through zero and make the ratio meaningless.
TEST_CASE("Single tow in waves: depressor motion converges at second order in dt", "[validation]") {
  // omega_e = 1.749 rad/s; dt = 0.3/0.15/0.075 s gives omega_e dt = 0.52..0.13. With
  // 0.6/0.3/0.15 (omega_e dt up to 1.05) the dt^4 term still shows (p about 2.3).
  const double horizon = 60.0, dt = 0.3;  // ~17 encounter periods; coarsest step [s]
  const std::vector<double> a = depth_history(30, dt, horizon, dt);
  const std::vector<double> b = depth_history(30, dt / 2, horizon, dt);
  const std::vector<double> c = depth_history(30, dt / 4, horizon, dt);
  const double d12 = rms_difference(a, b), d23 = rms_difference(b, c);
  const double p = observed_order(d12, d23);
  const double p_final = observed_order(std::abs(a.back() - b.back()), std::abs(b.back() - c.back()));
  INFO("RMS depth differences " << d12 << " m, " << d23 << " m; observed order " << p
                                << "; at the final time " << p_final);
  // The differences must be truncation error, not Newton noise: positions integrate
  // velocities converged to ~1e-8 m/s, i.e. ~1e-6 m over the horizon.
  REQUIRE(d23 > 1e-4);
  CHECK(p > kOrderLow);
  CHECK(p < kOrderHigh);
}

TEST_CASE("Single tow in waves: depressor motion converges at second order in dS", "[validation]") {
  // 20/40/80 segments (15..3.75 m). At 10/20/40 the 30 m segments are not yet in the
  // asymptotic range near the depressor (p about 2.2).
  const double horizon = 30.0, dt = 0.15, sample = 0.3;  // [s]
  const std::vector<double> a = depth_history(20, dt, horizon, sample);
  const std::vector<double> b = depth_history(40, dt, horizon, sample);
  const std::vector<double> c = depth_history(80, dt, horizon, sample);
  const double d12 = rms_difference(a, b), d23 = rms_difference(b, c);
  const double p = observed_order(d12, d23);
  // Time error must not pollute the spatial estimate: halving dt on the finest mesh must
  // change the history by much less than the finest spatial difference.
  const std::vector<double> c_half = depth_history(80, dt / 2, horizon, sample);
  const double time_effect = rms_difference(c, c_half);
  constexpr double kMaxTimePollution = 0.05;  // fraction of d23; keeps p within ~0.1
  INFO("RMS depth differences " << d12 << " m, " << d23 << " m; observed order " << p
                                << "; dt -> dt/2 at 80 segments changes it by " << time_effect << " m");
  REQUIRE(time_effect < kMaxTimePollution * d23);
  CHECK(p > kOrderLow);
  CHECK(p < kOrderHigh);
}

// ------------------------------------------------------------------ 2. speed step, dt = 20 s

struct StepResponse {
  std::vector<double> tension;  ///< top tension before the first and after every step [N]
  double final_depth = 0.0;     ///< depressor depth at the end [m]
  double min_tension = 1e300;   ///< smallest tension anywhere at any step [N]
  bool finite = true;           ///< state and positions finite at every step
  std::string oscillation;      ///< the simulation's oscillation report after the last step
};

/// Steps the single tow (still water, velocity series in `csv`) with weight alpha.
StepResponse speed_step(const std::string& csv, double alpha, double dt, int steps) {
  Run run(single_tow(30, time_series(csv, "velocity"), alpha));
  StepResponse r;
  r.tension.push_back(run.tension("primary", CableEnd::kStart));
  for (int n = 1; n <= steps; ++n) {
    run.sim->step(dt);
    r.tension.push_back(run.tension("primary", CableEnd::kStart));
    r.finite = r.finite && run.sim->state().allFinite() && run.node("depressor").position().allFinite();
    for (UnknownBlock b : run.cable("primary").node_blocks())
      r.min_tension = std::min(r.min_tension, run.sim->view().cur(b)[kTension]);
  }
  r.final_depth = run.node("depressor").position().z();
  r.oscillation = run.sim->oscillation_report();
  return r;
}

/// Largest step-to-step alternation |T_{n+1} - 2 T_n + T_{n-1}| / 4 for n in [from, to)
/// (the second difference removes the smooth part of the response).
double ringing(const std::vector<double>& T, std::size_t from, std::size_t to) {
  double a = 0.0;
  for (std::size_t n = std::max<std::size_t>(from, 1); n < to && n + 1 < T.size(); ++n)
    a = std::max(a, std::abs(T[n + 1] - 2.0 * T[n] + T[n - 1]) / 4.0);
  return a;
}

TEST_CASE("Speed step at dt = 20 s: bounded with alpha = 0.5, settles with alpha = 0.55", "[validation]") {
  // Still-water tow at 6.28 m/s; the speed drops to 3 m/s within the first second
  // (model.md M2: the paper's dt = 20-30 s for slow manoeuvres).
  TempDir dir("speed_step");
  const std::string csv = dir.file("speed.csv");
  write_series(csv, {0.0, 1.0}, {{-kPaperSpeed, 0.0, 0.0}, {-3.0, 0.0, 0.0}});
  const double dt = 20.0;
  const int steps = 150;  // 3000 s, many times the tow's slowest relaxation time (~L/V = 100 s)
  const std::size_t third = steps / 3;

  // Independent reference: the steady tow at 3 m/s (constant_velocity ship, own steady solve).
  Run slow(single_tow(30, constant_velocity(3.0)));
  const double depth_3 = slow.node("depressor").position().z();
  const double tension_3 = slow.tension("primary", CableEnd::kStart);

  SECTION("alpha = 0.5 (the paper's centred box scheme): ringing, but no growth") {
    const StepResponse r = speed_step(csv, 0.5, dt, steps);
    const double change = std::abs(r.tension.front() - tension_3);
    const double first = ringing(r.tension, 1, third), last = ringing(r.tension, 2 * third, r.tension.size());
    INFO("tension change " << change << " N; alternation first third " << first << " N, middle "
                           << ringing(r.tension, third, 2 * third) << " N, last third " << last
                           << " N; smallest tension " << r.min_tension << " N");
    REQUIRE(r.finite);
    CHECK(r.min_tension > 0.0);
    // Non-vacuous: the centred scheme does not damp the axial ringing (model.md M2 expects
    // several per cent of the change), so there is something to bound.
    CHECK(first > 0.01 * change);
    CHECK(last <= first);
    // What a failing step would add to its message: the ringing, named (solver/step_oscillation.hpp).
    INFO(r.oscillation);
    CHECK_THAT(r.oscillation,
               Catch::Contains("alternated from step to step") && Catch::Contains("alpha = 0.5 "));
  }

  SECTION("alpha = 0.55: the ringing decays and the tow reaches the new steady state") {
    const StepResponse r = speed_step(csv, 0.55, dt, steps);
    const double first = ringing(r.tension, 1, third), last = ringing(r.tension, 2 * third, r.tension.size());
    INFO("alternation first third " << first << " N, last third " << last << " N; final depth "
                                    << r.final_depth
                                    << " m, minus the steady depth at 3 m/s: " << r.final_depth - depth_3
                                    << " m; final top tension minus steady: " << r.tension.back() - tension_3
                                    << " N (of " << tension_3 << " N)");
    REQUIRE(r.finite);
    // Off-centring by 0.05 damps the stiff modes by |R| -> 0.45/0.55 = 0.82 per step, i.e. a
    // factor 1e-7 over 100 steps; 1e-3 leaves room for the slower physical modes.
    constexpr double kRingingDecay = 1e-3;
    CHECK(last < kRingingDecay * first);
    // Steady states do not depend on alpha (no time-derivative terms survive), so the
    // settled transient must reach the 3 m/s steady tow. After 3000 s the depth is 1.2e-6 m
    // and the top tension 1.2e-9 (relative) from it (docs/validation.md); the bounds are these,
    // rounded up: a slower decay, or a steady state that depends on alpha, fails.
    constexpr double kDepthTolerance = 2e-6;    // [m]
    constexpr double kTensionTolerance = 1e-8;  // relative
    CHECK(std::abs(r.final_depth - depth_3) < kDepthTolerance);
    CHECK(std::abs(r.tension.back() - tension_3) < kTensionTolerance * tension_3);
    // Damped: nothing alternates any more.
    INFO(r.oscillation);
    CHECK(r.oscillation.empty());
  }
}

// ------------------------------------------------------------------ 3. transverse wave speed

/// Least-squares slope of y against x.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k], my += y[k];
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxy / sxx;
}

// Linear theory of rows 3 and 6 (model.md M14) for a straight, weightless, drag-free line:
// m1 dv_n/dt = T dphi/ds and dv_n/ds = (1+eT) dphi/dt, so v_n travels at
// sqrt(T / (m1 (1+eT))) in unstretched s, i.e. sqrt(T (1+eT) / m1) in space.
TEST_CASE("A transverse pulse on a taut line travels at sqrt(T/m1)", "[validation]") {
  TempDir dir("wave");
  const std::string csv = dir.file("bump.csv");
  // Sideways bump of the ship end: y(t) = A sin^2(pi (t - t0)/tau) on [t0, t0 + tau].
  // A is small so the extra stretch from the slope (~ (A pi/(c tau))^2 / 2) changes T by
  // well under 0.1 % (A = 0.2 m would already raise the speed by ~0.5 %).
  const double t0 = 0.5, tau = 2.0, amplitude = 0.02;  // [s], [s], [m]
  std::vector<double> t;
  std::vector<Eigen::Vector3d> r;
  const int samples = 250;  // knots every 0.01 s: on the time levels of dt = 0.05 s
  for (int k = 0; k <= samples; ++k) {
    const double tk = (t0 + tau) * k / samples;
    const double s = tk < t0 ? 0.0 : std::sin(kPi * (tk - t0) / tau);
    t.push_back(tk);
    r.emplace_back(0.0, amplitude * s * s, 0.0);
  }
  write_series(csv, t, r);

  const TautLine line;
  Run run(taut_line(line, time_series(csv, "position")));
  const double e = 1.0 / line.axial_stiffness;
  const double T = run.tension("line", CableEnd::kStart);
  const double m1 = 2.0 * kRho * kPi * 0.25 * line.diameter * line.diameter;  // m = rho A: m1 = 2 rho A
  const double c = std::sqrt(T * (1.0 + e * T) / m1);
  // The steady closure stretches the straight line to the span: T = EA (span/L - 1).
  CHECK(T == Approx(line.axial_stiffness * (line.span / line.length - 1.0)).epsilon(1e-6));

  // Step until the pulse has passed 3/4 of the line, before the anchor's reflection comes back
  // to the measured nodes (the window is chosen with the predicted c; only coarsely).
  const double dt = 0.05;  // c dt = 1.1 m against 2 m segments; ~20 nodes per pulse width
  const long steps = std::lround((t0 + tau + 0.9 * line.length / c) / dt);
  const int nodes = line.segments + 1;
  // Lateral displacement of every mesh node, integrated trapezoidally from the node
  // velocities in the state vector, and its zeroth and first moments in time.
  std::vector<double> disp(nodes, 0.0), v_prev(nodes, 0.0), m0(nodes, 0.0), m1t(nodes, 0.0), peak(nodes, 0.0);
  for (long n = 1; n <= steps; ++n) {
    run.sim->step(dt);
    for (int j = 0; j < nodes; ++j) {
      const double v = mesh_velocity(run, "line", j).y();
      disp[j] += 0.5 * dt * (v + v_prev[j]);
      v_prev[j] = v;
      m0[j] += dt * disp[j];
      m1t[j] += dt * (n * dt) * disp[j];
      peak[j] = std::max(peak[j], disp[j]);
    }
  }
  // Arrival time = centroid in time of the displacement pulse: it moves at the long-wave
  // speed and is insensitive to the scheme's dispersion of the short waves.
  const std::vector<Eigen::Vector3d> x = run.shape("line");
  std::vector<double> distance, arrival;
  double worst_peak = 0.0;
  for (int j = line.segments / 4; j <= 3 * line.segments / 4; ++j) {
    distance.push_back((x[j] - x[0]).norm());
    arrival.push_back(m1t[j] / m0[j]);
    worst_peak = std::max(worst_peak, std::abs(peak[j] / amplitude - 1.0));
  }
  const double c_fit = 1.0 / fitted_slope(distance, arrival);
  constexpr double kSpeedTolerance = 0.01;  // relative; m instead of m1 would be 29 % off
  constexpr double kPeakTolerance = 0.1;    // a lossless line keeps the pulse height
  INFO("T = " << T << " N, m1 = " << m1 << " kg/m, sqrt(T(1+eT)/m1) = " << c << " m/s, fitted " << c_fit
              << " m/s; worst relative change of the pulse height " << worst_peak);
  CHECK(std::abs(c_fit / c - 1.0) < kSpeedTolerance);
  CHECK(worst_peak < kPeakTolerance);
}

// ------------------------------------------------------------------ 4. rigid translation

TEST_CASE("Rigid translation at constant tow speed is an exact discrete steady state", "[validation]") {
  Run run(single_tow(30, constant_velocity(kPaperSpeed)));
  const Eigen::VectorXd x0 = run.sim->state();
  const Eigen::Vector3d offset0 = run.node("depressor").position() - run.node("ship").position();
  const auto& scales = run.sim->assembler().dofs().unknown_scales();
  double state_change = 0.0, offset_change = 0.0;
  for (int n = 0; n < 100; ++n) {
    run.sim->step(0.3);
    for (int i = 0; i < x0.size(); ++i)
      state_change = std::max(state_change, std::abs(run.sim->state()[i] - x0[i]) / scales[i]);
    const Eigen::Vector3d offset = run.node("depressor").position() - run.node("ship").position();
    offset_change = std::max(offset_change, (offset - offset0).norm());
  }
  // The steady solve and every step converge to the Newton tolerance 1e-8 (model.md section 7);
  // the state may relax by that much and no more. With the local-form compatibility rows
  // the tow would drift by mm/s (model.md M4: ~5 m in 600 s), i.e. ~1e-3 scaled.
  constexpr double kStateTolerance = 1e-8;   // scaled by each unknown's scale
  constexpr double kOffsetTolerance = 1e-6;  // [m] over 30 s
  INFO("largest scaled change of the state " << state_change << "; of the depressor-ship offset "
                                             << offset_change << " m");
  CHECK(state_change < kStateTolerance);
  CHECK(offset_change < kOffsetTolerance);
}

// ------------------------------------------------------------------ 5. position consistency

TEST_CASE("Single tow in waves: integrated depressor position = cable shape end, every step",
          "[validation]") {
  // model.md M5 / M4: with the inertial-form compatibility rows the trapezoidal shape and
  // the trapezoidal time integration of the end velocity agree to solver tolerance forever.
  Run run(single_tow(30, paper_wave_path()));
  constexpr double kGapTolerance = 1e-6;  // [m]
  double worst = 0.0;
  int worst_step = 0;
  for (int n = 1; n <= 2000; ++n) {  // 600 s at dt = 0.3 s
    run.sim->step(0.3);
    const double gap = (run.node("depressor").position() - run.shape("primary").back()).norm();
    if (gap > worst) {
      worst = gap;
      worst_step = n;
    }
  }
  INFO("largest gap " << worst << " m at step " << worst_step);
  CHECK(worst < kGapTolerance);
}

}  // namespace
}  // namespace cablenet::testing::dynamics
