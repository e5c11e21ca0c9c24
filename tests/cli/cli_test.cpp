// The command line as a user meets it: help, validation messages, exit codes, results.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

using cablenet::testing::run_cablenet;
using cablenet::testing::run_shell;
using cablenet::testing::source_path;
using cablenet::testing::TempDir;

namespace {

nlohmann::json single_tow() { return cablenet::testing::read_json_file("examples/single_tow.json"); }

}  // namespace

TEST_CASE("help names every command and each command has its own help", "[cli]") {
  const auto top = run_cablenet("--help");
  CHECK(top.exit_code == 0);
  for (const char* c : {"run", "steady", "validate", "study", "plot", "modes", "bench"})
    CHECK(top.output.find(c) != std::string::npos);
  for (const char* c : {"run", "steady", "validate", "study", "plot", "modes"}) {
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
  CHECK(summary["settings"]["scheme"] == "box");  // how the run was computed (docs/model.md 1.1)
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

TEST_CASE("command-line values meet the file's rules before anything is computed", "[cli]") {
  TempDir dir;
  const std::string topology = source_path("examples/single_tow.json");
  const std::string out = (dir.path / "res").string();
  auto refused = [&](const std::string& options, const std::string& fragment) {
    const auto r = run_cablenet("run " + topology + " " + options + " --quiet --out " + out);
    INFO(options << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(fragment) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));  // refused before the folder was made
    // The steps are the duration's and dt's doing, never the cables' (a duration of 1e308 s
    // gave "/cables/0/segments: estimated memory inf GB ... use fewer segments" first).
    CHECK(r.output.find("/cables/0/segments") == std::string::npos);
    CHECK(r.output.find("use fewer segments") == std::string::npos);
    return r.output;
  };
  // 1e308 s and 1e25 s are out of the file's range: that one error, no memory estimate beside
  // it. 1e15 s or 1e-20 s steps: the memory estimate counts the steps' statistics and says what
  // to change (only the file's values met these checks before; the command line gave
  // std::bad_alloc, exit 1).
  for (const char* huge : {"1e308", "1e25"}) {
    const std::string output =
        refused(std::string("--duration ") + huge,
                topology + ": /simulation/duration: expected a number of magnitude at most 1e20");
    CHECK(output.find("estimated memory") == std::string::npos);
  }
  const std::string advice = "use a shorter /simulation/duration or a larger /simulation/dt";
  CHECK(refused("--duration 1e15", topology + ": /simulation/duration: estimated memory").find(advice) !=
        std::string::npos);
  CHECK(refused("--dt 1e-20", topology + ": /simulation/duration: estimated memory").find(advice) !=
        std::string::npos);
  refused("--duration 3 --dt 5", topology + ": /simulation/dt: expected dt <= duration");
  const auto empty_out = run_cablenet("run " + topology + " --out \"\"");
  CHECK(empty_out.exit_code == 1);
  CHECK(empty_out.output.find("--out expects a folder, got an empty string") != std::string::npos);
}

TEST_CASE("validate reads only regular files of at most 64 MB", "[cli]") {
  TempDir dir;
  const auto zero = run_cablenet("validate /dev/zero");
  CHECK(zero.exit_code == 2);
  CHECK(zero.output.find("/dev/zero: not a regular file") != std::string::npos);
  const std::string fifo = (dir.path / "pipe.json").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const auto pipe = run_cablenet("validate " + fifo);  // no writer: opening it would block
  CHECK(pipe.exit_code == 2);
  CHECK(pipe.output.find(fifo + ": not a regular file") != std::string::npos);
  const std::string huge = dir.file("huge.json", "{}");
  std::filesystem::resize_file(huge, (64u << 20) + 1);  // sparse: no disk used
  const auto big = run_cablenet("validate " + huge);
  CHECK(big.exit_code == 2);
  CHECK(big.output.find(huge + ": 67108865 bytes, more than the 64 MB a topology file may have") !=
        std::string::npos);
}

TEST_CASE("a topology file inside the results folder is refused before anything is written", "[cli]") {
  TempDir dir;
  const std::filesystem::path out = dir.path / "res";
  std::filesystem::create_directories(out / "nodes");
  const std::string text = single_tow().dump(2);
  const std::string input = dir.file("res/summary.json", text);
  const auto r = run_cablenet("run " + input + " --out " + out.string() + " --quiet");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("the topology file " + input + " is inside the results folder " + out.string()) !=
        std::string::npos);
  std::ifstream kept(input);
  CHECK(std::string(std::istreambuf_iterator<char>(kept), {}) == text);  // not removed nor overwritten
  CHECK(std::filesystem::is_empty(out / "nodes"));
}

namespace {

/// What runs a command as a user whom permissions bind: root ignores them, so as root the command
/// runs as nobody (setpriv, util-linux); "" when the tests already run unprivileged; nullopt when
/// neither can be had here.
std::optional<std::string> unprivileged_prefix() {
  if (geteuid() != 0) return "";
  const std::string prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  if (run_shell(prefix + "true").exit_code != 0) return std::nullopt;
  // The other user must be able to reach the program and its libraries: a checkout inside a
  // folder of mode 0700 (mktemp -d) hides the build from it (the loader exits 127).
  const int probe = run_shell(prefix + CABLENET_BINARY + " --help").exit_code;
  if (probe == 126 || probe == 127) return std::nullopt;
  return prefix;
}

}  // namespace

