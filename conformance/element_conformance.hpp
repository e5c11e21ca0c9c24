#pragma once
// The conformance kit (docs/extending.md, "Checking your element"): the checks every built-in
// element passes, for an element type of your own -- a plug-in's or your program's. Installed
// as the CMake target cablenet::conformance; independent of any test framework (assert that
// the result is ok() in yours).
#include <cstdint>
#include <string>
#include <vector>

#include "core/registry.hpp"

namespace cablenet {

struct ConformanceOptions {
  int random_states = 6;             ///< states around the steady one the Jacobian is checked at
  double perturbation = 0.02;        ///< their spread, as a fraction of each unknown's natural scale
  std::uint64_t seed = 1;            ///< of those states: a failure is repeatable
  double jacobian_tolerance = 1e-4;  ///< largest |J_ad - J_fd| / (|J_fd| + floor) (solver/jacobian_check.hpp)
  double dt = 0.3;                   ///< [s] of the steps of the transient checks
};

struct ConformanceCheck {
  std::string name;  ///< what was checked
  bool passed = false;
  std::string detail;  ///< the worst entry, the message, what differed
};

struct ConformanceReport {
  std::string type;  ///< the element type checked
  std::vector<ConformanceCheck> checks;
  bool ok() const;
  /// One line per check: "PASS name: detail" / "FAIL name: detail".
  std::string text() const;
};

/// Checks the node elements of type `type` in the topology `topology_file` (loaded with
/// `registry`, which must know the type: add your plug-in with load_plugin, core/plugins.hpp):
///  - the topology loads and its steady state solves from the defaults (the element's steady
///    guess and steady force);
///  - its Jacobian matches central finite differences at the steady state (steady and transient
///    equations) and at `random_states` perturbed states, every entry inside a declared coupling;
///  - a step restored from a checkpoint repeats the original bit for bit, and save_state /
///    load_state round-trip its state exactly;
///  - its keys are declared (a key table, core/key_table.hpp) and the object uses no other;
///  - an unknown key in its JSON object is refused with the key's JSON pointer, a misspelt one
///    with a did-you-mean of the right key (its parser reads keys through Params and finishes).
/// Never throws for a failing element: every problem is a failed check in the report.
ConformanceReport check_node_type(const ElementRegistry& registry, const std::string& topology_file,
                                  const std::string& type, const ConformanceOptions& options = {});

}  // namespace cablenet
