// `cablenet schema`: the topology format's JSON Schema, or its key tables in Markdown, generated
// from the key declarations of the loader and of every element type, the plug-ins' included
// (topologies/loader/topology_schema.hpp).
#include <cstdio>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "core/plugins.hpp"
#include "topologies/loader/topology_schema.hpp"

namespace cablenet {

namespace {

const char* kSchemaHelp =
    "usage: cablenet schema [--plugin LIB.so ...] [--markdown]\n"
    "\n"
    "Prints the JSON Schema (draft 2020-12) of the topology format to standard output: every key of\n"
    "the loader and of every element type, with kind, unit, default and range, as the types declare\n"
    "them. topologies/cablenet.schema.json is this output for the built-in types.\n"
    "\n"
    "  --plugin LIB.so   add a plug-in's element types (repeatable)\n"
    "  --markdown        print the key tables of docs/topology-format.md instead\n";

}  // namespace

int command_schema(const std::vector<std::string>& args, const ElementRegistry& registry) {
  std::vector<std::string> plugins;
  bool markdown = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kSchemaHelp, stdout);
      return 0;
    }
    if (a == "--plugin") {
      plugins.push_back(option_value(args, i));
      continue;
    }
    if (a == "--markdown") {
      markdown = true;
      continue;
    }
    throw UsageError(a.empty() || a[0] != '-' ? "takes no file (it describes the format itself)"
                                              : "unknown option " + a);
  }
  const ElementRegistry types = with_plugins(registry, plugins, "--plugin");
  const std::string text = markdown ? topology_key_tables(types) : topology_schema(types).dump(2) + "\n";
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    std::perror("cablenet schema: standard output");
    return 4;
  }
  return 0;
}

}  // namespace cablenet
