// Checkpoints and `cablenet run --resume DIR` (docs/outputs.md): a run interrupted by a
// signal and resumed writes the same bytes as a run that was never interrupted, and a
// checkpoint that is missing, damaged, or whose topology changed is refused (exit 2)
// without touching the results.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "io/checkpoint.hpp"
#include "solver/simulation_checkpoint.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace fs = std::filesystem;
using cablenet::testing::count_lines;
using cablenet::testing::result_files;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;
using cablenet::testing::TempDir;

namespace {

/// The two-part tow with a checkpoint every `checkpoint_interval` s and shapes every 5 s.
std::string two_part_tow_file(const TempDir& dir, double checkpoint_interval) {
  return cablenet::testing::checkpointed_two_part_tow(dir, checkpoint_interval, 5.0);
}

/// summary.json without what legitimately differs between two runs of the same case:
/// the command line and folder, wall-clock figures, and the record of the resume itself.
nlohmann::json comparable_summary(const fs::path& dir) {
  nlohmann::json s = nlohmann::json::parse(slurp(dir / "summary.json"));
  s.erase("command");
  s.erase("run_id");  // two runs of one case (a resume keeps its own: run_identity_test.cpp)
  s.erase("resumed_from [s]");
  s["settings"]["output"].erase("directory");
  s["solver"].erase("wall_time [s]");
  s["solver"].erase("simulated_per_wall_second");
  return s;
}

/// Starts `cablenet run FILE --out OUT --duration 240 --quiet` and sends SIGINT once the
/// vehicle history has `rows` lines (not after a fixed sleep). 240 s take 800 steps, which
/// leaves the signal ample time to land before the end.
int run_and_interrupt(const std::string& file, const std::string& out, int rows) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    execl(CABLENET_BINARY, CABLENET_BINARY, "run", file.c_str(), "--out", out.c_str(), "--duration", "240",
          "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path csv = fs::path(out) / "nodes" / "vehicle.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(csv) < rows && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("a run interrupted by SIGINT and resumed writes the bytes of an uninterrupted run",
          "[reliability]") {
  TempDir dir;
  // Scheduled checkpoints at 0, 100 and 200 s: the interrupt at about 18 s writes its own.
  const std::string topo = two_part_tow_file(dir, 100.0);
  const fs::path whole = dir.path / "whole", cut = dir.path / "cut";
  const auto ref = run_cablenet("run " + topo + " --out " + whole.string() + " --duration 240 --quiet");
  INFO(ref.output);
  REQUIRE(ref.exit_code == 0);

  // Interrupted after about 18 s of simulated time (60 rows, 0.3 s steps).
  REQUIRE(run_and_interrupt(topo, cut.string(), 60) == 128 + SIGINT);
  const auto stopped = nlohmann::json::parse(slurp(cut / "summary.json"));
  CHECK(stopped["completed"] == false);
  const double reached = stopped["time_reached"].get<double>();
  const double checkpoint = stopped["checkpoint"]["time [s]"].get<double>();
  CHECK(reached < 240.0);
  // The signal wrote a checkpoint at the last finished step: nothing is recomputed.
  CHECK(checkpoint == reached);
  CHECK(checkpoint > 10.0);

  const auto resumed = run_cablenet("run --resume " + cut.string() + " --quiet");
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);

  const auto a = result_files(whole), b = result_files(cut);
  REQUIRE(a.size() == b.size());
  // nodes/4, cables/3, shapes.csv, solver.csv, checkpoint-tracks.bin (the summary's samples)
  CHECK(a.size() == 4 + 3 + 3);
  for (const auto& [name, bytes] : a) {
    INFO(name);
    REQUIRE(b.count(name) == 1);
    CHECK(b.at(name).size() == bytes.size());
    CHECK(b.at(name) == bytes);
  }
  const nlohmann::json sa = comparable_summary(whole), sb = comparable_summary(cut);
  CHECK(sb["completed"] == true);
  CHECK(sb["time_reached"].get<double>() == Approx(240.0));
  CHECK(sa.dump(1) == sb.dump(1));
  // The resumed summary names where it continued from and keeps the original command.
  const auto full = nlohmann::json::parse(slurp(cut / "summary.json"));
  REQUIRE(full.contains("resumed_from [s]"));
  CHECK(full["resumed_from [s]"][0].get<double>() == checkpoint);
  CHECK(full["command"].get<std::string>().rfind("cablenet run ", 0) == 0);
  CHECK(full["command"].get<std::string>().find("--out " + cut.string()) != std::string::npos);
}

TEST_CASE("a missing, damaged or outdated checkpoint is refused with exit 2 and nothing changes",
          "[reliability]") {
  TempDir dir;
  const std::string topo = two_part_tow_file(dir, 1.0);
  const fs::path out = dir.path / "res";
  const auto run = run_cablenet("run " + topo + " --out " + out.string() + " --duration 3 --quiet");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  const fs::path ck = out / cablenet::kCheckpointFile;
  REQUIRE(fs::exists(ck));
  const std::string good = slurp(ck);
  const auto files = result_files(out);
  const std::string summary = slurp(out / "summary.json");
  auto resume_fails_with = [&](const std::string& fragment) {
    const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(fragment) != std::string::npos);
    CHECK(result_files(out) == files);  // refused before any file was cut
    CHECK(slurp(out / "summary.json") == summary);
  };

