// The towfish's conformance test (README.md): loads the plug-in and runs cablenet's conformance
// kit on the towfish in its tow -- the Jacobian against finite differences at the steady state
// and around it, declared couplings, checkpoint round trip, JSON errors with pointers.
//   towfish_conformance PLUGIN.so TOPOLOGY.json
// The plug-in given here is the one checked: the topology's own "plugins" key (which names the
// build folder its README suggests) is dropped from a copy written to the current folder.
#include <cstdio>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>

#include "conformance/element_conformance.hpp"
#include "core/plugins.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: towfish_conformance PLUGIN.so TOPOLOGY.json\n");
    return 1;
  }
  try {
    std::ifstream in(argv[2]);
    nlohmann::json topology = nlohmann::json::parse(in);
    topology.erase("plugins");
    const char* copy = "towfish_conformance_topology.json";
    std::ofstream(copy) << topology.dump(1);
    cablenet::ElementRegistry registry = cablenet::builtin_registry();
    cablenet::load_plugin(argv[1], registry, "towfish_conformance");
    const cablenet::ConformanceReport report = cablenet::check_node_type(registry, copy, "towfish");
    std::fputs(report.text().c_str(), stdout);
    return report.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "towfish_conformance: %s\n", e.what());
    return 1;
  }
}
