#pragma once
// The one entry point the fuzz target (tests/fuzz/loader_fuzz.cpp) and the fuzz regression
// test (tests/reliability/fuzz_regressions_test.cpp) drive: topology JSON text through exactly
// what `cablenet validate` does (apps/commands.cpp: load_topology_text = parse with line and
// column, build_model with every check including the count of equations against unknowns,
// read the run settings; then the DofMap the command prints the unknown count from).
//
// InputError is the expected outcome for bad input and is returned as kInvalid. Anything else
// propagates: a different exception, a crash or a sanitizer report is a bug. A model the loader
// accepts must also be well-formed; check_accepted_model() throws std::logic_error when it is
// not (a number that should have been refused slipped through as Inf or NaN, a port unbound).
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "solver/dof_map.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet::fuzz {

enum class Outcome { kValid, kInvalid };

struct ValidateResult {
  Outcome outcome = Outcome::kInvalid;
  std::string message;  ///< the InputError text (kInvalid) or the validate summary (kValid)
};

/// Folder relative paths in a topology (time-series CSV files) resolve against: tests/fuzz/seeds,
/// which holds series.csv for the seeds that use a time series.
inline std::string fuzz_base_dir() { return std::string(CABLENET_SOURCE_DIR) + "/tests/fuzz/seeds"; }

namespace detail {

inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::logic_error("invariant violated: " + what);
}

inline bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace detail

/// Invariants of every model the loader accepts (a violation is a loader bug).
inline void check_accepted_model(const Topology& t) {
  using detail::finite3;
  using detail::require;
  require(t.model != nullptr, "no model");
  const Model& m = *t.model;
  const DofMap dofs(m.blocks);
  require(dofs.unknowns() == dofs.equations(), "unknowns != equations");
  require(dofs.unknowns() > 0, "no unknowns");
  const int n_unknown_blocks = static_cast<int>(m.blocks.unknowns().size());
  for (const auto& u : m.blocks.unknowns())
    for (double s : u.scales) require(std::isfinite(s) && s > 0.0, "unknown scale " + std::to_string(s));
  for (const auto& e : m.blocks.equations()) {
    for (double s : e.scales) require(std::isfinite(s) && s > 0.0, "equation scale " + std::to_string(s));
    for (UnknownBlock r : e.reads)
      require(r.id >= 0 && r.id < n_unknown_blocks, "equation reads a bad block");
  }
  require(m.links.size() == m.cables.size(), "links and cables differ in number");
  for (const auto& l : m.links) require(l.start_port >= 0 && l.end_port >= 0, "unbound cable end");
  for (const auto& c : m.cables) {
    double sum = 0.0;
    require(!c->segment_lengths().empty(), "cable without segments");
    for (double ds : c->segment_lengths()) {
      require(std::isfinite(ds) && ds > 0.0, "segment length " + std::to_string(ds));
      sum += ds;
    }
    require(std::isfinite(c->length()) && std::abs(sum - c->length()) <= 1e-6 * c->length(),
            "segment lengths do not sum to the length");
  }
  for (const auto& n : m.nodes) {
    require(finite3(n->position()), "node position");
    require(finite3(n->steady_velocity()), "steady velocity");
    require(finite3(n->steady_external_force(n->steady_velocity())), "steady external force");
    if (n->prescribed()) require(finite3(n->prescribed_position(0.0)), "prescribed position");
    for (int i = 0; i < static_cast<int>(n->ports().size()); ++i)
      require(finite3(n->port_position(i)), "port position");
  }
  const RunSettings& s = t.settings;
  require(std::isfinite(s.duration) && s.duration > 0.0, "duration");
  require(std::isfinite(s.dt) && s.dt > 0.0 && s.dt <= s.duration, "dt");
  require(s.solver.alpha >= 0.5 && s.solver.alpha <= 1.0, "alpha");
}

/// `cablenet validate` on text already in memory (`label` names it in messages).
inline ValidateResult validate_text(const std::string& text, const std::string& label = "fuzz.json") {
  ValidateResult r;
  try {
    Topology t = load_topology_text(text, label, fuzz_base_dir(), builtin_registry());
    check_accepted_model(t);
    r.outcome = Outcome::kValid;
    r.message = label + ": valid (" + std::to_string(t.model->nodes.size()) + " nodes, " +
                std::to_string(t.model->cables.size()) + " cables, " +
                std::to_string(DofMap(t.model->blocks).unknowns()) + " unknowns)";
  } catch (const InputError& e) {
    r.outcome = Outcome::kInvalid;
    r.message = e.what();
    // Bad input is reported as "FILE: /pointer: message" (or "FILE: line L, column C: ...").
    // One line per problem, "FILE: /pointer: message" or "FILE: line L, column C: ...", printable
    // (what() is a C string: a NUL inside it cuts the report short, leaving "FILE: /pointer").
    std::size_t begin = 0;
    while (begin <= r.message.size()) {
      std::size_t end = r.message.find('\n', begin);
      if (end == std::string::npos) end = r.message.size();
      const std::string line = r.message.substr(begin, end - begin);
      detail::require(
          line.rfind(label + ": ", 0) == 0 && line.find(": ", label.size() + 2) != std::string::npos,
          "an input error line is not \"FILE: WHERE: message\": " + line);
      for (char c : line)
        detail::require(static_cast<unsigned char>(c) >= 0x20, "control character in: " + line);
      begin = end + 1;
    }
  }
  return r;
}

}  // namespace cablenet::fuzz