  SECTION("missing") {
    fs::remove(ck);
    resume_fails_with("checkpoint.bin: missing");
    const auto nowhere = run_cablenet("run --resume " + (dir.path / "nowhere").string());
    CHECK(nowhere.exit_code == 2);
    CHECK(nowhere.output.find("no such results folder") != std::string::npos);
  }
  SECTION("truncated") {
    std::ofstream(ck, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() / 2);
    resume_fails_with("truncated");
  }
  SECTION("one flipped bit") {
    std::string bad = good;
    bad[bad.size() / 2] ^= 0x10;
    std::ofstream(ck, std::ios::binary | std::ios::trunc) << bad;
    resume_fails_with("corrupt");
  }
  SECTION("not a checkpoint") {
    std::ofstream(ck, std::ios::binary | std::ios::trunc) << "{\"completed\": false}\n";
    resume_fails_with("not a cablenet checkpoint");
  }
  SECTION("the topology file changed") {
    std::ofstream(topo, std::ios::app) << "\n";
    resume_fails_with("changed since the run");
  }
  SECTION("a results file is shorter than at the checkpoint") {
    fs::resize_file(out / "solver.csv", 10);
    const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("shorter than") != std::string::npos);
    CHECK(fs::file_size(out / "nodes" / "vehicle.csv") == files.at("nodes/vehicle.csv").size());
  }
  SECTION("the summary's samples in checkpoint-tracks.bin are damaged") {
    const fs::path tracks = out / "checkpoint-tracks.bin";
    std::string bad = files.at("checkpoint-tracks.bin");
    REQUIRE(bad.size() > 100);
    bad[bad.size() / 3] ^= 0x01;
    std::ofstream(tracks, std::ios::binary | std::ios::trunc) << bad;
    const auto damaged = result_files(out);
    const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("checkpoint-tracks.bin: does not hold") != std::string::npos);
    CHECK(result_files(out) == damaged);  // refused before any file was cut
  }
  SECTION("a sealed checkpoint whose schedule cannot follow its time (each once hung the resume)") {
    // Sealed afresh, so the checksum passes and the consistency checks must refuse them.
    auto reseal = [&](auto&& damage, const std::string& fragment) {
      cablenet::RunCheckpoint cp = cablenet::decode_checkpoint(good, ck.string());
      damage(cp);
      cablenet::write_checkpoint(ck, cp);
      resume_fails_with(fragment);
    };
    const std::string off_grid = "is not one of this run's step times";
    reseal([](auto& cp) { cp.outer_step = -(1L << 62); }, off_grid);
    reseal([](auto& cp) { cp.outer_step += 1; }, off_grid);
    reseal([](auto& cp) { cp.sim.time = std::nan(""); }, off_grid);
    reseal([](auto& cp) { cp.sim.time += 100.0; }, off_grid);
    reseal([](auto& cp) { cp.next_checkpoint = -1e300; }, "next checkpoint time");
    reseal([](auto& cp) { cp.next_checkpoint += 5.0; }, "next checkpoint time");
    reseal([](auto& cp) { cp.results.next_shape = -1e300; }, "shape schedule");
    reseal([](auto& cp) { cp.results.next_shape += 50.0; }, "shape schedule");
  }
  SECTION("options that would change the run") {
    CHECK(run_cablenet("run --resume " + out.string() + " --dt 0.1").exit_code == 1);
    CHECK(run_cablenet("run " + topo + " --resume " + out.string()).exit_code == 1);
  }
  SECTION("a sound checkpoint of a completed run redoes its tail to the same bytes") {
    const auto r = run_cablenet("run --resume " + out.string() + " --quiet");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(result_files(out) == files);
  }
}

