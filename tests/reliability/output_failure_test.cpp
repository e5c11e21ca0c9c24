// Output failures (docs/reliability.md, "Output failures"): a write that fails (a full disk
// injected behind the results writer's file interface, a file-size limit, a rename that is
// refused) stops the run at once with exit 4 and a message naming the file and the cause; the
// folder is cut back to the checkpoint on disk, holds no .tmp file and a summary that says
// "completed": false, and `--resume` then finishes the run to the bytes of one that never failed.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace fs = std::filesystem;
using cablenet::testing::check_results_folder;
using cablenet::testing::has_tmp_file;
using cablenet::testing::result_files;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;
using cablenet::testing::TempDir;

namespace {

/// The two-part tow with a checkpoint every 10 s of simulated time (each one written).
std::string checkpointed_tow(const TempDir& dir) {
  return cablenet::testing::checkpointed_two_part_tow(dir, 10.0);
}

using Files = std::map<std::string, std::string>;

/// What an output failure with a checkpoint on disk leaves in `out` (docs/reliability.md, "Output
/// failures"): no .tmp, a summary saying "completed": false and `cause`, at the checkpoint's
/// time, and every file a whole-row prefix of the uninterrupted run's (`reference`), shorter
/// when `cut_short`; then `--resume` gives the uninterrupted bytes. Returns the checkpoint time.
double check_cut_back_and_resumed(const fs::path& out, const Files& reference, const std::string& cause,
                                  bool cut_short) {
  CHECK_FALSE(has_tmp_file(out));
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  CHECK(s["completed"] == false);
  CHECK(s["results_incomplete"] == false);
  CHECK(s["stop_reason"].get<std::string>().find(cause) != std::string::npos);
  const double checkpoint = s["checkpoint"]["time [s]"].get<double>();
  CHECK(checkpoint == s["time_reached"].get<double>());
  CHECK(check_results_folder(out).empty());
  for (const auto& [name, bytes] : result_files(out)) {
    INFO(name);
    REQUIRE(reference.count(name) == 1);
    if (cut_short) CHECK(bytes.size() < reference.at(name).size());
    CHECK(reference.at(name).compare(0, bytes.size(), bytes) == 0);
  }
  const auto resumed = run_cablenet("run --resume " + out.string() + " --quiet");
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  CHECK(result_files(out) == reference);
  CHECK(nlohmann::json::parse(slurp(out / "summary.json"))["completed"] == true);
  return checkpoint;
}

}  // namespace

TEST_CASE("a full disk stops the run at once with exit 4; the folder resumes to the uninterrupted bytes",
          "[reliability]") {
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const fs::path whole = dir.path / "whole", cut = dir.path / "cut";
  const auto ref = run_cablenet("run " + topo + " --out " + whole.string() + " --duration 60 --quiet");
  INFO(ref.output);
  REQUIRE(ref.exit_code == 0);
  const auto reference = result_files(whole);
  const std::size_t vehicle_bytes = reference.at("nodes/vehicle.csv").size();

  // The disk fills when nodes/vehicle.csv reaches half its final length (about t = 30 s).
  const std::string fault =
      "CABLENET_FAULT_WRITE=nodes/vehicle.csv:ENOSPC:" + std::to_string(vehicle_bytes / 2);
  const auto r = cablenet::testing::measured_cablenet(
      {"run", topo, "--out", cut.string(), "--duration", "60", "--quiet"}, {fault});
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cablenet: output failed: cannot write " + (cut / "nodes" / "vehicle.csv").string() +
                      ": disk full") != std::string::npos);
  CHECK(r.output.find("--resume") != std::string::npos);
  // Cut back to the checkpoint: every file is a prefix of the uninterrupted run's, rows whole;
  // the last checkpoint before the disk filled is the first step at or after 20 s (20.1 s with
  // dt = 0.3 s; vehicle.csv's half is at about 30 s).
  CHECK(check_cut_back_and_resumed(cut, reference, "disk full", true) == Approx(20.1).margin(1e-9));
}

TEST_CASE("a failure before the first checkpoint leaves a summary that marks the results incomplete",
          "[reliability]") {
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const fs::path out = dir.path / "res";
  // shapes.csv fails within its first snapshot (t = 0), before the t = 0 checkpoint.
  const auto r = cablenet::testing::measured_cablenet({"run", topo, "--out", out.string(), "--quiet"},
                                                      {"CABLENET_FAULT_WRITE=shapes.csv:EIO:500"});
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cannot write " + (out / "shapes.csv").string() + ": input/output error") !=
        std::string::npos);
  CHECK(r.output.find("incomplete") != std::string::npos);
  CHECK_FALSE(has_tmp_file(out));
  CHECK_FALSE(fs::exists(out / "checkpoint.bin"));
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  CHECK(s["completed"] == false);
  CHECK(s["results_incomplete"] == true);
  CHECK(s["stop_reason"].get<std::string>().find("shapes.csv") != std::string::npos);
  CHECK(fs::file_size(out / "shapes.csv") == 500);
}