TEST_CASE("permission problems are named in words: an unreadable topology, a folder that cannot be written",
          "[cli]") {
  const std::optional<std::string> as_user = unprivileged_prefix();
  if (!as_user) {
    WARN(
        "permissions cannot be tested here: running as root, and no other user can run this build "
        "(no setpriv, or the build folder is not reachable by user nobody)");
    return;
  }
  TempDir dir;
  namespace fs = std::filesystem;
  fs::permissions(dir.path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                fs::perms::others_read | fs::perms::others_exec);  // nobody may enter
  const std::string topology = dir.file("tow.json", single_tow().dump(2));
  fs::permissions(topology, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const std::string cablenet = *as_user + CABLENET_BINARY;

  // It said "cannot open the topology file", where a missing file says why.
  const std::string secret = dir.file("secret.json", single_tow().dump(2));
  fs::permissions(secret, fs::perms::none);
  const auto unreadable = run_shell(cablenet + " validate " + secret);
  INFO(unreadable.output);
  CHECK(unreadable.exit_code == 2);
  CHECK(unreadable.output.find(secret + ": cannot open the topology file (permission denied") !=
        std::string::npos);

  // An existing folder without write permission: it said "cannot create the lock file".
  const fs::path ro = dir.path / "ro";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                          fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const auto into = run_shell(cablenet + " run " + topology + " --duration 0.3 --quiet --out " + ro.string());
  INFO(into.output);
  CHECK(into.exit_code == 4);
  CHECK(into.output.find("cablenet: output failed: cannot write into the results folder " + ro.string() +
                         ": permission denied") != std::string::npos);
  // A new folder inside it: which folder refused.
  const auto below =
      run_shell(cablenet + " run " + topology + " --duration 0.3 --quiet --out " + (ro / "res").string());
  INFO(below.output);
  CHECK(below.exit_code == 4);
  CHECK(below.output.find("cannot create the folder " + (ro / "res").string() + ": permission denied") !=
        std::string::npos);
  CHECK(below.output.find("; the folder " + ro.string() + " cannot be written by this user") !=
        std::string::npos);
  CHECK(fs::is_empty(ro));
}

TEST_CASE("ids outside the safe character set or over 64 characters are refused with their pointer",
          "[cli]") {
  TempDir dir;
  auto j = single_tow();
  j["cables"][0]["id"] = "pri,mary";           // would shift shapes.csv's columns
  j["nodes"][1]["id"] = std::string(65, 'd');  // failed only when its file was written
  j["cables"][0]["to"] = std::string(65, 'd');
  j["nodes"][0]["id"] = "ship\n";  // a byte that does not print is shown in hex
  const std::string f = dir.file("ids.json", j.dump(2));
  const auto r = run_cablenet("validate " + f);
  INFO(r.output);
  CHECK(r.exit_code == 2);
  const std::string rule =
      "expected an id of 1 to 64 bytes of letters, digits, space and _ - . + ( ) (ids name "
      "result files and CSV fields), got ";
  // Which byte, counted from 1, and what it is (it said "(byte 4)", leaving the count's origin open).
  CHECK(r.output.find(f + ": /cables/0/id: " + rule + "\"pri,mary\" (the 4th byte, ',')") !=
        std::string::npos);
  CHECK(r.output.find(f + ": /nodes/0/id: " + rule + "\"ship\\u000a\" (the 5th byte, 0x0a)") !=
        std::string::npos);
  CHECK(r.output.find(f + ": /nodes/1/id: " + rule + "65 bytes") != std::string::npos);
}

TEST_CASE("a run into a folder of another model's results removes that model's histories", "[cli]") {
  TempDir dir;
  const std::string out = (dir.path / "res").string();
  const auto tow = run_cablenet("run " + source_path("topologies/two_part_tow.json") +
                                " --duration 3 --quiet --out " + out);
  REQUIRE(tow.exit_code == 0);
  REQUIRE(std::filesystem::exists(out + "/nodes/vehicle.csv"));
  const std::string mine = out + "/notes.txt";  // not a file cablenet writes: kept
  std::ofstream(mine) << "mine\n";
  const auto single =
      run_cablenet("run " + source_path("examples/single_tow.json") + " --duration 3 --quiet --out " + out);
  INFO(single.output);
  REQUIRE(single.exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(out + "/nodes/vehicle.csv"));
  CHECK_FALSE(std::filesystem::exists(out + "/nodes/junction.csv"));
  CHECK_FALSE(std::filesystem::exists(out + "/cables/secondary.csv"));
  CHECK(std::filesystem::exists(out + "/nodes/depressor.csv"));
  CHECK(std::filesystem::exists(out + "/cables/primary.csv"));
  CHECK(std::filesystem::exists(mine));
}