TEST_CASE("a restored simulation repeats the original bit for bit, element states included",
          "[reliability]") {
  // In process, through the file format: step, checkpoint, step on. A second simulation of
  // the same topology that, like a resumed process, never solved anything, restored from
  // the decoded bytes, must reproduce every value exactly: its first step reuses the
  // factorisation the original kept (rebuilt from the checkpoint's matrices), and the
  // original goes on as if no checkpoint had been taken. Both time schemes (the three-stage
  // one combines the elements' states from stage to stage, docs/model.md M47).
  for (const char* scheme : {"box", "sdirk3"}) {
    INFO("scheme " << scheme);
    nlohmann::json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
    j["simulation"]["scheme"] = scheme;
    cablenet::testing::Run a(j);
    struct Fresh {
      cablenet::Topology topology;
      std::unique_ptr<cablenet::Simulation> sim;
      cablenet::NodeElement& node(const std::string& id) { return *topology.model->find_node(id); }
    } b{cablenet::testing::build(j), nullptr};
    b.sim = std::make_unique<cablenet::Simulation>(*b.topology.model, b.topology.settings.solver);
    const double dt = a.topology.settings.dt;
    for (int k = 0; k < 5; ++k) a.sim->step(dt);
    cablenet::RunCheckpoint rc;
    rc.sim = a.sim->save_checkpoint();
    const cablenet::RunCheckpoint back =
        cablenet::decode_checkpoint(cablenet::encode_checkpoint(rc), "in memory");
    b.sim->restore_checkpoint(back.sim);
    CHECK(b.sim->time() == a.sim->time());
    CHECK(b.sim->stats().steps == a.sim->stats().steps);
    for (int k = 0; k < 8; ++k) {
      a.sim->step(dt);
      b.sim->step(dt);
    }
    REQUIRE(a.sim->state().size() == b.sim->state().size());
    CHECK(std::memcmp(a.sim->state().data(), b.sim->state().data(), sizeof(double) * a.sim->state().size()) ==
          0);
    for (const char* id : {"junction", "depressor", "vehicle"}) {
      INFO(id);
      CHECK(a.node(id).position() == b.node(id).position());
    }
    CHECK(a.node("vehicle").port_position(0) == b.node("vehicle").port_position(0));
    CHECK(a.sim->stats().newton_iterations == b.sim->stats().newton_iterations);
    CHECK(a.sim->klu_full_factorisations() == b.sim->klu_full_factorisations());
    CHECK(a.sim->klu_refactorisations() == b.sim->klu_refactorisations());
    // Taking the checkpoint did not perturb the original: a run without one takes the same steps.
    cablenet::testing::Run d(j);
    for (int k = 0; k < 13; ++k) d.sim->step(dt);
    CHECK(std::memcmp(a.sim->state().data(), d.sim->state().data(), sizeof(double) * a.sim->state().size()) ==
          0);
    CHECK(a.sim->klu_full_factorisations() == d.sim->klu_full_factorisations());

    // A checkpoint of another model is refused, naming the mismatch.
    nlohmann::json other = j;
    other["cables"][0]["segments"] = 31;
    cablenet::testing::Run c(other);
    CHECK_THROWS_WITH(c.sim->restore_checkpoint(back.sim), Catch::Contains("unknowns"));
  }
}

