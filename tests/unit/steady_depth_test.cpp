// The steady depth iteration of bodies that read their depth (solver/steady_depth.hpp, docs/model.md
// 5.2) on loops shaped like the solver's: D(d) the depths the cables place the bodies at when their
// controllers read d, g(d) = D(d) - d, and dD/dd given exactly as the solver's linearisation gives it.
#include "solver/steady_depth.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

/// Passes of DepthNewton from d0 until max |g| < tol (or -1 after max_passes, the solver's 50).
template <class D, class Slope>
int passes(D placed, Slope slope, Vec d0, double tol = 1e-8, int max_passes = 50) {
  cablenet::DepthNewton newton(std::move(d0));
  for (int k = 0; k < max_passes; ++k) {
    const Vec d = newton.assumed();
    const Vec g = placed(d) - d;
    if (g.cwiseAbs().maxCoeff() < tol) return k;
    newton.next(g, [&] { return slope(d); });
  }
  return -1;
}

double sech2(double x) { return 1.0 / (std::cosh(x) * std::cosh(x)); }

}  // namespace

TEST_CASE("steady depth: Newton steps converge where the fixed point diverges", "[unit]") {
  // A saturating PD fin behind an elastic tow: D(d) = 87.39 - 10 tanh(5.3 (d - 87)), slope -53
  // at the root like the example towfish's (measured, docs/model.md 5.2), +-10 m when saturated;
  // the first guess 9.8 m too deep as there: the plain Newton step overshoots to the other
  // saturated side and is halved back.
  const auto towfish = [](const Vec& d) {
    return Vec::Constant(1, 87.39 - 10.0 * std::tanh(5.3 * (d[0] - 87.0)));
  };
  const auto towfish_slope = [](const Vec& d) {
    return Mat::Constant(1, 1, -53.0 * sech2(5.3 * (d[0] - 87.0)));
  };
  const int n = passes(towfish, towfish_slope, Vec::Constant(1, 96.8));
  INFO("passes " << n);
  CHECK(n > 0);
  CHECK(n <= 12);  // measured 8; the solver's limit is 50
  // The plain fixed point d <- D(d) on the same loop leaves the root from 1 mm off it.
  const double root = 87.0 + std::atanh(0.039) / 5.3;  // D(root) = root to 1e-3 m
  double d = root + 0.001;
  for (int k = 0; k < 5; ++k) d = towfish(Vec::Constant(1, d))[0];
  CHECK(std::abs(d - root) > 1.0);
  // A gap that never closes (no root) is reported as not converged, never a NaN.
  CHECK(passes([](const Vec& d) { return Vec(d.array() + 1.0); },
               [](const Vec&) { return Mat::Identity(1, 1); }, Vec::Constant(1, 10.0)) == -1);
}

TEST_CASE("steady depth: coupled birds along a streamer converge together", "[unit]") {
  // Nineteen birds on one streamer. Each bird's PD law sets its lift, -2 tanh(10 e) [m of
  // depth] for a depth error e (slope -20 at the root, saturated 0.2 m off); the lift of a bird
  // kinks the streamer, which moves that bird and, less and less, every bird behind it
  // (compliance 0.9^(i-k)), and the streamer is placed 0.3 m too deep without lift. A bird's
  // column of dD/dd is then its own controller's slope times the compliances: where one bird's
  // law is steep, all the birds behind it move. Newton on all of them from the commanded depth
  // (where the solver starts, the laws' linear range) converges quadratically; with only the
  // diagonal of the loop's Jacobian (each bird alone, all one secant iteration per bird could
  // see) it does not converge in the solver's 50 passes, even from 5 cm off the root.
  constexpr int kBirds = 19;
  constexpr double kTarget = 8.0;
  Mat compliance = Mat::Zero(kBirds, kBirds);
  for (int i = 0; i < kBirds; ++i)
    for (int k = 0; k <= i; ++k) compliance(i, k) = std::pow(0.9, i - k);
  const auto placed = [&](const Vec& d) {
    const Vec lift = (-2.0 * (10.0 * (d.array() - kTarget)).tanh()).matrix();
    return Vec((compliance * lift).array() + kTarget + 0.3);
  };
  const auto slope = [&](const Vec& d) {
    Vec own(kBirds);
    for (int k = 0; k < kBirds; ++k) own[k] = -20.0 * sech2(10.0 * (d[k] - kTarget));
    return Mat(compliance * own.asDiagonal());
  };
  const int n = passes(placed, slope, Vec::Constant(kBirds, kTarget));
  INFO("passes " << n);
  CHECK(n > 0);
  CHECK(n <= 6);  // measured 3
  const auto diagonal = [&](const Vec& d) { return Mat(slope(d).diagonal().asDiagonal()); };
  CHECK(passes(placed, diagonal, Vec::Constant(kBirds, kTarget)) == -1);
  CHECK(passes(placed, diagonal, Vec::Constant(kBirds, kTarget + 0.05)) == -1);
}
