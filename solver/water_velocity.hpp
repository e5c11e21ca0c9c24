#pragma once
// The water at every cable mesh node and body, from where they are (docs/model.md M36, M44):
// node positions are not Newton unknowns, so a sheared current and the waves are read at
// positions the solver predicts from the last accepted level and holds through a step.
#include <vector>

#include "core/model.hpp"
#include "core/network.hpp"

namespace cablenet {

/// The step (or the steady solve) the water is set for.
struct WaterPrediction {
  double lead = 0.0;   ///< positions are read at r + lead dr/dt (alpha dt in a step; 0 steady) [s]
  double t_old = 0.0;  ///< [s]
  double t_new = 0.0;  ///< [s]
  bool waves = false;  ///< false: the current alone (the steady start is in calm water)
  /// A Runge-Kutta stage (docs/model.md 1.1): the water at t_new only, its old level set so
  /// that the relative velocity's difference carries (t_new - t_old) dU/dt at t_new exactly.
  bool stage = false;
  /// The level before `state`, and the weight of the velocity's change since it: positions
  /// are then read at r + lead V + curve (V - V_previous), to second order in the lead (M47).
  const StateView* previous = nullptr;
  double curve = 0.0;
};

/// Sets every element's water (CableBase / NodeElement::set_water) to the current and, when
/// `step.waves`, the waves at the positions r + lead dr/dt of each mesh node and body, positions
/// rebuilt along the forest's cables from the placed nodes (M5), velocities from `state` (M36).
/// `depths` receives those positions' depths (cables' mesh nodes, then nodes); returns the
/// largest change from the depths it held on entry (infinity when its size differs).
double set_water(Model& model, const StateView& state, const WaterPrediction& step,
                 std::vector<double>& depths);

}  // namespace cablenet
