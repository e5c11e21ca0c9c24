#pragma once
// Everything a time step of a Simulation depends on, as plain data, for checkpoints and
// `cablenet run --resume` (docs/outputs.md). io/checkpoint.* turns it into bytes; this
// layer only copies state in and out, bit for bit, and checks a checkpoint fits the model.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "solver/simulation.hpp"

namespace cablenet {

struct SimulationCheckpoint {
  /// The state an element keeps outside the Newton unknowns (Element::save_state).
  struct ElementState {
    std::string id;
    std::string type;
    std::vector<double> values;
  };

  double time = 0.0;     ///< [s]
  double last_dt = 0.0;  ///< [s] the last accepted step (the predictor's denominator)
  bool have_prev = false;
  SolverStats stats;
  int last_iterations = 0;
  double last_residual = 0.0;
  /// KLU counts of the whole run up to here, so the final summary counts every process.
  int klu_full_factorisations = 0;
  int klu_refactorisations = 0;
  Eigen::VectorXd x, x_old, x_prev, x_guess;
  /// The factorised Jacobian modified Newton reuses (as the matrices it came from).
  NewtonSolver::Memory newton;
  std::vector<ElementState> elements;  ///< cables, then nodes, in model order
};

}  // namespace cablenet
