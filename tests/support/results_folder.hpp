#pragma once
// What the tests of results folders share (runs written, interrupted, resumed, failed): counting
// a history's rows, looking for a left-over .tmp file, and the topologies they run.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace cablenet::testing {

/// Lines in a file (a history's header and rows); 0 when it does not exist yet.
inline int count_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

/// True when a .tmp file is anywhere in the folder.
inline bool has_tmp_file(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") return true;
  return false;
}

/// The shipped two-part tow (junction, ball, 6-DOF vehicle: every kind of element state) with a
/// checkpoint every `checkpoint_interval` s of simulated time, every one written however fast the
/// run (no wall-time floor), shapes every `shape_interval` s when > 0; written into `dir`.
inline std::string checkpointed_two_part_tow(const TempDir& dir, double checkpoint_interval,
                                             double shape_interval = 0.0) {
  nlohmann::json j = read_json_file("topologies/two_part_tow.json");
  if (shape_interval > 0.0) j["output"]["shape_interval"] = shape_interval;
  j["output"]["checkpoint_interval"] = checkpoint_interval;
  j["output"]["checkpoint_wall_interval"] = 0.0;
  return dir.file("tow.json", j.dump(2));
}

/// A ship (moving by `ship_motion`) towing a ball depressor of 2 t in water on 100 m of cable of
/// axial stiffness `axial_stiffness` [N] in 10 segments, 3 s in 0.3 s steps by default.
inline nlohmann::json depressor_tow(const std::string& name, const nlohmann::json& ship_motion,
                                    double axial_stiffness) {
  return {
      {"name", name},
      {"cable_types",
       {{"steel",
         {{"mass_per_length", 2.7},
          {"diameter", 0.02},
          {"tangential_drag", 0.02},
          {"normal_drag", 2.0},
          {"axial_stiffness", axial_stiffness}}}}},
      {"nodes",
       {{{"id", "ship"}, {"type", "ship"}, {"position", {0.0, 0.0, 0.0}}, {"motion", ship_motion}},
        {{"id", "depressor"}, {"type", "ball_depressor"}, {"diameter", 0.85}, {"weight_in_water", 19620.0}}}},
      {"cables",
       {{{"id", "tow"},
         {"cable_type", "steel"},
         {"from", "ship"},
         {"to", "depressor"},
         {"length", 100.0},
         {"segments", 10}}}},
      {"simulation", {{"duration", 3.0}, {"dt", 0.3}}}};
}

}  // namespace cablenet::testing
