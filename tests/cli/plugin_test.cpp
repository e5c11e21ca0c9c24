// Plug-ins (core/plugins.hpp, docs/extending.md): a shared library of element types loaded by
// the stock program with --plugin or the topology's "plugins" key, recorded with its hash and
// reloaded by --resume, and by `cablenet study --plugin` into every case; every way a plug-in
// can be wrong ends in exit 2 with a message naming it, never a crash. The libraries are
// tests/plugins/*.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/diagnostics.hpp"
#include "core/plugin_api.hpp"
#include "core/plugins.hpp"
#include "io/checkpoint.hpp"
#include "io/fnv1a64.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/results_folder.hpp"
#include "tests/support/study_csv.hpp"

namespace fs = std::filesystem;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;
using cablenet::testing::TempDir;

namespace {

std::string plugin(const std::string& name) {
  return std::string(CABLENET_TEST_PLUGIN_DIR) + "/" + name + ".so";
}

/// The depressor tow with its depressor of type `depressor_type`, checkpoints every second.
nlohmann::json tow(const std::string& depressor_type) {
  nlohmann::json j = cablenet::testing::depressor_tow(
      "plugin_tow", {{"type", "constant_velocity"}, {"velocity", {-2.0, 0.0, 0.0}}}, 2.0e7);
  j["nodes"][1]["type"] = depressor_type;
  j["output"] = {{"checkpoint_interval", 1.0}, {"checkpoint_wall_interval", 0.0}, {"shape_interval", 1.0}};
  return j;
}

}  // namespace

TEST_CASE("a plug-in's element type runs through the stock program and is recorded", "[cli]") {
  TempDir dir;
  const std::string with_plugin = dir.file("plugin.json", tow("plugin_depressor").dump(2));
  const std::string builtin = dir.file("builtin.json", tow("ball_depressor").dump(2));
  const fs::path a = dir.path / "a", b = dir.path / "b";

  const auto unknown = run_cablenet("validate " + with_plugin);
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.output.find("/nodes/1/type: unknown node type \"plugin_depressor\"") != std::string::npos);
  CHECK(unknown.output.find("--plugin") != std::string::npos);  // the hint

  const auto run = run_cablenet("run " + with_plugin + " --plugin " + plugin("good") + " --out " +
                                a.string() + " --quiet");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  REQUIRE(run_cablenet("run " + builtin + " --out " + b.string() + " --quiet").exit_code == 0);
  // The plug-in's type is the ball depressor under another name: the same numbers, to the bit.
  for (const char* f : {"nodes/depressor.csv", "cables/tow.csv", "shapes.csv"}) {
    INFO(f);
    CHECK(slurp(a / f) == slurp(b / f));
  }
  const auto summary = nlohmann::json::parse(slurp(a / "summary.json"));
  const auto& recorded = summary["input"]["plugins"];
  REQUIRE(recorded.size() == 1);
  CHECK(recorded[0]["file"] == fs::canonical(plugin("good")).string());
  CHECK(recorded[0]["hash_fnv1a64"] == cablenet::fnv1a64_hex(slurp(plugin("good"))));
  CHECK(recorded[0]["name"] == "test_good");
  CHECK(recorded[0]["types"] == nlohmann::json::array({"plugin_depressor"}));
  CHECK(nlohmann::json::parse(slurp(b / "summary.json"))["input"]["plugins"].empty());

  SECTION("--resume reloads the plug-in from the checkpoint, and refuses it rebuilt") {
    const std::string csv = slurp(a / "nodes/depressor.csv");
    const auto resumed = run_cablenet("run --resume " + a.string() + " --quiet");
    INFO(resumed.output);
    CHECK(resumed.exit_code == 0);
    CHECK(slurp(a / "nodes/depressor.csv") == csv);
    CHECK(run_cablenet("run --resume " + a.string() + " --plugin " + plugin("good")).exit_code == 1);
  }
}

