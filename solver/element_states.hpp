#pragma once
// What the elements keep outside the Newton unknowns (Element::save_state: integrated
// positions, attitudes, angle frames), as one flat vector: for checkpoints and for the
// Runge-Kutta stages, which combine it from stage to stage like the unknowns.
#include <vector>

#include "core/model.hpp"

namespace cablenet {

/// Every element that can keep state, in the order Simulation::accept_all() visits them.
std::vector<Element*> stateful_elements(const Model& m);
/// Every element's save_state(), in that order.
std::vector<double> save_element_states(const Model& m);
/// Gives back what save_element_states() returned (for the same model).
void load_element_states(const Model& m, const std::vector<double>& states);
/// Every element's save_stage_state(), and its load: what the Runge-Kutta stages combine.
std::vector<double> save_stage_states(const Model& m);
void load_stage_states(const Model& m, const std::vector<double>& states);

}  // namespace cablenet
