#pragma once
// The modes of the time-continuous equations linearised about a state, and what a time step
// does to them (docs/model.md section 8, "The modes, isolated"). A stage's Jacobian is exactly
// affine in the inverse stage length, J = M / h + F, so two of them give M and F, and the
// generalised eigenproblem -F v = lambda M v the modes of M y' = -F y. Dense (QZ), so for
// networks up to kMaxModeUnknowns unknowns.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "core/model.hpp"
#include "solver/simulation.hpp"

namespace cablenet {

inline constexpr int kMaxModeUnknowns = 1000;
/// Rates beyond this no time step resolves [1/s]: with a singular M they are the pencil's
/// infinite eigenvalues, resolved only to rounding, and every scheme here damps or holds them.
inline constexpr double kFastestResolvedRate = 1e6;

struct LinearMode {
  std::complex<double> rate;  ///< lambda [1/s]: growth (real part) and angular frequency
  int unknown = 0;            ///< the unknown with the largest share of the mode's vector
};

struct LinearModes {
  int unknowns = 0;
  std::vector<LinearMode> resolved;  ///< finite modes with |lambda| below kFastestResolvedRate
  std::vector<LinearMode> growing;   ///< of those, real part above 1e-6 1/s; fastest first
};

/// Throws SolverError, naming the limit, when a network of `unknowns` is beyond the dense
/// analysis (kMaxModeUnknowns): a caller checks before it solves for the state to analyse.
void require_dense_modes(int unknowns);

/// The modes at state x and time t (water and element states as they are). Throws
/// SolverError as require_dense_modes does, when the stage
/// Jacobian is not affine in 1/h (an element's stage form that is not M47's), or when the QZ
/// iteration does not converge.
LinearModes linear_modes(const Model& model, const Eigen::VectorXd& x, double t);

/// A step's factor on a mode y' = lambda y at z = lambda dt: (1 + (1 - alpha) z) / (1 - alpha
/// z) for the box scheme (M43), R(z) = 1 + z b^T (I - z A)^-1 1 for sdirk3 (M47).
std::complex<double> step_factor(std::complex<double> z, TimeScheme scheme, double alpha);

}  // namespace cablenet