TEST_CASE("cablenet study --plugin builds every case with the plug-in's types", "[cli]") {
  TempDir dir;
  auto study = [&](const std::string& depressor_type) {
    const nlohmann::json j = {
        {"base", dir.file(depressor_type + ".json", tow(depressor_type).dump(2))},
        {"parameters", {{{"path", "/cables/tow/length"}, {"values", {100.0, 120.0}}}}},
        {"quantities", {{{"name", "depth"}, {"pointer", "/nodes/depressor/depth [m]/mean"}}}}};
    return dir.file(depressor_type + "_study.json", j.dump(2));
  };
  const std::string with_plugin = study("plugin_depressor"), builtin = study("ball_depressor");
  const fs::path a = dir.path / "a", b = dir.path / "b";
  const std::string options = " --jobs 2 --quiet --no-figures --out ";

  // Without the plug-in every case fails on the unknown type (a case's value, not the study file, is wrong).
  const fs::path without = dir.path / "without";
  CHECK(run_cablenet("study " + with_plugin + options + without.string()).exit_code == 3);
  const auto failed = cablenet::testing::csv_rows(without / "results.csv");
  CHECK(cablenet::testing::column(failed, "status") == std::vector<std::string>{"failed", "failed"});
  CHECK(cablenet::testing::column(failed, "error")[0].find("unknown node type \"plugin_depressor\"") !=
        std::string::npos);
  const auto missing = run_cablenet("study " + with_plugin + " --plugin " +
                                    (dir.path / "absent.so").string() + options + a.string());
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("--plugin: plug-in " + (dir.path / "absent.so").string() + ": no such file") ==
        0);
  CHECK_FALSE(fs::exists(a));  // refused before the study's folder was made

  const auto run =
      run_cablenet("study " + with_plugin + " --plugin " + plugin("good") + options + a.string());
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  REQUIRE(run_cablenet("study " + builtin + options + b.string()).exit_code == 0);
  const auto rows = cablenet::testing::csv_rows(a / "results.csv");
  CHECK(cablenet::testing::column(rows, "status") == std::vector<std::string>{"ok", "ok"});
  // The plug-in's type is the ball depressor under another name: the same depths, to the bit.
  CHECK(cablenet::testing::column(rows, "depth") ==
        cablenet::testing::column(cablenet::testing::csv_rows(b / "results.csv"), "depth"));
  for (const std::string& key : cablenet::testing::column(rows, "key")) {
    const auto summary = nlohmann::json::parse(slurp(a / "cases" / key / "summary.json"));
    CHECK(summary["input"]["plugins"].size() == 1);
    CHECK(summary["input"]["plugins"][0]["file"] == fs::canonical(plugin("good")).string());
    CHECK(summary["command"].get<std::string>().find("--plugin " + plugin("good")) != std::string::npos);
  }
  CHECK(run_cablenet("study --help").output.find("--plugin LIB.so") != std::string::npos);

  // A case's key holds the library's content: a re-run reads the cases back, but once the
  // library is rebuilt (here: a byte appended, still loadable) every case runs again.
  const fs::path copy = dir.path / "copy.so", c = dir.path / "c";
  fs::copy_file(plugin("good"), copy);
  const std::string with_copy = "study " + with_plugin + " --plugin " + copy.string() + options + c.string();
  REQUIRE(run_cablenet(with_copy).exit_code == 0);
  REQUIRE(run_cablenet(with_copy).exit_code == 0);
  CHECK(cablenet::testing::column(cablenet::testing::csv_rows(c / "results.csv"), "worker") ==
        std::vector<std::string>{"cached", "cached"});
  std::ofstream(copy, std::ios::app) << '\0';
  REQUIRE(run_cablenet(with_copy).exit_code == 0);
  for (const std::string& w :
       cablenet::testing::column(cablenet::testing::csv_rows(c / "results.csv"), "worker"))
    CHECK(w != "cached");
}

TEST_CASE("the topology's plugins key loads libraries relative to the file, once each", "[cli]") {
  TempDir dir;
  fs::copy_file(plugin("good"), dir.path / "good.so");
  nlohmann::json j = tow("plugin_depressor");
  j["plugins"] = {"good.so"};
  const std::string file = dir.file("t.json", j.dump(2));
  const auto v = run_cablenet("validate " + file);
  INFO(v.output);
  CHECK(v.exit_code == 0);
  // Named twice (on the command line and in the file): loaded once, no duplicate type.
  CHECK(run_cablenet("validate " + file + " --plugin " + (dir.path / "good.so").string()).exit_code == 0);
  // A rebuilt plug-in stops a resume before it is loaded.
  const fs::path out = dir.path / "res";
  REQUIRE(run_cablenet("run " + file + " --out " + out.string() + " --quiet").exit_code == 0);
  std::ofstream(dir.path / "good.so", std::ios::app) << "rebuilt";
  const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("the plug-in changed since the run") != std::string::npos);

  j["plugins"] = {"missing.so", 3};
  const auto bad = run_cablenet("validate " + dir.file("bad.json", j.dump()));
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("/plugins/0: plug-in " + (dir.path / "missing.so").string() + ": no such file") !=
        std::string::npos);
}

