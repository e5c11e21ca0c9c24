// The broken-topology table (issue 5, "Bad input"): each file of tests/reliability/broken/
// holds ONE mistake; cases.json says what `cablenet validate` must print for it (exit code, and
// fragments: the JSON pointer and the reason). The same table drives schema_check.py, which
// checks that topologies/cablenet.schema.json refuses the mistakes a schema can express.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

using cablenet::Json;
using cablenet::testing::read_json_file;
using cablenet::testing::run_cablenet;
using cablenet::testing::source_path;
using cablenet::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const char* kBroken = "tests/reliability/broken/";

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

const Json& table() {
  static const Json rows = read_json_file(std::string(kBroken) + "cases.json");
  return rows;
}

const Json& row(const std::string& file) {
  for (const Json& r : table())
    if (r.at("file") == file) return r;
  FAIL("no row " << file << " in cases.json");
  return table()[0];
}

}  // namespace

TEST_CASE("every broken topology is refused with its file, JSON pointer and reason", "[reliability]") {
  REQUIRE(table().size() >= 34);
  std::set<std::string> files;
  for (const Json& r : table()) {
    const std::string file = r.at("file");
    const std::string path = source_path(kBroken + file);
    const auto result = run_cablenet("validate " + path);
    INFO(file << " (" << r.at("mistake").get<std::string>() << "):\n" << result.output);
    CHECK(files.insert(file).second);  // one row per file
    CHECK(result.exit_code == r.at("exit").get<int>());
    CHECK(r.at("fragments").size() >= 1);
    for (const Json& f : r.at("fragments")) CHECK(contains(result.output, f.get<std::string>()));
    // Every problem is one line "FILE: /pointer: message" (malformed JSON: "FILE: line L, column C: ...").
    const auto lines = lines_of(result.output);
    CHECK(!lines.empty());
    for (const std::string& line : lines) {
      INFO(line);
      REQUIRE(line.rfind(path + ": ", 0) == 0);
      const std::string rest = line.substr(path.size() + 2);
      CHECK((rest.rfind("/", 0) == 0 || rest.rfind("line ", 0) == 0));
    }
  }
  // The table covers every file in the folder, and nothing else is a topology there.
  for (const auto& entry : fs::directory_iterator(source_path(kBroken))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || name == "cases.json" || name == "all_keys_valid.json")
      continue;
    INFO(name);
    CHECK(files.count(name) == 1);
  }
}

TEST_CASE("run and steady on a broken topology compute nothing and write no results folder",
          "[reliability]") {
  // Input errors are found by the loader before the results writer exists: the folder is
  // never created, so no half-written results are left behind.
  // The three reports are compared byte for byte: a memory refusal names the available memory,
  // which /proc/meminfo changes between the processes, so it is fixed for them.
  const char* before = std::getenv("CABLENET_MEMORY_AVAILABLE");
  const std::string saved = before ? before : "";
  setenv("CABLENET_MEMORY_AVAILABLE", "16e9", 1);
  for (const char* file :
       {"segments_zero.json", "ref_unknown_node.json", "json_trailing_comma.json",
        "graph_part_without_ship.json", "finite_1e400.json", "sim_dt_zero.json", "memory_too_large.json"}) {
    INFO(file);
    const std::string path = source_path(std::string(kBroken) + file);
    TempDir dir;
    const fs::path out = dir.path / "results";
    const auto run = run_cablenet("run " + path + " --out " + out.string() + " --quiet");
    const auto steady = run_cablenet("steady " + path + " --out " + out.string() + " --quiet");
    const auto validate = run_cablenet("validate " + path);
    INFO(run.output);
    CHECK(run.exit_code == row(file).at("exit").get<int>());
    CHECK(steady.exit_code == run.exit_code);
    // The same checks, the same report, whichever command loads the file.
    CHECK(run.output == validate.output);
    CHECK(steady.output == validate.output);
    CHECK_FALSE(fs::exists(out));
    CHECK(fs::is_empty(dir.path));
  }
  if (before)
    setenv("CABLENET_MEMORY_AVAILABLE", saved.c_str(), 1);
  else
    unsetenv("CABLENET_MEMORY_AVAILABLE");
}

TEST_CASE("every shipped topology and example and the every-key file pass validate", "[reliability]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(source_path("topologies")))
    if (e.path().extension() == ".json" && e.path().filename() != "cablenet.schema.json")
      files.push_back(e.path());
  for (const auto& e :
       fs::recursive_directory_iterator(source_path("examples")))  // study files are not topologies
    if (e.path().extension() == ".json" && !cablenet::testing::is_study_file(e.path()) &&
        !cablenet::testing::needs_plugins(e.path()))  // tests/validation/towfish_test.cpp, install_check.sh
      files.push_back(e.path());
  REQUIRE(files.size() >= 4);
  // all_keys_valid.json uses every key of the format (schema_check.py proves it covers every
  // property of the schema): the loader reads them all, or finish() would flag one as unknown.
  files.push_back(source_path(std::string(kBroken) + "all_keys_valid.json"));
  for (const auto& f : files) {
    const auto r = run_cablenet("validate " + f.string());
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(contains(r.output, f.string() + ": valid"));
  }
}

namespace {

/// A plug-in node that binds one cable end but declares no equations: the cable's end then
/// lacks the three conditions a body must supply (model.md section 3.5).
class MuteNode final : public cablenet::NodeElement {
 public:
  using NodeElement::NodeElement;
  std::string_view type() const override { return "mute"; }
  void declare(cablenet::BlockRegistry&) override {}
  void evaluate(const cablenet::EvalContext&, cablenet::ResidualSink&) const override {}
};

}  // namespace

TEST_CASE("a model whose equations do not match its unknowns is refused with the count per element",
          "[reliability]") {
  // Every shipped element balances its own ports (3 conditions per cable end), so no JSON file
  // reaches this check; a plug-in that gets it wrong does.
  cablenet::ElementRegistry registry;
  cablenet::register_builtin_elements(registry);
  registry.add_node("mute", "test node without equations",
                    [](const std::string& id, cablenet::Params& p, const cablenet::BuildContext&) {
                      p.finish();
                      return std::make_unique<MuteNode>(id, p.pointer());
                    });
  Json j = read_json_file(std::string(kBroken) + "segments_zero.json");
  j["cables"][0]["segments"] = 10;
  j["nodes"][1] = {{"id", "sink"}, {"type", "mute"}};
  j["cables"][0]["to"] = "sink";
  try {
    cablenet::load_topology_text(j.dump(), "mute.json", CABLENET_SOURCE_DIR, registry);
    FAIL("the unbalanced model was accepted");
  } catch (const cablenet::InputError& e) {
    const std::string what = e.what();
    INFO(what);
    // 11 mesh nodes x 6 unknowns; 10 segments x 6 rows + 3 ship velocity rows.
    CHECK(contains(what, "mute.json: /: the system has 66 unknowns but 63 equations:"));
    CHECK(contains(what, "cable 'tow' 66/60;"));
    CHECK(contains(what, "ship 'ship' 0/3;"));
    CHECK(contains(what, "mute 'sink' 0/0;"));
  }
}
