#pragma once
// The contract between cablenet and a plug-in: a shared library of element types that the
// stock program loads (`cablenet run --plugin lib.so`, the topology's "plugins" key;
// docs/extending.md). A plug-in defines its entry point with CABLENET_PLUGIN:
//
//   void register_towfish(cablenet::ElementRegistry& r) {
//     r.add_node("towfish", "...", towfish_keys(), make_towfish);  // keys: core/key_table.hpp
//   }
//   CABLENET_PLUGIN("towfish", "1.0", register_towfish)
//
// The loader reads PluginInfo's first two fields before anything else, so they never move:
// a plug-in built against another API version, or for another instruction set (the Eigen
// alignment the element classes are laid out with), is refused with both named, never run.
#include "core/registry.hpp"

/// Bumped whenever a change to the element interface (core/element.hpp, core/registry.hpp and
/// what they include) would break a plug-in built before it.
#define CABLENET_PLUGIN_API_VERSION 6

// Eigen lays out fixed-size members by the largest vector it may use: 32 bytes with AVX, 16
// without. A plug-in and the program must agree, or an element's members are misplaced.
#if defined(__AVX__)
#define CABLENET_PLUGIN_ABI "x86-64 AVX (32-byte Eigen alignment)"
#else
#define CABLENET_PLUGIN_ABI "16-byte Eigen alignment"
#endif

namespace cablenet {

struct PluginInfo {
  int api_version;      ///< CABLENET_PLUGIN_API_VERSION the plug-in was compiled against
  const char* abi;      ///< CABLENET_PLUGIN_ABI it was compiled with
  const char* name;     ///< names the plug-in in messages and in summary.json
  const char* version;  ///< the plug-in's own version
  /// Adds the plug-in's element types (ElementRegistry::add_node / add_cable). It may throw:
  /// the program then stops with the message (exit 2).
  void (*register_elements)(ElementRegistry& registry);
};

}  // namespace cablenet

/// The name of the one entry point the loader looks up (extern "C", so not mangled).
#define CABLENET_PLUGIN_ENTRY "cablenet_plugin_info"

/// Defines a plug-in's entry point; NAME and VERSION are string literals, REGISTER a function
/// void(cablenet::ElementRegistry&).
#define CABLENET_PLUGIN(NAME, VERSION, REGISTER)                                                           \
  extern "C" __attribute__((visibility("default"))) const ::cablenet::PluginInfo* cablenet_plugin_info() { \
    static const ::cablenet::PluginInfo info{CABLENET_PLUGIN_API_VERSION, CABLENET_PLUGIN_ABI, NAME,       \
                                             VERSION, REGISTER};                                           \
    return &info;                                                                                          \
  }
