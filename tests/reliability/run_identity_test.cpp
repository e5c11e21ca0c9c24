// A checkpoint names its run (docs/outputs.md, "Run identity"): a random run id kept across
// --resume, the hashes of the data files the topology read, the hash of every results file up
// to its length. `--resume` refuses (exit 2, nothing touched) a checkpoint of another run, a
// time series changed since the run started and a CSV changed in place before the checkpoint.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "io/checkpoint.hpp"
#include "io/fnv1a64.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace fs = std::filesystem;
using cablenet::testing::result_files;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;
using cablenet::testing::TempDir;

namespace {

/// A ship towing a ball depressor at 2 m/s given as a velocity time series (ship.csv beside
/// the topology), a checkpoint every simulated second.
std::string series_tow(const TempDir& dir) {
  dir.file("ship.csv", "t [s],vx [m/s],vy [m/s],vz [m/s]\n0,2,0,0\n100,2,0,0\n");
  nlohmann::json j = cablenet::testing::depressor_tow(
      "series_tow", {{"type", "time_series"}, {"quantity", "velocity"}, {"file", "ship.csv"}}, 2.0e7);
  j["simulation"]["dt"] = 0.2;
  j["output"] = {{"shape_interval", 1.0}, {"checkpoint_interval", 1.0}, {"checkpoint_wall_interval", 0.0}};
  return dir.file("tow.json", j.dump(2));
}

std::string run_id_of(const fs::path& out) {
  return nlohmann::json::parse(slurp(out / "summary.json"))["run_id"].get<std::string>();
}

/// `run --resume OUT` fails with exit 2, its message holding every fragment, and no file changed.
void resume_refused(const fs::path& out, const std::vector<std::string>& fragments) {
  const auto before = result_files(out);
  const std::string summary = slurp(out / "summary.json");
  const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  for (const std::string& f : fragments) CHECK(r.output.find(f) != std::string::npos);
  CHECK(result_files(out) == before);
  CHECK(slurp(out / "summary.json") == summary);
}

}  // namespace

TEST_CASE("each run has its own run id, in summary.json and the checkpoint, kept by --resume",
          "[reliability]") {
  TempDir dir;
  const std::string topo = series_tow(dir);
  const fs::path a = dir.path / "a", b = dir.path / "b";
  REQUIRE(run_cablenet("run " + topo + " --out " + a.string() + " --quiet").exit_code == 0);
  REQUIRE(run_cablenet("run " + topo + " --out " + b.string() + " --quiet").exit_code == 0);
  const std::string id = run_id_of(a);
  CHECK(std::regex_match(id, std::regex("[0-9a-f]{16}")));
  CHECK(run_id_of(b) != id);  // the same topology, another run
  const cablenet::RunCheckpoint cp = cablenet::read_checkpoint(a / cablenet::kCheckpointFile);
  CHECK(cp.results.run.run_id == id);
  CHECK(cp.results.run.plugins.empty());  // reserved for plug-ins
  // The series file, by content: the summary and the checkpoint name the same hash.
  REQUIRE(cp.results.run.data_files.size() == 1);
  CHECK(fs::path(cp.results.run.data_files[0].path).filename() == "ship.csv");
  CHECK(cp.results.run.data_files[0].hash == cablenet::fnv1a64_hex(slurp(dir.path / "ship.csv")));
  const auto summary = nlohmann::json::parse(slurp(a / "summary.json"));
  CHECK(summary["input"]["data_files"][0]["hash_fnv1a64"] == cp.results.run.data_files[0].hash);
  // Each results file's hash up to its length at the checkpoint.
  for (const auto& f : cp.results.files) {
    INFO(f.path);
    CHECK(f.hash == cablenet::fnv1a64(slurp(a / f.path).substr(0, f.bytes)));
  }
  // A resume continues the same run.
  const auto r = run_cablenet("run --resume " + a.string() + " --quiet");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(run_id_of(a) == id);
}

TEST_CASE("--resume refuses a checkpoint of another run, a changed time series, a CSV changed in place",
          "[reliability]") {
  TempDir dir;
  const std::string topo = series_tow(dir);
  const fs::path out = dir.path / "res";
  REQUIRE(run_cablenet("run " + topo + " --out " + out.string() + " --quiet").exit_code == 0);
  const std::string own = run_id_of(out);

  SECTION("a checkpoint copied from another run's folder of the same topology") {
    const fs::path other = dir.path / "other";
    REQUIRE(run_cablenet("run " + topo + " --out " + other.string() + " --quiet").exit_code == 0);
    fs::copy_file(other / cablenet::kCheckpointFile, out / cablenet::kCheckpointFile,
                  fs::copy_options::overwrite_existing);
    resume_refused(out, {"checkpoint.bin: it belongs to run " + run_id_of(other), "to run " + own,
                         "a checkpoint of another run"});
  }
  SECTION("a checkpoint copied from a run of another topology (the issue's 3000/1000-node mix)") {
    const fs::path other = dir.path / "other";
    const std::string shipped = cablenet::testing::source_path("topologies/two_part_tow.json");
    REQUIRE(run_cablenet("run " + shipped + " --out " + other.string() + " --duration 1 --quiet").exit_code ==
            0);
    fs::copy_file(other / cablenet::kCheckpointFile, out / cablenet::kCheckpointFile,
                  fs::copy_options::overwrite_existing);
    resume_refused(out, {"it belongs to run " + run_id_of(other), "to run " + own});
  }
  SECTION("the time series changed since the run started") {
    std::ofstream(dir.path / "ship.csv", std::ios::trunc)
        << "t [s],vx [m/s],vy [m/s],vz [m/s]\n0,2,0,0\n100,3,0,0\n";  // same length, other data
    resume_refused(
        out, {"ship.csv: changed since the run in " + out.string() + " started", "Start a new run instead"});
  }
  SECTION("one byte of a CSV before the checkpoint's offset, same length") {
    const fs::path csv = out / "nodes" / "depressor.csv";
    std::string bytes = slurp(csv);
    const std::size_t at = bytes.find('\n') + 3;  // inside the first data row
    bytes[at] = bytes[at] == '1' ? '2' : '1';
    std::ofstream(csv, std::ios::binary | std::ios::trunc) << bytes;
    resume_refused(out, {"depressor.csv: its first", "bytes are not those the checkpoint recorded"});
  }
  SECTION("a killed run leaves no summary: the CSV hashes still tell another model's checkpoint") {
    const fs::path other = dir.path / "other";
    nlohmann::json j = nlohmann::json::parse(slurp(topo));
    j["nodes"][1]["weight_in_water"] = 15000.0;  // the same files, other rows
    const std::string topo2 = dir.file("tow2.json", j.dump(2));
    // Shorter, so that every file is longer than the checkpoint says: only the hashes differ.
    REQUIRE(run_cablenet("run " + topo2 + " --out " + other.string() + " --duration 1 --quiet").exit_code ==
            0);
    fs::copy_file(other / cablenet::kCheckpointFile, out / cablenet::kCheckpointFile,
                  fs::copy_options::overwrite_existing);
    fs::remove(out / "summary.json");
    const auto before = result_files(out);
    const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("bytes are not those the checkpoint recorded") != std::string::npos);
    CHECK(r.output.find("belongs to another run (run " + run_id_of(other) + ")") != std::string::npos);
    CHECK(result_files(out) == before);
  }
}
