// StaticPivotLu (through KluSolver, which gives it KLU's pivots and patterns): solves
// agree with a dense LU on matrices with several diagonal blocks (KLU's block triangular
// form), singleton blocks and fill, after the first factorisation and after
// refactorisations with new values on the same pattern.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "solver/klu_solver.hpp"

namespace {

/// A CSC pattern with a dense counterpart for checking.
struct TestMatrix {
  int n = 0;
  std::vector<int> col_ptr, row_index;
  std::vector<std::pair<int, int>> entries;  ///< (row, column) in CSC order

  /// Values for this pattern: a random matrix, diagonally weighted by `diagonal`.
  std::vector<double> values(std::mt19937& rng, double diagonal) const {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> v(entries.size());
    for (std::size_t p = 0; p < entries.size(); ++p)
      v[p] = u(rng) + (entries[p].first == entries[p].second ? diagonal : 0.0);
    return v;
  }
  Eigen::MatrixXd dense(const std::vector<double>& v) const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t p = 0; p < entries.size(); ++p) a(entries[p].first, entries[p].second) = v[p];
    return a;
  }
};

/// Three coupled blocks in block upper triangular form, scrambled by a permutation so that
/// KLU has to find the blocks: a 6-wide banded block (cable-like), a lone singleton, and a
/// block with a random sparse pattern; the later blocks feed the earlier ones.
TestMatrix make_matrix(std::mt19937& rng) {
  const int n1 = 24, n2 = 1, n3 = 15;
  TestMatrix m;
  m.n = n1 + n2 + n3;
  std::vector<std::vector<bool>> has(m.n, std::vector<bool>(m.n, false));
  for (int i = 0; i < n1; ++i)
    for (int j = std::max(0, i - 6); j < std::min(n1, i + 7); ++j) has[i][j] = true;
  has[n1][n1] = true;
  std::bernoulli_distribution sparse(0.25);
  const int b3 = n1 + n2;
  for (int i = b3; i < m.n; ++i) {
    has[i][i] = true;
    has[i][b3 + (i - b3 + 1) % n3] = true;  // a cycle: one strongly connected block
    for (int j = b3; j < m.n; ++j)
      if (sparse(rng)) has[i][j] = true;
  }
  // Couplings from later blocks' unknowns into earlier blocks' rows (block upper triangular).
  for (int k = 0; k < 10; ++k) has[k * 2][n1 + n2 + k % n3] = true;
  has[3][n1] = true;
  has[n1][b3 + 4] = true;
  // Scramble rows and columns.
  std::vector<int> rp(m.n), cp(m.n);
  for (int i = 0; i < m.n; ++i) rp[i] = cp[i] = i;
  std::shuffle(rp.begin(), rp.end(), rng);
  std::shuffle(cp.begin(), cp.end(), rng);
  m.col_ptr.assign(m.n + 1, 0);
  for (int j = 0; j < m.n; ++j) {
    for (int i = 0; i < m.n; ++i)
      if (has[rp[i]][cp[j]]) {
        m.row_index.push_back(i);
        m.entries.push_back({i, j});
      }
    m.col_ptr[j + 1] = static_cast<int>(m.row_index.size());
  }
  return m;
}

double solve_error(cablenet::KluSolver& klu, const TestMatrix& m, const std::vector<double>& v,
                   std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd b(m.n);
  for (int i = 0; i < m.n; ++i) b[i] = u(rng);
  Eigen::VectorXd x = b;
  REQUIRE(klu.solve(x.data()));
  const Eigen::VectorXd reference = m.dense(v).partialPivLu().solve(b);
  return (x - reference).lpNorm<Eigen::Infinity>() / reference.lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST_CASE("Static-pivot LU: solves agree with a dense LU across blocks and refactorisations", "[unit]") {
  std::mt19937 rng(20261214);
  const TestMatrix m = make_matrix(rng);
  cablenet::KluSolver klu;
  klu.analyze(m.n, m.col_ptr.data(), m.row_index.data());

  const std::vector<double> first = m.values(rng, 4.0);
  REQUIRE(klu.factor(first.data()));
  CHECK(klu.full_factorisations() == 1);
  CHECK(klu.factors().blocks() >= 3);  // the three blocks (KLU may split the banded one further)
  CHECK(klu.factors().factor_nonzeros() > 0);
  CHECK(solve_error(klu, m, first, rng) < 1e-12);

  // New values on the same pattern: refactorised on the first pivots, still accurate.
  for (int k = 0; k < 5; ++k) {
    const std::vector<double> next = m.values(rng, 4.0);
    REQUIRE(klu.factor(next.data(), false));
    CHECK(solve_error(klu, m, next, rng) < 1e-10);
  }
  CHECK(klu.refactorisations() == 5);
  CHECK(klu.full_factorisations() == 1);

  // A checkpoint's memory rebuilds the same factors: the same solution bit for bit.
  const cablenet::KluSolver::Memory memory = klu.memory();
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m.n, -1.0, 2.0), x1 = b, x2 = b;
  REQUIRE(klu.solve(x1.data()));
  cablenet::KluSolver restored;
  restored.analyze(m.n, m.col_ptr.data(), m.row_index.data());
  REQUIRE(restored.restore(memory));
  REQUIRE(restored.solve(x2.data()));
  CHECK((x1 - x2).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("Static-pivot LU: a zero pivot is refused and fresh pivots are chosen", "[unit]") {
  // [[a, 1], [1, 1]] pivots on a while |a| >= 1; a = 0 leaves the old pivot order a zero
  // pivot, which a full factorisation (row exchange) handles.
  const int col_ptr[] = {0, 2, 4};
  const int row_index[] = {0, 1, 0, 1};
  const double good[] = {2.0, 1.0, 1.0, 1.0};
  const double zero_pivot[] = {0.0, 1.0, 1.0, 1.0};
  cablenet::KluSolver klu;
  klu.analyze(2, col_ptr, row_index);
  REQUIRE(klu.factor(good));
  REQUIRE(klu.factor(zero_pivot, false));
  CHECK(klu.full_factorisations() == 2);
  double x[2] = {3.0, 5.0};  // [[0, 1], [1, 1]] x = (3, 5): x = (2, 3)
  REQUIRE(klu.solve(x));
  CHECK(x[0] == Approx(2.0).epsilon(1e-15));
  CHECK(x[1] == Approx(3.0).epsilon(1e-15));
}
