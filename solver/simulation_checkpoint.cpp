// Simulation::save_checkpoint / restore_checkpoint: the full state of a run between two
// steps (docs/outputs.md, "Checkpoints and --resume"). A resumed run must take the very
// same steps, iterations and roundings as the uninterrupted one, so everything a step
// reads is copied bit for bit: the state vectors, the time, the last step (the linear
// predictor uses it), the statistics, what each element integrates in accept(), and the
// factorisation modified Newton reuses: as the matrices KLU computed it from, since KLU's
// factors are a deterministic function of them (KluSolver::Memory). So a checkpoint can
// be taken at any step (also on a signal) without perturbing the run.
#include "solver/simulation_checkpoint.hpp"

#include <string>

#include "core/diagnostics.hpp"
#include "solver/element_states.hpp"

namespace cablenet {

namespace {

void check_size(const Eigen::VectorXd& v, int n, const char* what) {
  if (v.size() != n)
    throw InputError(std::string("the checkpoint's ") + what + " has " + std::to_string(v.size()) +
                     " unknowns, the model " + std::to_string(n));
}

}  // namespace

SimulationCheckpoint Simulation::save_checkpoint() const {
  SimulationCheckpoint c;
  c.time = time_;
  c.last_dt = last_dt_;
  c.have_prev = have_prev_;
  c.stats = stats_;
  c.last_iterations = last_iterations_;
  c.last_residual = last_residual_;
  c.klu_full_factorisations = klu_full_factorisations();
  c.klu_refactorisations = klu_refactorisations();
  c.x = x_;
  c.x_old = x_old_;
  c.x_prev = x_prev_;
  c.x_guess = x_guess_;
  for (const Element* e : stateful_elements(*model_)) {
    SimulationCheckpoint::ElementState s{e->id(), std::string(e->type()), {}};
    e->save_state(s.values);
    c.elements.push_back(std::move(s));
  }
  c.newton = newton_.memory();
  return c;
}

void Simulation::restore_checkpoint(const SimulationCheckpoint& c) {
  // Check everything before changing anything: a refused checkpoint leaves the simulation as it was.
  const int n = assembler_.dofs().unknowns();
  check_size(c.x, n, "state");
  check_size(c.x_old, n, "old state");
  check_size(c.x_prev, n, "previous state");
  check_size(c.x_guess, n, "guess");
  const std::vector<Element*> elements = stateful_elements(*model_);
  if (c.elements.size() != elements.size())
    throw InputError("the checkpoint has " + std::to_string(c.elements.size()) + " elements, the model " +
                     std::to_string(elements.size()));
  std::vector<double> scratch;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = *elements[i];
    const SimulationCheckpoint::ElementState& s = c.elements[i];
    if (s.id != e.id() || s.type != e.type())
      throw InputError("checkpoint element " + std::to_string(i) + " is " + s.type + " '" + s.id +
                       "', the model's is " + std::string(e.type()) + " '" + e.id() + "'");
    // The count save_state() writes does not depend on the values, so a fresh save tells
    // how many values load_state() will read.
    scratch.clear();
    e.save_state(scratch);
    if (scratch.size() != s.values.size())
      throw InputError("checkpoint element " + s.type + " '" + s.id + "' has " +
                       std::to_string(s.values.size()) + " state values, this version expects " +
                       std::to_string(scratch.size()));
  }

  time_ = c.time;
  last_dt_ = c.last_dt;
  have_prev_ = c.have_prev;
  levels_known_ = c.have_prev ? 2 : 1;  // the level before x_prev_ is not checkpointed
  stats_ = c.stats;
  last_iterations_ = c.last_iterations;
  last_residual_ = c.last_residual;
  x_ = c.x;
  x_old_ = c.x_old;
  x_prev_ = c.x_prev;
  x_guess_ = c.x_guess;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const double* in = c.elements[i].values.data();
    elements[i]->load_state(in);
  }
  model_->refresh_port_frames();  // cables read back their angle frames
  if (!newton_.restore(c.newton))
    throw InputError("the checkpoint's factorised Jacobian does not fit the model's sparsity pattern");
  klu_offset_[0] = c.klu_full_factorisations - newton_.klu().full_factorisations();
  klu_offset_[1] = c.klu_refactorisations - newton_.klu().refactorisations();
}

}  // namespace cablenet