TEST_CASE("a plug-in that cannot be used is refused with exit 2, naming it and why", "[cli]") {
  TempDir dir;
  const std::string file = dir.file("t.json", tow("ball_depressor").dump(2));
  const std::string not_a_library = dir.file("notes.so", "not a library\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir.path / "absent.so").string(), "no such file"},
      {not_a_library, "cannot be loaded as a shared library"},
      {plugin("no_entry"), "not a cablenet plug-in: it has no entry point cablenet_plugin_info"},
      {plugin("api_mismatch"), "built for cablenet plug-in API version " +
                                   std::to_string(CABLENET_PLUGIN_API_VERSION + 98) + "; this cablenet"},
      {plugin("abi_mismatch"), "built for some other instruction set"},
      {plugin("duplicate_type"),
       "registers the element type \"ball_depressor\", which is already registered"},
      {plugin("throws"),
       "(test_throws): failed while registering its element types: the towfish's fin table is missing"},
  };
  for (const auto& [lib, fragment] : cases) {
    for (const std::string& command :
         {"validate " + file, "run " + file + " --out " + (dir.path / "r").string()}) {
      const auto r = run_cablenet(command + " --plugin " + lib);
      INFO(command + " --plugin " + lib + "\n" + r.output);
      CHECK(r.exit_code == 2);
      CHECK(r.output.find("--plugin: plug-in " + lib) == 0);
      CHECK(r.output.find(fragment) != std::string::npos);
    }
  }
  CHECK_FALSE(fs::exists(dir.path / "r"));  // refused before any results folder was made
}

TEST_CASE("a plug-in that fails leaves the registry as it was", "[cli]") {
  cablenet::ElementRegistry registry = cablenet::builtin_registry();
  const std::size_t types = registry.node_types().size();
  CHECK_THROWS_AS(cablenet::load_plugin(plugin("duplicate_type"), registry, "test"), cablenet::InputError);
  CHECK(registry.node_types().size() == types);
  CHECK_FALSE(registry.has("plugin_sinker"));  // it registered this before failing
  CHECK(registry.plugins().empty());
  const cablenet::PluginRecord& good = cablenet::load_plugin(plugin("good"), registry, "test");
  CHECK(good.types == std::vector<std::string>{"plugin_depressor"});
  CHECK(&cablenet::load_plugin(plugin("good"), registry, "test") == &good);  // not loaded twice
  CHECK(registry.plugins().size() == 1);
}

TEST_CASE("the conformance kit checks a plug-in's type from the command line", "[cli]") {
  TempDir dir;
  const std::string file = dir.file("t.json", tow("plugin_depressor").dump(2));
  const auto r = run_cablenet("conformance " + file + " --type plugin_depressor --plugin " + plugin("good"));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("FAIL") == std::string::npos);
  CHECK(r.output.find("PASS Jacobian against finite differences at 6 perturbed states") != std::string::npos);
  const auto absent = run_cablenet("conformance " + file + " --type towfish --plugin " + plugin("good"));
  CHECK(absent.exit_code == 5);
  CHECK(absent.output.find("FAIL the topology loads: it has no node of type \"towfish\"") !=
        std::string::npos);
  CHECK(run_cablenet("conformance " + file + " --type plugin_depressor").exit_code ==
        5);  // unknown type: load fails
}

TEST_CASE("cablenet schema describes a plug-in's types from their key declarations", "[cli]") {
  const auto plain = run_cablenet("schema");
  REQUIRE(plain.exit_code == 0);
  const auto with = run_cablenet("schema --plugin " + plugin("good"));
  INFO(with.output);
  REQUIRE(with.exit_code == 0);
  const nlohmann::json schema = nlohmann::json::parse(with.output),
                       builtin = nlohmann::json::parse(plain.output);
  // The plug-in's type is in the node enum and has the ball depressor's keys, as it declares them.
  const auto& types = schema["$defs"]["node"]["properties"]["type"]["enum"];
  CHECK(std::find(types.begin(), types.end(), "plugin_depressor") != types.end());
  const auto& own = schema["$defs"]["node_plugin_depressor"];
  REQUIRE(own.is_object());
  CHECK(own["properties"]["diameter"] == builtin["$defs"]["node_ball_depressor"]["properties"]["diameter"]);
  CHECK(own["required"] == builtin["$defs"]["node_ball_depressor"]["required"]);
  CHECK(own["additionalProperties"] == false);
  CHECK(builtin["$defs"].count("node_plugin_depressor") == 0);
  // And in the Markdown tables.
  const auto tables = run_cablenet("schema --markdown --plugin " + plugin("good"));
  CHECK(tables.exit_code == 0);
  CHECK(tables.output.find("### `nodes[i]` with `\"type\": \"plugin_depressor\"`") != std::string::npos);
  // A file argument is a usage error (the schema describes the format, not a file).
  CHECK(run_cablenet("schema topology.json").exit_code == 1);
}
