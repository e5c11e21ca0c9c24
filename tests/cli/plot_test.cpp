// `cablenet plot`: every shipped topology's figures exist and the data they drew are the run's
// own CSV data, read back from the JSON sidecar the script writes beside each figure.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

using cablenet::testing::run_cablenet;
using cablenet::testing::source_path;
using cablenet::testing::TempDir;

namespace {

namespace fs = std::filesystem;
// Sidecars list their series in drawing order (shapes in shapes.csv's order): keep it.
using Ordered = nlohmann::ordered_json;
using Columns = std::map<std::string, std::vector<std::string>>;

/// A CSV's columns by header name, as text (numbers are compared after parsing both sides).
Columns read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  Columns columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (const std::string& name : names) {
      std::string cell;
      std::getline(row, cell, ',');
      columns[name].push_back(cell);
    }
  }
  return columns;
}

std::vector<double> numbers(const std::vector<std::string>& cells) {
  std::vector<double> v;
  for (const std::string& c : cells) v.push_back(std::stod(c));
  return v;
}

std::vector<double> numbers(const Ordered& array) { return array.get<std::vector<double>>(); }

Ordered read_sidecar(const fs::path& file) {
  std::ifstream in(file);
  return Ordered::parse(in);
}

/// Ids of the topology's nodes whose motion is computed (not a ship or an anchor).
std::set<std::string> computed_nodes(const nlohmann::json& topology) {
  std::set<std::string> ids;
  for (const auto& n : topology["nodes"])
    if (n["type"] != "ship" && n["type"] != "anchor") ids.insert(n["id"].get<std::string>());
  return ids;
}

void check_shapes(const fs::path& out) {
  const Columns shapes = read_csv(out / "shapes.csv");
  const Ordered side = read_sidecar(out / "figures/shapes.json");
  std::vector<double> x, y, z;
  for (const auto& [name, s] : side["series"].items()) {
    for (double v : numbers(s["x"])) x.push_back(v);
    for (double v : numbers(s["y"])) y.push_back(v);
    for (double v : numbers(s["z"])) z.push_back(v);
  }
  // Every point of every snapshot, in the file's order: nothing left out, nothing added.
  CHECK(x == numbers(shapes.at("x [m]")));
  CHECK(y == numbers(shapes.at("y [m]")));
  CHECK(z == numbers(shapes.at("z [m]")));
  // The plan view of the whole network draws the same snapshots' x and y.
  std::vector<double> plan_x, plan_y;
  const Ordered plan = read_sidecar(out / "figures/plan.json");
  for (const auto& [name, s] : plan["series"].items()) {
    for (double v : numbers(s["x"])) plan_x.push_back(v);
    for (double v : numbers(s["y"])) plan_y.push_back(v);
  }
  CHECK(plan_x == x);
  CHECK(plan_y == y);
}

void check_time_figures(const fs::path& out, const nlohmann::json& topology) {
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const Ordered tensions = read_sidecar(out / "figures/tensions.json")["series"];
  CHECK(tensions.size() == 2 * summary["cables"].size());
  for (const auto& [cable, stats] : summary["cables"].items()) {
    const Columns c = read_csv(out / "cables" / (cable + ".csv"));
    for (const std::string end : {"start", "end"}) {
      const Ordered& s = tensions.at(cable + " " + end);
      CHECK(numbers(s["x"]) == numbers(c.at("t [s]")));
      CHECK(numbers(s["y"]) == numbers(c.at("tension_" + end + " [N]")));
    }
  }
  const Ordered bodies = read_sidecar(out / "figures/bodies.json")["series"];
  const std::set<std::string> computed = computed_nodes(topology);
  CHECK(bodies.size() == 2 * computed.size());
  for (const std::string& node : computed) {
    const Columns n = read_csv(out / "nodes" / (node + ".csv"));
    const std::vector<double> z = numbers(n.at("z [m]"));
    CHECK(numbers(bodies.at(node + " depth")["y"]) == z);
    CHECK(numbers(bodies.at(node + " depth")["x"]) == numbers(n.at("t [s]")));
    double mean = 0;
    for (double v : z) mean += v / double(z.size());
    const std::vector<double> heave = numbers(bodies.at(node + " heave")["y"]);
    REQUIRE(heave.size() == z.size());
    for (std::size_t i = 0; i < z.size(); ++i)  // the mean summed in another order
      CHECK(heave[i] == Approx(z[i] - mean).margin(1e-12 * (1.0 + std::abs(mean))));
  }
  const Columns solver = read_csv(out / "solver.csv");
  const Ordered newton = read_sidecar(out / "figures/newton.json")["series"]["newton_iterations"];
  CHECK(numbers(newton["x"]) == numbers(solver.at("t [s]")));
  CHECK(numbers(newton["y"]) == numbers(solver.at("newton_iterations")));
  CHECK_FALSE(numbers(newton["y"]).empty());
}

}  // namespace

