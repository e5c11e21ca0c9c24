#pragma once
// Test fixtures: build models from JSON text and run them, through the same loader
// and solver the command line uses.
#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "solver/simulation.hpp"
#include "solver/steady_start.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet::testing {

/// Path of a file in the source tree.
inline std::string source_path(const std::string& relative) {
  return std::string(CABLENET_SOURCE_DIR) + "/" + relative;
}

/// A study file (docs/studies.md) rather than a topology: an object with "base" and "parameters".
inline bool is_study_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  const Json j = Json::parse(in, nullptr, false);
  return j.is_object() && j.contains("base") && j.contains("parameters");
}

/// A topology that names plug-ins ("plugins": examples/custom_body/towfish_tow.json): its types
/// exist only once the example is built outside the tree, so "every shipped file" leaves it to
/// tests/validation/towfish_test.cpp and scripts/install_check.sh.
inline bool needs_plugins(const std::filesystem::path& file) {
  std::ifstream in(file);
  const Json j = Json::parse(in, nullptr, false);
  return j.is_object() && j.contains("plugins");
}

/// Every shipped topology, relative to the source tree and sorted: topologies/*.json (the
/// schema excepted) and examples/**/*.json (study files and files that need plug-ins excepted). Tests that
/// mean "every shipped file" use this, so a file added to either folder is covered without editing them.
inline std::vector<std::string> shipped_topology_files() {
  namespace fs = std::filesystem;
  const fs::path root(CABLENET_SOURCE_DIR);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(root / "topologies"))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename() != "cablenet.schema.json")
      files.push_back(fs::relative(e.path(), root).generic_string());
  for (const auto& e : fs::recursive_directory_iterator(root / "examples"))
    if (e.is_regular_file() && e.path().extension() == ".json" && !is_study_file(e.path()) &&
        !needs_plugins(e.path()))
      files.push_back(fs::relative(e.path(), root).generic_string());
  std::sort(files.begin(), files.end());
  return files;
}

inline Json read_json_file(const std::string& relative) {
  std::ifstream in(source_path(relative));
  std::stringstream buf;
  buf << in.rdbuf();
  return Json::parse(buf.str());
}

/// A ship at 3 m/s (towards -x) towing 300 m of steel cable (the paper's primary, docs/model.md
/// section 11) to a 2 t ball depressor, in still water; simulation settings left to the caller.
inline Json steel_ball_tow(int segments) {
  return {{"cable_types",
           {{"steel",
             {{"mass_per_length", 2.7},
              {"diameter", 0.02},
              {"tangential_drag", 0.02},
              {"normal_drag", 2.0},
              {"axial_stiffness", 2.0e7}}}}},
          {"nodes",
           {{{"id", "ship"},
             {"type", "ship"},
             {"motion", {{"type", "constant_velocity"}, {"velocity", {-3.0, 0.0, 0.0}}}}},
            {{"id", "ball"}, {"type", "ball_depressor"}, {"diameter", 0.85}, {"weight_in_water", 19620.0}}}},
          {"cables",
           {{{"id", "tow"},
             {"cable_type", "steel"},
             {"from", "ship"},
             {"to", "ball"},
             {"length", 300.0},
             {"segments", segments}}}}};
}

/// Builds a topology from JSON (label names it in messages).
inline Topology build(const Json& j, const std::string& label = "test.json") {
  return load_topology_text(j.dump(), label, CABLENET_SOURCE_DIR, builtin_registry());
}

/// A topology and a simulation over it, steady state solved.
struct Run {
  Topology topology;
  std::unique_ptr<Simulation> sim;
  explicit Run(const Json& j, const std::string& label = "test.json") : topology(build(j, label)) {
    sim = std::make_unique<Simulation>(*topology.model, topology.settings.solver);
    sim->solve_steady();
  }
  NodeElement& node(const std::string& id) { return *topology.model->find_node(id); }
  CableBase& cable(const std::string& id) { return *topology.model->find_cable(id); }
  /// Tension at a cable end [N].
  double tension(const std::string& cable_id, CableEnd end) {
    return sim->view().cur(cable(cable_id).port(end).node)[kTension];
  }
  /// Mesh-node positions of a cable, reconstructed from its start node.
  std::vector<Eigen::Vector3d> shape(const std::string& cable_id) {
    const CableLink* link = nullptr;
    for (const auto& l : topology.model->links)
      if (l.cable->id() == cable_id) link = &l;
    std::vector<Eigen::Vector3d> p;
    std::vector<double> t;
    link->cable->shape(sim->view(), link->start->port_position(link->start_port), p, t);
    return p;
  }
  /// Largest distance between a cable's far end, rebuilt from the node at its start along the
  /// cable (M5), and the node it is attached to, placed by that node's own motion (M19):
  /// zero for forest cables by construction, for loop-closing ones by M9 (steady) and M37.
  double largest_end_gap() {
    double worst = 0.0;
    for (const auto& link : topology.model->links)
      worst = std::max(
          worst,
          (reconstructed_end(link, sim->view(), true) - link.end->port_position(link.end_port)).norm());
    return worst;
  }
};

}  // namespace cablenet::testing
