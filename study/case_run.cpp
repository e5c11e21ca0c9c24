#include "study/case_run.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/build_info.hpp"
#include "io/fnv1a64.hpp"
#include "io/results.hpp"
#include "io/run_metadata.hpp"
#include "run/run_driver.hpp"
#include "solver/simulation.hpp"

namespace cablenet {

std::string case_key(const Topology& topology, bool steady_only, const Json& target) {
  std::string identity = topology.source.dump();
  identity += steady_only ? "\nsteady\n" : "\nrun\n";
  if (!target.is_null()) identity += "target " + target.dump() + "\n";
  // A time series the topology reads is part of the case: its content, not only its name; so
  // is a plug-in library its elements come from (a rebuilt one computes something else).
  const RunIdentity run = input_identity(topology);
  for (const HashedFile& f : run.data_files) identity += f.path + " " + f.hash + "\n";
  for (const HashedFile& p : run.plugins) identity += "plugin " + p.path + " " + p.hash + "\n";
  identity += std::string(build_version()) + " " + build_commit();
  return fnv1a64_hex(identity);
}

Json run_case(Topology& topology, bool steady_only, const std::string& dir, const std::string& command) {
  RunSettings& rs = topology.settings;
  rs.output.directory = dir;
  if (steady_only) rs.duration = 0.0;
  Simulation sim(*topology.model, rs.solver);
  const SteadyReport steady = sim.solve_steady();
  ResultsWriter writer(topology, sim, dir);
  writer.on_warning(nullptr);  // in the case's summary.json, not between other cases' lines
  writer.begin(steady);
  RunDriver driver(topology, sim, &writer, RunOptions{command, steady_only, false, 0.0});
  driver.run(0, sim.time());
  std::ifstream in(std::filesystem::path(dir) / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  return Json::parse(text.str());
}

std::vector<Json> case_quantities(const Study& study, const Json& summary, std::size_t count) {
  std::vector<Json> out;
  for (std::size_t k = 0; k < std::min(count, study.quantities.size()); ++k) {
    const StudyQuantity& q = study.quantities[k];
    if (q.kind == StudyQuantity::Kind::kPointer) {
      Diagnostics where("summary.json");
      const std::string at = resolve_override_path(summary, q.pointer, where);
      if (!at.empty() && !summary.contains(Json::json_pointer(at))) where.add(q.pointer, "no such value");
      if (!where.ok()) throw InputError("quantity \"" + q.name + "\": " + where.format());
      const Json& v = summary[Json::json_pointer(at)];
      if (!v.is_number() && !v.is_null())
        throw InputError("quantity \"" + q.name + "\": summary.json: " + q.pointer +
                         ": expected a number, got " + v.type_name());
      out.push_back(v);
      continue;
    }
    const Json &a = out[q.a], &b = out[q.b];
    if (!a.is_number() || !b.is_number()) {
      out.emplace_back(nullptr);
    } else if (q.kind == StudyQuantity::Kind::kRatio) {
      out.push_back(b.get<double>() == 0.0 ? Json(nullptr) : Json(a.get<double>() / b.get<double>()));
    } else {
      out.push_back(a.get<double>() - b.get<double>());
    }
  }
  return out;
}

}  // namespace cablenet
