// A plug-in that works (tests/cli/plugin_test.cpp): it adds "plugin_depressor", the ball
// depressor under its own type name, so a topology runs with it through the stock program.
#include "core/plugin_api.hpp"

namespace {

void register_elements(cablenet::ElementRegistry& registry) {
  const cablenet::ElementRegistry& builtin = cablenet::builtin_registry();
  registry.add_node("plugin_depressor", "the ball depressor, registered by a test plug-in",
                    builtin.keys("ball_depressor"), *builtin.node("ball_depressor"));
}

}  // namespace

CABLENET_PLUGIN("test_good", "1.0", register_elements)