TEST_CASE("a refused rename of summary.json never leaves an earlier run's summary beside new results",
          "[reliability]") {
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const fs::path out = dir.path / "res";
  const auto first = run_cablenet("run " + topo + " --out " + out.string() + " --duration 30 --quiet");
  REQUIRE(first.exit_code == 0);
  const auto reference = result_files(out);
  // The second run (of the same case) cannot replace summary.json at its end.
  const auto r = cablenet::testing::measured_cablenet(
      {"run", topo, "--out", out.string(), "--duration", "30", "--quiet"},
      {"CABLENET_FAULT_WRITE=summary.json:EACCES:rename"});
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cannot replace " + (out / "summary.json").string() + ": permission denied") !=
        std::string::npos);
  CHECK(r.output.find("summary.json could not be written either") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "summary.json"));  // the first run's is gone, not kept as if current
  CHECK_FALSE(has_tmp_file(out));
  // Cut back to its last checkpoint (t = 30 s, the end): resuming completes it unchanged.
  const auto resumed = run_cablenet("run --resume " + out.string() + " --quiet");
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  CHECK(result_files(out) == reference);
}

TEST_CASE("an earlier summary.json that cannot be removed refuses the run and leaves the earlier run whole",
          "[reliability]") {
  // What an immutable summary (chattr +i: EPERM) or a read-only folder does at run start, injected
  // behind remove_output (io/output_file.hpp): the run said "The results in DIR are incomplete (no
  // checkpoint to go back to); summary.json could not be written either" although it had changed
  // nothing.
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const fs::path out = dir.path / "res";
  REQUIRE(run_cablenet("run " + topo + " --out " + out.string() + " --duration 3 --quiet").exit_code == 0);
  const auto earlier = result_files(out);
  const std::string earlier_summary = slurp(out / "summary.json"),
                    earlier_checkpoint = slurp(out / "checkpoint.bin");
  const auto r =
      cablenet::testing::measured_cablenet({"run", topo, "--out", out.string(), "--duration", "6", "--quiet"},
                                           {"CABLENET_FAULT_WRITE=summary.json:EPERM:remove"});
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cablenet: output failed: cannot remove the earlier run's " +
                      (out / "summary.json").string() + ": permission denied") != std::string::npos);
  CHECK(r.output.find("Nothing in " + out.string() +
                      " was written or removed. The earlier run's results there stay as they were.") !=
        std::string::npos);
  CHECK(r.output.find("incomplete") == std::string::npos);
  CHECK(r.output.find("could not be written") == std::string::npos);
  // Byte for byte as the earlier run left them.
  CHECK(result_files(out) == earlier);
  CHECK(slurp(out / "summary.json") == earlier_summary);
  CHECK(slurp(out / "checkpoint.bin") == earlier_checkpoint);
}

TEST_CASE("a failed close stops the run with exit 4, cut back to the last checkpoint, resumable",
          "[reliability]") {
  // close(2) is where a late write-back (NFS, a quota) reports a failed write: "completed": true
  // is never written over it. Injected behind OutputFile::close at the run's end.
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const fs::path whole = dir.path / "whole", out = dir.path / "res";
  REQUIRE(run_cablenet("run " + topo + " --out " + whole.string() + " --duration 30 --quiet").exit_code == 0);
  const auto reference = result_files(whole);
  const auto r = cablenet::testing::measured_cablenet(
      {"run", topo, "--out", out.string(), "--duration", "30", "--quiet"},
      {"CABLENET_FAULT_WRITE=nodes/vehicle.csv:EIO:close"});
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cablenet: output failed: cannot close " + (out / "nodes" / "vehicle.csv").string() +
                      ": input/output error") != std::string::npos);
  CHECK(r.output.find("--resume") != std::string::npos);
  // The close came at the end: cut back to the last checkpoint (t = 30 s, the final shape after
  // it), resumable to the uninterrupted bytes.
  CHECK(check_cut_back_and_resumed(out, reference, "cannot close", false) == Approx(30.0).margin(1e-9));
}

TEST_CASE("a file-size limit (ulimit -f, SIGXFSZ ignored) stops the shipped run with exit 4",
          "[reliability]") {
  TempDir dir;
  const fs::path out = dir.path / "res";
  const rlim_t limit = 100 * 1024;
  const std::string topology = cablenet::testing::source_path("topologies/two_part_tow.json");
  const auto r =
      cablenet::testing::measured_cablenet({"run", topology, "--out", out.string(), "--quiet"}, {}, limit);
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cablenet: output failed: cannot write " + out.string()) != std::string::npos);
  CHECK(r.output.find("file too large") != std::string::npos);
  CHECK_FALSE(has_tmp_file(out));
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) CHECK(e.file_size() < limit);
  // Cut back to the t = 0 checkpoint (the only one: the run is faster than the default 10 s
  // of wall time between checkpoints), every row complete, and the summary says so.
  CHECK(check_results_folder(out).empty());
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  CHECK(s["completed"] == false);
  CHECK(s["checkpoint"]["time [s]"].get<double>() == 0.0);
  CHECK(s["stop_reason"].get<std::string>().find("file too large") != std::string::npos);
}

