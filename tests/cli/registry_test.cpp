// Every entry point takes the element registry it should use (docs/extending.md): a user's
// own main() adds an element type to a copy of the builtin registry and keeps `run`,
// checkpoints and `--resume`, through the library's commands (not the binary).
#include "core/registry.hpp"

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "core/diagnostics.hpp"
#include "elements/point_body/point_body.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace fs = std::filesystem;
using cablenet::testing::result_files;
using cablenet::testing::TempDir;

namespace {

/// The builtin registry plus "test_ball": the ball depressor's keys and physics under a type
/// name of its own, built by composition (the ball's own factory reads the keys).
cablenet::ElementRegistry registry_with_test_ball() {
  cablenet::ElementRegistry registry = cablenet::builtin_registry();
  const cablenet::NodeFactory ball = *registry.node("ball_depressor");
  registry.add_node("test_ball", "the ball depressor under another name (a test of plug-in registration)",
                    [ball](const std::string& id, cablenet::Params& p,
                           const cablenet::BuildContext& ctx) -> std::unique_ptr<cablenet::NodeElement> {
                      const std::unique_ptr<cablenet::NodeElement> built = ball(id, p, ctx);
                      const auto& body = dynamic_cast<const cablenet::PointBody&>(*built);
                      return std::make_unique<cablenet::PointBody>(id, p.pointer(), "test_ball",
                                                                   body.params(), 1, 1);
                    });
  return registry;
}

/// The two-part tow for 30 s with its depressor of the given type, a checkpoint every 3 s.
std::string tow_with_depressor(const TempDir& dir, const std::string& type) {
  nlohmann::json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  for (auto& n : j["nodes"])
    if (n["id"] == "depressor") n["type"] = type;
  j["simulation"]["duration"] = 30.0;
  j["output"]["checkpoint_interval"] = 3.0;
  j["output"]["checkpoint_wall_interval"] = 0.0;
  return dir.file(type + ".json", j.dump(2));
}

int run(const std::vector<std::string>& args, const cablenet::ElementRegistry& registry,
        cablenet::StopCheck stop = {}) {
  return cablenet::command_run(args, false, registry, std::move(stop));
}

}  // namespace

TEST_CASE("a registry with an added element type runs, checkpoints and resumes through the library",
          "[cli]") {
  TempDir dir;
  const cablenet::ElementRegistry registry = registry_with_test_ball();
  const std::string ball_file = tow_with_depressor(dir, "ball_depressor");
  const std::string test_file = tow_with_depressor(dir, "test_ball");
  const fs::path builtin = dir.path / "builtin", whole = dir.path / "whole", cut = dir.path / "cut";

  // The shipped types only: the new type is unknown, an input error naming it.
  CHECK_THROWS_WITH(run({test_file, "--out", whole.string(), "--quiet"}, cablenet::builtin_registry()),
                    Catch::Contains("test_ball"));

  REQUIRE(run({ball_file, "--out", builtin.string(), "--quiet"}, cablenet::builtin_registry()) == 0);
  REQUIRE(run({test_file, "--out", whole.string(), "--quiet"}, registry) == 0);
  // The same physics under another name: the same bytes in every history.
  const auto reference = result_files(builtin), added = result_files(whole);
  REQUIRE(reference.size() == added.size());
  for (const auto& [name, bytes] : reference) {
    INFO(name);
    REQUIRE(added.count(name) == 1);
    CHECK(added.at(name) == bytes);
  }

  // Stopped by the caller's stop check before its 41st step (t = 12 s): exit 128 + SIGINT,
  // with a checkpoint at the last finished step.
  int polls = 0;
  REQUIRE(run({test_file, "--out", cut.string(), "--quiet"}, registry,
              [&] { return ++polls > 40 ? SIGINT : 0; }) == 128 + SIGINT);
  const auto stopped = nlohmann::json::parse(cablenet::testing::slurp(cut / "summary.json"));
  CHECK(stopped["completed"] == false);
  CHECK(stopped["checkpoint"]["time [s]"].get<double>() == Approx(12.0).epsilon(1e-12));

  // Resuming needs the registry that knows the type: without it, refused (exit 2 in the
  // program) before any file is touched; with it, the uninterrupted run's bytes.
  const auto before = result_files(cut);
  CHECK_THROWS_AS(run({"--resume", cut.string(), "--quiet"}, cablenet::builtin_registry()),
                  cablenet::InputError);
  CHECK(result_files(cut) == before);
  REQUIRE(run({"--resume", cut.string(), "--quiet"}, registry) == 0);
  const auto resumed = result_files(cut);
  REQUIRE(resumed.size() == added.size());
  for (const auto& [name, bytes] : added) {
    INFO(name);
    REQUIRE(resumed.count(name) == 1);
    CHECK(resumed.at(name) == bytes);
  }
}

TEST_CASE("validate takes the registry it is given", "[cli]") {
  TempDir dir;
  const std::string test_file = tow_with_depressor(dir, "test_ball");
  CHECK(cablenet::command_validate({test_file}, registry_with_test_ball()) == 0);
  CHECK(cablenet::command_validate({test_file}, cablenet::builtin_registry()) == 2);
}
