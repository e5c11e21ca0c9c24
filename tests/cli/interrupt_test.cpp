// An interrupted run keeps complete, valid results: the signal arrives once the first CSV
// rows are on disk (not after a fixed sleep), and the summary says the run did not complete.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

using cablenet::testing::count_lines;

namespace {

/// Starts the shipped two-part tow for 100000 s into `out` and returns its pid once its vehicle
/// history has rows beyond the header and the steady state (not after a fixed sleep).
pid_t start_long_run(const std::string& out) {
  const std::string topology = cablenet::testing::source_path("topologies/two_part_tow.json");
  const pid_t pid = fork();
  if (pid == 0) {
    execl(CABLENET_BINARY, CABLENET_BINARY, "run", topology.c_str(), "--duration", "100000", "--quiet",
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string vehicle_csv = out + "/nodes/vehicle.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (pid > 0 && count_lines(vehicle_csv) < 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return pid;
}

}  // namespace

TEST_CASE("SIGINT stops a run cleanly with complete outputs and completed = false", "[cli]") {
  cablenet::testing::TempDir dir;
  const std::string out = (dir.path / "res").string();
  const pid_t pid = start_long_run(out);
  REQUIRE(pid > 0);
  const std::string vehicle_csv = out + "/nodes/vehicle.csv";
  REQUIRE(count_lines(vehicle_csv) >= 10);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGINT);

  std::ifstream s(out + "/summary.json");
  const auto summary = nlohmann::json::parse(s);
  CHECK(summary["completed"] == false);
  const double reached = summary["time_reached"].get<double>();
  CHECK(reached > 0.0);
  CHECK(reached < 100000.0);
  // Every history line is complete and they all end at the time reached.
  std::ifstream v(vehicle_csv);
  std::string header, line, last;
  std::getline(v, header);
  const auto columns = std::count(header.begin(), header.end(), ',');
  while (std::getline(v, line)) {
    CHECK(std::count(line.begin(), line.end(), ',') == columns);
    last = line;
  }
  CHECK(std::stod(last.substr(0, last.find(','))) == Approx(reached));
  CHECK_FALSE(std::filesystem::exists(out + "/summary.json.tmp"));
}

TEST_CASE("SIGHUP and SIGQUIT stop a run like SIGTERM: checkpoint, summary, exit 128 + N", "[cli]") {
  for (const int sig : {SIGHUP, SIGQUIT}) {
    INFO("signal " << sig);
    cablenet::testing::TempDir dir;
    const std::string out = (dir.path / "res").string();
    const pid_t pid = start_long_run(out);
    REQUIRE(pid > 0);
    REQUIRE(count_lines(out + "/nodes/vehicle.csv") >= 10);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));  // not killed by the signal
    CHECK(WEXITSTATUS(status) == 128 + sig);
    std::ifstream s(out + "/summary.json");
    const auto summary = nlohmann::json::parse(s);
    CHECK(summary["completed"] == false);
    CHECK(summary["stop_reason"] == "interrupted by signal " + std::to_string(sig));
    // The signal's own checkpoint, at the last finished step: resumable with nothing recomputed.
    CHECK(summary["checkpoint"]["time [s]"] == summary["time_reached"]);
  }
}