TEST_CASE("scheduled checkpoints wait for checkpoint_wall_interval of wall time; t = 0 always",
          "[reliability]") {
  TempDir dir;
  nlohmann::json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  j["output"]["checkpoint_interval"] = 3.0;
  auto last_checkpoint = [&](double wall_interval, const std::string& name) {
    j["output"]["checkpoint_wall_interval"] = wall_interval;
    const std::string topo = dir.file(name + ".json", j.dump(2));
    const fs::path out = dir.path / name;
    const auto r = run_cablenet("run " + topo + " --out " + out.string() + " --duration 30 --quiet");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
    return s["checkpoint"]["time [s]"].get<double>();
  };
  // Every scheduled checkpoint: the last is at 30 s. With an hour's floor, 30 s of this run
  // (a few hundredths of a second of wall time) keep only the one at t = 0.
  CHECK(last_checkpoint(0.0, "every") == Approx(30.0));
  CHECK(last_checkpoint(3600.0, "floor") == 0.0);
  CHECK(fs::file_size(dir.path / "floor" / "checkpoint-tracks.bin") > 0);  // the samples up to t = 0

  // Checkpoints off: neither file, not even one an earlier run left in the folder.
  j["output"]["checkpoint_interval"] = 0.0;
  const std::string topo = dir.file("off.json", j.dump(2));
  const auto r =
      run_cablenet("run " + topo + " --out " + (dir.path / "floor").string() + " --duration 3 --quiet");
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(fs::exists(dir.path / "floor" / cablenet::kCheckpointFile));
  CHECK_FALSE(fs::exists(dir.path / "floor" / "checkpoint-tracks.bin"));
}

TEST_CASE("with output.vtk a run interrupted and resumed leaves the VTK files of an uninterrupted one",
          "[reliability]") {
  TempDir dir;
  nlohmann::json j = nlohmann::json::parse(slurp(two_part_tow_file(dir, 100.0)));
  j["output"]["vtk"] = true;
  const std::string topo = dir.file("tow_vtk.json", j.dump(2));
  const fs::path whole = dir.path / "whole", cut = dir.path / "cut";
  REQUIRE(run_cablenet("run " + topo + " --out " + whole.string() + " --duration 240 --quiet").exit_code ==
          0);
  REQUIRE(run_and_interrupt(topo, cut.string(), 60) == 128 + SIGINT);
  // The stopped run's last snapshot is the shape where it stopped (about 18 s), which the
  // uninterrupted run does not have: the resume must replace it.
  std::vector<std::string> snapshots;
  for (const auto& e : fs::directory_iterator(cut / "vtk")) snapshots.push_back(e.path().filename().string());
  std::sort(snapshots.begin(), snapshots.end());  // bodies_000000 ... bodies_N, cables_000000 ... cables_N
  REQUIRE(snapshots.size() >= 2);
  const std::string last_bodies = "vtk/" + snapshots[snapshots.size() / 2 - 1];
  const auto reference = result_files(whole);
  REQUIRE(reference.count(last_bodies) == 1);
  CHECK(slurp(cut / last_bodies) != reference.at(last_bodies));

  const auto resumed = run_cablenet("run --resume " + cut.string() + " --quiet");
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  const auto b = result_files(cut);
  CHECK(b.size() == reference.size());
  for (const auto& [name, bytes] : reference) {
    INFO(name);
    REQUIRE(b.count(name) == 1);
    CHECK(b.at(name) == bytes);
  }
}
