// One process per results folder (io/folder_lock.hpp): while a run writes a folder, a second
// run or a resume of it is refused at once with exit 4, naming the first process, and the
// first run's files stay those of one run; once it ends the folder is free again.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace fs = std::filesystem;
using cablenet::testing::count_lines;
using cablenet::testing::run_cablenet;

TEST_CASE("a second run or resume of a folder in use is refused at once, naming the process",
          "[reliability]") {
  cablenet::testing::TempDir dir;
  const fs::path out = dir.path / "res";
  const std::string topology = cablenet::testing::source_path("topologies/two_part_tow.json");
  const pid_t first = fork();
  REQUIRE(first >= 0);
  if (first == 0) {
    execl(CABLENET_BINARY, CABLENET_BINARY, "run", topology.c_str(), "--duration", "100000", "--quiet",
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path vehicle = out / "nodes" / "vehicle.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(vehicle) < 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(count_lines(vehicle) >= 10);

  // Exit 4 as for an output failure, but said as what it is: nothing failed (it said "output
  // failed:").
  const std::string in_use = "cablenet: results folder busy: " + out.string() +
                             " is in use by another cablenet process (pid " + std::to_string(first) + ",";
  const auto second = run_cablenet("run " + topology + " --duration 3 --quiet --out " + out.string());
  INFO(second.output);
  CHECK(second.exit_code == 4);
  CHECK(second.output.find(in_use) != std::string::npos);
  const auto resume = run_cablenet("run --resume " + out.string() + " --quiet");
  INFO(resume.output);
  CHECK(resume.exit_code == 4);
  CHECK(resume.output.find(in_use) != std::string::npos);

  kill(first, SIGINT);
  int status = 0;
  waitpid(first, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGINT);
  // The first run's files are one run's: rows whole, time strictly increasing, its summary.
  CHECK(cablenet::testing::check_results_folder(out).empty());
  const auto times = cablenet::testing::check_csv(vehicle, "t [s]").column;
  REQUIRE(times.size() >= 10);
  for (std::size_t k = 1; k < times.size(); ++k) CHECK(times[k] > times[k - 1]);
  CHECK(cablenet::testing::read_summary(out)["time_reached"].get<double>() ==
        Approx(times.back()).epsilon(1e-9));        // CSVs: 10 digits
  CHECK_FALSE(fs::exists(out / ".cablenet.lock"));  // released with the process

  // Free again once the first process has ended: a new run into the folder succeeds.
  const auto again = run_cablenet("run " + topology + " --duration 3 --quiet --out " + out.string());
  INFO(again.output);
  CHECK(again.exit_code == 0);
}
