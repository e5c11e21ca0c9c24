#pragma once
// The three foil configurations of elements/foil/README.md in small steady tows (inline JSON,
// SI units, ship at the origin towing towards -x at kFoilTowSpeed): a paravane on a spread rope,
// a bird in-line between a lead-in and a streamer, a hydrodynamic depressor on a tow wire.
// Shared by tests/conformance/foil_jacobian_test.cpp and tests/validation/foil_test.cpp.
#include <nlohmann/json.hpp>

namespace cablenet::testing {

inline constexpr double kFoilTowSpeed = 2.5;  ///< [m/s]
inline constexpr double kFoilRho = 1025.0;    ///< [kg/m^3]
inline constexpr double kBirdArea = 0.25;     ///< [m^2], its wings together

/// A symmetric section with a stall near 20 deg (the table of examples/paravane_tow.json).
inline nlohmann::json stalling_lift_curve() {
  return nlohmann::json::array(
      {{-40.0, -0.9}, {-20.0, -1.3}, {-10.0, -0.9}, {0.0, 0.0}, {10.0, 0.9}, {20.0, 1.3}, {40.0, 0.9}});
}

/// One cable of `type` from `from` to `to`, `length` [m] in `segments`.
inline nlohmann::json foil_cable(const char* id, const char* type, const char* from, const char* to,
                                 double length, int segments) {
  return {{"id", id}, {"cable_type", type}, {"from", from},
          {"to", to}, {"length", length},   {"segments", segments}};
}

inline nlohmann::json foil_tow(nlohmann::json nodes, nlohmann::json cables) {
  using J = nlohmann::json;
  J ship = {{"id", "ship"},
            {"type", "ship"},
            {"position", {0.0, 0.0, 0.0}},
            {"motion", {{"type", "constant_velocity"}, {"velocity", {-kFoilTowSpeed, 0.0, 0.0}}}}};
  nodes.insert(nodes.begin(), ship);
  return J{{"name", "foil_tow"},
           {"environment", {{"water_density", kFoilRho}, {"gravity", 9.81}}},
           {"cable_types",
            {{"wire",
              {{"mass_per_length", 3.0},
               {"diameter", 0.03},
               {"tangential_drag", 0.02},
               {"normal_drag", 1.5},
               {"axial_stiffness", 5.0e7}}},
             {"neutral",
              {{"neutrally_buoyant", true},
               {"diameter", 0.05},
               {"tangential_drag", 0.005},
               {"normal_drag", 1.2},
               {"axial_stiffness", 1.0e7}}}}},
           {"nodes", nodes},
           {"cables", cables},
           {"simulation", {{"duration", 10.0}, {"dt", 0.5}, {"alpha", 0.5}}}};
}

/// The paravane: vertical span, fixed `angle` [deg], on 200 m of wire.
inline nlohmann::json paravane_tow(double angle = 15.0) {
  using J = nlohmann::json;
  J foil = {{"id", "paravane"},         {"type", "foil"}, {"span", "vertical"},
            {"angle", angle},           {"area", 4.0},    {"lift_curve", stalling_lift_curve()},
            {"drag_coefficient", 0.3},  {"mass", 1500.0}, {"added_mass", 800.0},
            {"weight_in_water", 1000.0}};
  return foil_tow(J::array({foil}), J::array({foil_cable("rope", "wire", "ship", "paravane", 200.0, 40)}));
}

/// The bird: horizontal span, a PD law on depth (commanded 8 m), in-line between a neutrally
/// buoyant lead-in (100 m) and streamer (300 m) ending on a neutral drogue.
inline nlohmann::json bird_tow(double depth_gain = 20.0, double rate_gain = 10.0) {
  using J = nlohmann::json;
  J bird = {{"id", "bird"},
            {"type", "foil"},
            {"span", "horizontal"},
            {"area", kBirdArea},
            {"lift_curve", J::array({{-30.0, -1.5}, {30.0, 1.5}})},
            {"depth_control",
             {{"commanded_depth", 8.0},
              {"depth_gain", depth_gain},
              {"rate_gain", rate_gain},
              {"max_deflection", 20.0}}},
            {"drag_coefficient", 0.1},
            {"mass", 20.0},
            {"added_mass", 5.0}};
  J tail = {{"id", "tail"}, {"type", "drogue"}, {"drag_coefficient", 1.0}, {"area", 0.5}};
  return foil_tow(J::array({bird, tail}),
                  J::array({foil_cable("lead_in", "neutral", "ship", "bird", 100.0, 20),
                            foil_cable("streamer", "neutral", "bird", "tail", 300.0, 12)}));
}

/// The hydrodynamic depressor: horizontal span at a fixed negative `angle` [deg] (downward
/// lift), neutrally buoyant, on 150 m of wire.
inline nlohmann::json depressor_tow(double angle = -15.0) {
  using J = nlohmann::json;
  J foil = {{"id", "depressor"},       {"type", "foil"}, {"span", "horizontal"},
            {"angle", angle},          {"area", 1.0},    {"lift_curve", stalling_lift_curve()},
            {"drag_coefficient", 0.2}, {"mass", 300.0},  {"added_mass", 100.0}};
  return foil_tow(J::array({foil}), J::array({foil_cable("wire", "wire", "ship", "depressor", 150.0, 30)}));
}

}  // namespace cablenet::testing
