// KluSolver's refactorisation: klu_refactor keeps the pivots of the first factorisation,
// so pivots that went bad for new values must be detected (reciprocal pivot growth) and
// replaced by a full factorisation; modified Newton asks for the check only when a fresh
// Jacobian contracts poorly (solver/newton.cpp), so both paths are exercised here.
#include "solver/klu_solver.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace {

// A 2 x 2 matrix with both entries of each column stored (CSC).
const int kColPtr[] = {0, 2, 4};
const int kRowIndex[] = {0, 1, 0, 1};
// Diagonally dominant: the first factorisation pivots on the diagonal.
const double kDominant[] = {1.0, 1e-3, 1e-3, 1.0};
// [[1e-14, 1], [1, 1e-3]]: the diagonal pivot 1e-14 gives a growth of about 1e14.
const double kAntiDiagonal[] = {1e-14, 1.0, 1.0, 1e-3};

double residual_after_solve(cablenet::KluSolver& klu, const double* a) {
  double x[2] = {1.0, 2.0};
  REQUIRE(klu.solve(x));
  const double r0 = a[0] * x[0] + a[2] * x[1] - 1.0;
  const double r1 = a[1] * x[0] + a[3] * x[1] - 2.0;
  return std::max(std::abs(r0), std::abs(r1));
}

}  // namespace

TEST_CASE("KLU refactorisation: pivots gone bad are detected and replaced", "[unit]") {
  cablenet::KluSolver klu;
  klu.analyze(2, kColPtr, kRowIndex);
  REQUIRE(klu.factor(kDominant));
  CHECK(klu.full_factorisations() == 1);
  CHECK_FALSE(klu.pivots_suspect(kDominant));  // a full factorisation is never suspect

  // Unchecked (modified Newton's refresh): the old pivots are reused as they are ...
  REQUIRE(klu.factor(kAntiDiagonal, false));
  CHECK(klu.refactorisations() == 1);
  CHECK(klu.full_factorisations() == 1);
  // ... and the check, asked for afterwards, says they went bad.
  CHECK(klu.pivots_suspect(kAntiDiagonal));

  // Good pivots for these values: refactorised and not suspect.
  REQUIRE(klu.factor(kDominant));
  CHECK(klu.refactorisations() == 2);
  CHECK_FALSE(klu.pivots_suspect(kDominant));
  CHECK(residual_after_solve(klu, kDominant) < 1e-14);

  // Checked (exact Newton): the bad refactorisation is replaced by a full one with fresh
  // pivots, whose solve is accurate.
  REQUIRE(klu.factor(kAntiDiagonal, true));
  CHECK(klu.full_factorisations() == 2);
  CHECK(residual_after_solve(klu, kAntiDiagonal) < 1e-14);

  // After forget_pivots() the next factorisation is a full one.
  klu.forget_pivots();
  REQUIRE(klu.factor(kDominant, false));
  CHECK(klu.full_factorisations() == 3);
}

TEST_CASE("KLU memory: a Memory taken keeps its factorisation while the solver goes on", "[unit]") {
  // A checkpoint shares the solver's matrices instead of copying them; the solver's next
  // factorisations must not write into what the checkpoint holds.
  const double b[] = {0.3, -0.7};
  cablenet::KluSolver klu;
  klu.analyze(2, kColPtr, kRowIndex);
  REQUIRE(klu.factor(kDominant));
  const cablenet::KluSolver::Memory full = klu.memory();
  CHECK(full.values == full.pivot_values);  // not refactored: one matrix
  const double refactored_values[] = {2.0, 1e-3, 2e-3, 1.5};
  REQUIRE(klu.factor(refactored_values, false));
  const cablenet::KluSolver::Memory kept = klu.memory();
  double expected[] = {b[0], b[1]};
  REQUIRE(klu.solve(expected));

  // The solver goes on: a refactorisation (in place, were the matrix not shared) and fresh pivots.
  const double later[] = {3.0, 5e-3, 4e-3, 2.5};
  REQUIRE(klu.factor(later, false));
  REQUIRE(klu.factor(kAntiDiagonal, true));
  CHECK(klu.full_factorisations() == 2);
  CHECK((*kept.values)[0] == 2.0);
  CHECK((*kept.pivot_values)[0] == kDominant[0]);

  cablenet::KluSolver restored;
  restored.analyze(2, kColPtr, kRowIndex);
  REQUIRE(restored.restore(kept));
  double x[] = {b[0], b[1]};
  REQUIRE(restored.solve(x));
  CHECK(x[0] == expected[0]);  // bit for bit: the same factors
  CHECK(x[1] == expected[1]);
  // The restored solver's own next refactorisation does not write into the checkpoint's matrices.
  REQUIRE(restored.factor(later, false));
  CHECK((*kept.values)[0] == 2.0);
}
