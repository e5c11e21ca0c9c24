#pragma once
// The three-stage, third-order, L-stable singly diagonally implicit Runge-Kutta tableau of
// Alexander (1977), stiffly accurate (its last stage is the step's result) (docs/model.md
// section 1.1, M47). Every stage is a backward-Euler box step of length gamma dt from a
// starting value that combines the earlier stages, so all stages share one Jacobian.
namespace cablenet::sdirk3 {

/// The root of 6 g^3 - 18 g^2 + 9 g - 1 = 0 in (1/6, 1/2) that makes the scheme L-stable.
inline constexpr double kGamma = 0.43586652150845899941;
inline constexpr int kStages = 3;
/// Butcher matrix a_ij (lower triangle, a_ii = gamma); its last row is the weights b_j.
inline constexpr double kA[kStages][kStages] = {
    {kGamma, 0.0, 0.0},
    {(1.0 - kGamma) / 2.0, kGamma, 0.0},
    {-(6.0 * kGamma * kGamma - 16.0 * kGamma + 1.0) / 4.0,
     (6.0 * kGamma * kGamma - 20.0 * kGamma + 5.0) / 4.0, kGamma}};
/// Stage times as fractions of the step: c_i = sum_j a_ij.
inline constexpr double kC[kStages] = {kGamma, (1.0 + kGamma) / 2.0, 1.0};

}  // namespace cablenet::sdirk3
