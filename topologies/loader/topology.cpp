#include "topologies/loader/topology.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "topologies/loader/builder.hpp"

namespace cablenet {

std::string line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

namespace {

RunSettings read_settings(Params& root, const std::string& name) {
  RunSettings s;
  Params sim = root.object("simulation");
  s.duration = sim.positive("duration", s.duration);
  s.dt = sim.positive("dt", s.dt);
  s.solver.alpha = sim.number("alpha", s.solver.alpha);
  if (s.solver.alpha < 0.5 || s.solver.alpha > 1.0)
    sim.diagnostics().add(sim.pointer("alpha"),
                          "expected a number from 0.5 (the paper's centred scheme) to 1 "
                          "(backward Euler)");
  s.solver.max_step_halvings =
      static_cast<int>(sim.integer("max_step_halvings", s.solver.max_step_halvings, 0, 30));
  s.solver.extrapolate = sim.boolean("extrapolate", s.solver.extrapolate);
  Params newton = sim.object("newton");
  s.solver.newton.tolerance = newton.positive("tolerance", s.solver.newton.tolerance);
  s.solver.newton.max_iterations =
      static_cast<int>(newton.integer("max_iterations", s.solver.newton.max_iterations, 1, 1000));
  newton.finish();
  Params steady = sim.object("steady");
  s.solver.steady.method = steady.choice("method", {"pseudo_transient", "newton"}, s.solver.steady.method);
  s.solver.steady.initial_pseudo_step =
      steady.positive("initial_pseudo_step", s.solver.steady.initial_pseudo_step);
  s.solver.steady.max_pseudo_steps =
      static_cast<int>(steady.integer("max_pseudo_steps", s.solver.steady.max_pseudo_steps, 1, 100000));
  steady.finish();
  sim.finish();
  if (s.dt > s.duration) root.diagnostics().add("/simulation/dt", "expected dt <= duration");

  Params out = root.object("output");
  s.output.directory = out.string("directory", "results/" + name);
  s.output.shape_interval = out.non_negative("shape_interval", s.output.shape_interval);
  if (out.has("shape_times")) s.output.shape_times = out.numbers("shape_times");
  s.output.history_every = static_cast<int>(out.integer("history_every", s.output.history_every, 1, 1000000));
  out.finish();
  return s;
}

}  // namespace

Topology load_topology_text(const std::string& text, const std::string& label, const std::string& base_dir,
                            const ElementRegistry& registry) {
  Topology t;
  t.file = label;
  t.source_text = text;
  try {
    t.source = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    throw InputError(label + ": " + line_and_column(text, at) +
                     ": malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
  Diagnostics diag(label);
  Params root(t.source, "", diag);
  t.name = root.string("name", std::filesystem::path(label).stem().string());
  t.model = build_model(root, registry, base_dir);
  t.settings = read_settings(root, t.name);
  root.finish();
  diag.throw_if_any();
  return t;
}

Topology load_topology(const std::string& path, const ElementRegistry& registry) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string base = std::filesystem::path(path).parent_path().string();
  return load_topology_text(buf.str(), path, base.empty() ? "." : base, registry);
}

}  // namespace cablenet
