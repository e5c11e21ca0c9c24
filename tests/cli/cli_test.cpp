// The command line as a user meets it: help, validation messages, exit codes, results.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

using cablenet::testing::run_cablenet;
using cablenet::testing::source_path;
using cablenet::testing::TempDir;

namespace {

nlohmann::json single_tow() { return cablenet::testing::read_json_file("examples/single_tow.json"); }

}  // namespace

TEST_CASE("help names every command and each command has its own help", "[cli]") {
  const auto top = run_cablenet("--help");
  CHECK(top.exit_code == 0);
  for (const char* c : {"run", "steady", "validate", "bench"}) CHECK(top.output.find(c) != std::string::npos);
  for (const char* c : {"run", "steady", "validate"}) {
    const auto h = run_cablenet(std::string(c) + " --help");
    CHECK(h.exit_code == 0);
    CHECK(h.output.find("usage: cablenet " + std::string(c)) != std::string::npos);
  }
  CHECK(run_cablenet("frobnicate").exit_code == 1);
  const auto bad_option = run_cablenet("bench --steps x");
  CHECK(bad_option.exit_code == 1);
  CHECK(bad_option.output.find("--steps expects a number, got 'x'") != std::string::npos);
  CHECK(run_cablenet("run").exit_code == 1);
}

TEST_CASE("every shipped topology and example validates", "[cli]") {
  const std::vector<std::string> files = cablenet::testing::shipped_topology_files();
  // Non-vacuous: the glob finds the shipped head sea and its following-sea variant.
  CHECK(std::count(files.begin(), files.end(), "topologies/two_part_tow.json") == 1);
  CHECK(std::count(files.begin(), files.end(), "examples/paper/following_sea.json") == 1);
  std::string args;
  for (const std::string& f : files) {
    args += ' ';
    args += source_path(f);
  }
  const auto r = run_cablenet("validate" + args);
  INFO(r.output);
  CHECK(r.exit_code == 0);
}

TEST_CASE("malformed JSON names the file, line and column", "[cli]") {
  TempDir dir;
  const std::string f = dir.file("broken.json", "{\n  \"name\": \"x\",\n  \"nodes\": [1, 2,,]\n}\n");
  const auto r = run_cablenet("validate " + f);
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("broken.json") != std::string::npos);
  CHECK(r.output.find("line 3") != std::string::npos);
}

TEST_CASE("a bad file gets one clear message per problem with its JSON pointer", "[cli]") {
  TempDir dir;
  auto j = single_tow();
  j["cables"][0]["segments"] = 0;
  j["cables"][0]["to"] = "depresor";
  j["nodes"][1]["diameter"] = -1.0;
  j["simulation"]["dtt"] = 0.3;
  const std::string f = dir.file("bad.json", j.dump(2));
  const auto r = run_cablenet("run " + f + " --out " + (dir.path / "out").string());
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("bad.json: /cables/0/segments") != std::string::npos);
  CHECK(r.output.find("/cables/0/to: no node with id \"depresor\" (did you mean \"depressor\"?)") !=
        std::string::npos);
  CHECK(r.output.find("/nodes/1/diameter") != std::string::npos);
  CHECK(r.output.find("/simulation/dtt: unknown key \"dtt\" (did you mean \"dt\"?)") != std::string::npos);
  // Nothing was computed: no results folder.
  CHECK_FALSE(std::filesystem::exists(dir.path / "out"));
}

TEST_CASE("a run writes a complete results folder with named columns", "[cli]") {
  TempDir dir;
  const std::string out = (dir.path / "res").string();
  const auto r = run_cablenet("run " + source_path("examples/single_tow.json") +
                              " --duration 6 --dt 0.3 --quiet --out " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.empty());  // --quiet
  std::ifstream s(out + "/summary.json");
  const auto summary = nlohmann::json::parse(s);
  CHECK(summary["completed"] == true);
  CHECK(summary["solver"]["steps"] == 20);
  CHECK(summary["settings"]["dt [s]"] == 0.3);
  CHECK(summary["input"]["hash_fnv1a64"].get<std::string>().size() == 16);
  CHECK(summary["nodes"].contains("depressor"));
  std::ifstream depressor(out + "/nodes/depressor.csv");
  std::string header;
  std::getline(depressor, header);
  CHECK(header.rfind("t [s],x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s]", 0) == 0);
  int rows = 0;
  for (std::string line; std::getline(depressor, line);) ++rows;
  CHECK(rows == 21);  // steady state + 20 steps
  for (const char* f : {"/cables/primary.csv", "/shapes.csv", "/solver.csv"})
    CHECK(std::filesystem::exists(out + f));
}
