// The steady depth iteration of bodies that read their depth (solver/steady_depth.hpp, docs/model.md
// 5.2) on scalar loops shaped like the towfish's: D(d) the depth the cables place the body at when
// its fin reads d, g(d) = D(d) - d.
#include "solver/steady_depth.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace {

/// Iterations of DepthRoot from d0 until |g| < tol (or -1 after max_passes, the solver's 50).
template <class G>
int passes(G g, double d0, double tol = 1e-8, int max_passes = 50) {
  cablenet::DepthRoot root(d0);
  for (int k = 0; k < max_passes; ++k) {
    const double gap = g(root.assumed());
    if (std::abs(gap) < tol) return k;
    root.next(gap);
  }
  return -1;
}

}  // namespace

TEST_CASE("steady depth: secant steps converge where the fixed point diverges", "[unit]") {
  // A saturating PD fin behind an elastic tow: D(d) = 87.39 - 10 tanh(5.3 (d - 87)), slope -53
  // at the root like the example towfish's (measured, docs/model.md 5.2), +-10 m when saturated;
  // the first guess 9.8 m too deep as there.
  const auto towfish = [](double d) { return 87.39 - 10.0 * std::tanh(5.3 * (d - 87.0)) - d; };
  const int n = passes(towfish, 96.8);
  INFO("passes " << n);
  CHECK(n > 0);
  CHECK(n <= 20);  // measured 12; the solver's limit is 50
  // The plain fixed point d <- D(d) on the same loop leaves the root from 1 mm off it.
  cablenet::DepthRoot r(96.8);
  for (int k = 0; k < 50 && std::abs(towfish(r.assumed())) >= 1e-12; ++k) r.next(towfish(r.assumed()));
  const double root = r.assumed();
  double d = root + 0.001;
  for (int k = 0; k < 5; ++k) d += towfish(d);
  CHECK(std::abs(d - root) > 1.0);
  // A gentle loop (slope -0.5, no saturation) converges too, in a few secant steps.
  CHECK(passes([](double d) { return 30.0 - 0.5 * (d - 20.0) - d; }, 0.0) <= 6);
  // A gap that never closes (no root) is reported as not converged, never a NaN.
  CHECK(passes([](double) { return 1.0; }, 10.0) == -1);
}
