#include "solver/linear_modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <string>

#include "core/diagnostics.hpp"
#include "solver/assembler.hpp"
#include "solver/sdirk3.hpp"

namespace cablenet {

namespace {

/// The stage Jacobian (w_new = 1, w_old = 0, at the stage's start) at 1/h = inv, dense.
Eigen::MatrixXd stage_jacobian(Assembler& a, const Eigen::VectorXd& x, double t, double inv) {
  const TimeLevels tl{Mode::kTransient, t - 1.0 / inv, t, inv, 1.0, 0.0, true};
  a.assemble(tl, x, x, true);
  const std::vector<int>& columns = a.pattern().column_pointers();
  const std::vector<int>& rows = a.pattern().row_indices();
  const int n = a.pattern().size();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n; ++c)
    for (int k = columns[c]; k < columns[c + 1]; ++k) j(rows[k], c) = a.values()[k];
  return j;
}

/// Scales rows, then columns, of the pencil (A, B) by the largest entry of A + s B in each:
/// neither changes the eigenvalues, and the QZ iteration sees entries of one size. Returns the
/// column factors, which turn the scaled pencil's eigenvectors into the unknowns' (v = D w).
Eigen::VectorXd equilibrate(Eigen::MatrixXd& a, Eigen::MatrixXd& b, double s) {
  for (int r = 0; r < a.rows(); ++r)
    if (const double m = (a.row(r) + s * b.row(r)).cwiseAbs().maxCoeff(); m > 0.0) {
      a.row(r) /= m;
      b.row(r) /= m;
    }
  Eigen::VectorXd columns = Eigen::VectorXd::Ones(a.cols());
  for (int c = 0; c < a.cols(); ++c)
    if (const double m = (a.col(c) + s * b.col(c)).cwiseAbs().maxCoeff(); m > 0.0) {
      a.col(c) /= m;
      b.col(c) /= m;
      columns(c) = 1.0 / m;
    }
  return columns;
}

}  // namespace

void require_dense_modes(int unknowns) {
  if (unknowns > kMaxModeUnknowns)
    throw SolverError("the mode analysis is a dense eigensolve, for at most " +
                      std::to_string(kMaxModeUnknowns) + " unknowns; this network has " +
                      std::to_string(unknowns));
}

LinearModes linear_modes(const Model& model, const Eigen::VectorXd& x, double t) {
  Assembler a(model);
  LinearModes out;
  out.unknowns = a.pattern().size();
  require_dense_modes(out.unknowns);
  // Three stage lengths: two give M and F, the third checks that J is affine in 1/h.
  const double i1 = 100.0, i2 = 1000.0, i3 = 37.0;
  const Eigen::MatrixXd j1 = stage_jacobian(a, x, t, i1), j2 = stage_jacobian(a, x, t, i2),
                        j3 = stage_jacobian(a, x, t, i3);
  Eigen::MatrixXd m = (j2 - j1) / (i2 - i1);
  Eigen::MatrixXd f = j1 - i1 * m;
  if (const double departure = (j3 - f - i3 * m).norm() / j3.norm(); departure > 1e-10)
    throw SolverError("the stage Jacobian is not affine in 1/dt (relative departure " +
                      std::to_string(departure) +
                      "): an element's stage form is not docs/model.md M47's, so its modes are not defined");
  Eigen::MatrixXd minus_f = -f;
  const Eigen::VectorXd columns = equilibrate(minus_f, m, i1);
  const Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz(minus_f, m, true);
  if (qz.info() != Eigen::Success)
    throw SolverError("the QZ iteration of the mode analysis did not converge");
  const Eigen::VectorXcd alphas = qz.alphas();
  const Eigen::VectorXd betas = qz.betas();
  for (int k = 0; k < alphas.size(); ++k) {
    if (std::abs(betas(k)) <= std::abs(alphas(k)) / kFastestResolvedRate) continue;  // infinite or too fast
    int largest = 0;
    (qz.eigenvectors().col(k).cwiseAbs().cwiseProduct(columns)).maxCoeff(&largest);
    out.resolved.push_back({alphas(k) / betas(k), largest});
    if (out.resolved.back().rate.real() > 1e-6) out.growing.push_back(out.resolved.back());
  }
  std::sort(out.growing.begin(), out.growing.end(),
            [](const LinearMode& p, const LinearMode& q) { return p.rate.real() > q.rate.real(); });
  return out;
}

std::complex<double> step_factor(std::complex<double> z, TimeScheme scheme, double alpha) {
  if (scheme == TimeScheme::kBox) return (1.0 + (1.0 - alpha) * z) / (1.0 - alpha * z);
  // (I - z A) k = 1 by forward substitution (A is lower triangular), then 1 + z b^T k.
  std::complex<double> k[sdirk3::kStages];
  for (int i = 0; i < sdirk3::kStages; ++i) {
    std::complex<double> rhs = 1.0;
    for (int j = 0; j < i; ++j) rhs += z * sdirk3::kA[i][j] * k[j];
    k[i] = rhs / (1.0 - z * sdirk3::kA[i][i]);
  }
  std::complex<double> r = 1.0;
  for (int j = 0; j < sdirk3::kStages; ++j) r += z * sdirk3::kA[sdirk3::kStages - 1][j] * k[j];
  return r;
}

}  // namespace cablenet