TEST_CASE("a symbolic link placed in a results folder is refused, never written through", "[reliability]") {
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const fs::path out = dir.path / "res";
  fs::create_directories(out);
  const std::string precious = dir.file("precious.txt", "keep me\n");
  fs::create_symlink(precious, out / "solver.csv");
  const auto r = cablenet::testing::measured_cablenet(
      {"run", topo, "--out", out.string(), "--duration", "3", "--quiet"});
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cannot write " + (out / "solver.csv").string() + ": it is a symbolic link") !=
        std::string::npos);
  CHECK(slurp(precious) == "keep me\n");
  CHECK(nlohmann::json::parse(slurp(out / "summary.json"))["results_incomplete"] == true);
}

TEST_CASE("a real full disk (a 128 KiB tmpfs) stops the run at once, cut back to a checkpoint, resumable",
          "[reliability]") {
  // Issue 16 item 2: on a small tmpfs the whole run was computed, then it exited 1 leaving a
  // 0-byte summary.json.tmp and CSVs cut mid-row. The tmpfs is mounted in a mount namespace of
  // its own (unshare -m: root only), so it goes away with that shell; the folder is copied out
  // before it does. The depressor tow writes 350 kB in 300 s, a checkpoint every 10 s.
  TempDir dir;
  nlohmann::json j = cablenet::testing::depressor_tow(
      "tmpfs_tow", {{"type", "constant_velocity"}, {"velocity", {2.0, 0.0, 0.0}}}, 2.0e7);
  j["simulation"] = {{"duration", 300.0}, {"dt", 0.3}};
  j["output"] = {{"checkpoint_interval", 10.0}, {"checkpoint_wall_interval", 0.0}};
  const std::string topo = dir.file("tow.json", j.dump(2));
  const fs::path mnt = dir.path / "mnt", copy = dir.path / "copy", log = dir.path / "log";
  fs::create_directories(mnt);
  const std::string script = "mount -t tmpfs -o size=128k tmpfs " + mnt.string() + " || exit 99; " +
                             CABLENET_BINARY + " run " + topo + " --out " + mnt.string() + "/res --quiet >" +
                             log.string() + " 2>&1; rc=$?; cp -a " + mnt.string() + "/res " + copy.string() +
                             " && exit $rc";
  const auto r = cablenet::testing::run_shell("unshare -m sh -c '" + script + "'");
  if (r.exit_code == 99 || r.output.find("unshare") != std::string::npos) {
    WARN("no tmpfs can be mounted here (it needs root and mount namespaces): " << r.output);
    return;
  }
  const std::string output = slurp(log);
  INFO(output);
  CHECK(r.exit_code == 4);
  CHECK(output.find("cablenet: output failed: cannot write " + mnt.string() + "/res/") != std::string::npos);
  CHECK(output.find(": disk full (No space left on device)") != std::string::npos);
  CHECK_FALSE(has_tmp_file(copy));
  CHECK(check_results_folder(copy).empty());  // every row whole, the summary parses
  const nlohmann::json s = nlohmann::json::parse(slurp(copy / "summary.json"));
  CHECK(s["completed"] == false);
  CHECK(s["results_incomplete"] == false);
  CHECK(s["stop_reason"].get<std::string>().find("disk full") != std::string::npos);
  // Stopped when the disk filled, not at the end: 128 KiB of 350 kB.
  CHECK(s["time_reached"].get<double>() > 0.0);
  CHECK(s["time_reached"].get<double>() < 200.0);
  // Where there is room, --resume finishes it to the bytes of a run that never failed.
  const fs::path whole = dir.path / "whole";
  REQUIRE(run_cablenet("run " + topo + " --out " + whole.string() + " --quiet").exit_code == 0);
  const auto resumed = run_cablenet("run --resume " + copy.string() + " --quiet");
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  CHECK(result_files(copy) == result_files(whole));
}

TEST_CASE("a results folder that cannot be created is an output failure in words, not a raw error",
          "[reliability]") {
  TempDir dir;
  const std::string topo = checkpointed_tow(dir);
  const std::string file = dir.file("a_file", "not a folder\n");
  const auto r = run_cablenet("run " + topo + " --out " + file + "/res --quiet");
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK(r.output.find("cablenet: output failed: cannot create the folder " + file + "/res: ") !=
        std::string::npos);
  CHECK(r.output.find("filesystem error") == std::string::npos);
  CHECK(slurp(file) == "not a folder\n");
}