TEST_CASE("cablenet plot draws every shipped topology's run from its own data", "[cli]") {
  TempDir dir;
  const std::vector<std::string> files = cablenet::testing::shipped_topology_files();
  CHECK(files.size() >= 10);  // the glob found the shipped topologies and the examples
  for (const std::string& file : files) {
    const nlohmann::json topology = cablenet::testing::read_json_file(file);
    const fs::path out = dir.path / fs::path(file).stem();
    // Two steps: enough for every time figure, cheap for every topology.
    const double duration = 2.0 * topology["simulation"]["dt"].get<double>();
    const auto run = run_cablenet("run " + source_path(file) + " --duration " + std::to_string(duration) +
                                  " --quiet --out " + out.string());
    INFO(file << "\n" << run.output);
    REQUIRE(run.exit_code == 0);
    const auto plot = run_cablenet("plot " + out.string());
    INFO(plot.output);  // python3-matplotlib missing shows here (scripts/install-deps.sh)
    REQUIRE(plot.exit_code == 0);
    for (const char* figure : {"shapes", "plan", "bodies", "tensions", "newton"}) {
      CHECK(fs::file_size(out / "figures" / (std::string(figure) + ".png")) > 1000);
      CHECK(read_sidecar(out / "figures" / (std::string(figure) + ".json"))["title"] == topology["name"]);
    }
    check_shapes(out);
    check_time_figures(out, topology);
  }
}

TEST_CASE(
    "cablenet plot of a steady-only folder draws the shapes and the plan and says why the rest is missing",
    "[cli]") {
  TempDir dir;
  const fs::path out = dir.path / "steady";
  REQUIRE(run_cablenet("steady " + source_path("examples/single_tow.json") + " --quiet --out " + out.string())
              .exit_code == 0);
  const auto plot = run_cablenet("plot " + out.string());
  INFO(plot.output);
  REQUIRE(plot.exit_code == 0);
  check_shapes(out);
  const Ordered index = read_sidecar(out / "figures/index.json");
  CHECK(index["drawn"] == Ordered::array({"shapes.png", "plan.png"}));
  for (const char* figure : {"bodies", "tensions", "newton"}) {
    CHECK_FALSE(fs::exists(out / "figures" / (std::string(figure) + ".png")));
    CHECK(index["skipped"].contains(std::string(figure) + ".png"));
  }
}

TEST_CASE("cablenet plot refuses what is not a results folder and a bad command line", "[cli]") {
  TempDir dir;
  const auto not_results = run_cablenet("plot " + dir.path.string());
  CHECK(not_results.exit_code == 2);
  CHECK(not_results.output.find(dir.path.string() + ": not a cablenet results folder (no summary.json") !=
        std::string::npos);
  CHECK(run_cablenet("plot").exit_code == 1);
  CHECK(run_cablenet("plot a b").exit_code == 1);
  const auto help = run_cablenet("plot --help");
  CHECK(help.exit_code == 0);
  CHECK(help.output.find("usage: cablenet plot") != std::string::npos);
  // A summary.json the script cannot read: its own message, exit 2.
  const fs::path broken = dir.path / "broken";
  fs::create_directories(broken);
  std::ofstream(broken / "summary.json") << "{";
  std::ofstream(broken / "shapes.csv") << "t [s],cable,mesh_node,s [m],x [m],y [m],z [m],tension [N]\n";
  std::ofstream(broken / "solver.csv") << "t [s],dt [s],newton_iterations,scaled_residual\n";
  const auto unreadable = run_cablenet("plot " + broken.string());
  INFO(unreadable.output);
  CHECK(unreadable.exit_code == 2);
  CHECK(unreadable.output.find("not a cablenet results folder") != std::string::npos);
}
