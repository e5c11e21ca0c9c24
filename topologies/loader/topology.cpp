#include "topologies/loader/topology.hpp"

#include <filesystem>
#include <optional>
#include <sstream>

#include "core/data_file.hpp"
#include "core/out_of_memory.hpp"
#include "topologies/loader/builder.hpp"
#include "topologies/loader/duplicate_keys.hpp"
#include "topologies/loader/plugin_key.hpp"
#include "topologies/loader/topology_keys.hpp"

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

/// SAX pass that tracks the JSON pointer of the value being parsed, so that a number the DOM
/// parser refuses (1e400 overflows a double: nlohmann's out_of_range 406, which carries no
/// position) can be reported as "FILE: /pointer: ..." with its line and column.
class PointerTracker : public nlohmann::json_sax<Json> {
 public:
  std::string pointer, token;
  std::size_t position = 0;
  bool failed = false;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return push(false); }
  bool start_array(std::size_t) override { return push(true); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override { return pop(); }
  bool end_array() override { return pop(); }
  bool parse_error(std::size_t pos, const std::string& last_token,
                   const nlohmann::detail::exception&) override {
    for (const Frame& f : stack_) {
      pointer += '/';
      pointer += f.array ? std::to_string(f.index) : pointer_escape(f.key);
    }
    position = pos;
    token = last_token;
    failed = true;
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
  };
  std::vector<Frame> stack_;
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return true;
  }
  bool push(bool array) {
    stack_.push_back({array, 0, ""});
    return true;
  }
  bool pop() {
    stack_.pop_back();
    return value();
  }
};

RunSettings read_settings(Params& root, const std::string& name) {
  RunSettings s;
  Params sim = root.sub("simulation");
  s.duration = sim.get<double>("duration");
  s.dt = sim.get<double>("dt");
  s.solver.alpha = sim.get<double>("alpha");
  s.solver.scheme = sim.get<std::string>("scheme") == "sdirk3" ? TimeScheme::kSdirk3 : TimeScheme::kBox;
  s.solver.max_step_halvings = static_cast<int>(sim.get<long>("max_step_halvings"));
  s.solver.extrapolate = sim.get<bool>("extrapolate");
  Params newton = sim.sub("newton");
  s.solver.newton.tolerance = newton.get<double>("tolerance");
  s.solver.newton.max_iterations = static_cast<int>(newton.get<long>("max_iterations"));
  s.solver.newton.reuse_jacobian = newton.get<std::string>("jacobian") == "reuse";
  newton.finish();
  Params steady = sim.sub("steady");
  s.solver.steady.method = steady.get<std::string>("method");
  s.solver.steady.initial_pseudo_step = steady.get<double>("initial_pseudo_step");
  s.solver.steady.max_pseudo_steps = static_cast<int>(steady.get<long>("max_pseudo_steps"));
  steady.finish();
  sim.finish();
  if (s.dt > s.duration) root.diagnostics().add("/simulation/dt", "expected dt <= duration");

  Params out = root.sub("output");
  s.output.directory = out.get<std::string>("directory", "results/" + name);
  s.output.shape_interval = out.get<double>("shape_interval");
  if (out.has("shape_times")) s.output.shape_times = out.get<std::vector<double>>("shape_times");
  s.output.history_every = static_cast<int>(out.get<long>("history_every"));
  s.output.vtk = out.get<bool>("vtk");
  s.output.checkpoint_interval = out.get<double>("checkpoint_interval");
  s.output.checkpoint_wall_interval = out.get<double>("checkpoint_wall_interval");
  out.finish();
  return s;
}

}  // namespace

Topology load_topology_text(const std::string& text, const std::string& label, const std::string& base_dir,
                            const ElementRegistry& registry, const Json& simulation_overrides,
                            const std::vector<Override>& overrides) {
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
  } catch (const Json::exception& e) {
    // Valid JSON syntax the parser still refuses: a number out of the double range.
    PointerTracker where;
    Json::sax_parse(text, &where);
    if (!where.failed) throw InputError(label + ": " + e.what());
    const std::size_t at = where.position >= where.token.size() ? where.position - where.token.size() : 0;
    // Through Diagnostics, which escapes control characters: a key "\u0000" on the pointer
    // cut the message short (tests/reliability/fuzz_regressions/nul_key_number_overflow).
    Diagnostics d(label);
    d.add(where.pointer, "the number " + where.token + " does not fit in a double (" +
                             line_and_column(text, at) + "); expected a finite number");
    throw InputError(d);
  }
  // The parser kept the last of two equal keys; the user meant one of them, not silently the last.
  if (const std::vector<DuplicateKey> dups = duplicate_keys(text); !dups.empty()) {
    Diagnostics d(label);
    for (const DuplicateKey& k : dups)
      d.add(k.pointer, "duplicate key \"" + k.key + "\" (" + line_and_column(text, k.byte) + "; first at " +
                           line_and_column(text, k.first_byte) +
                           "); an object may have each key once (the parser would keep only the last)");
    throw InputError(d);
  }
  t.overrides = overrides;
  const std::vector<std::string> overridden = apply_overrides(t.source, overrides, label);
  if (!simulation_overrides.empty() && t.source.is_object()) {
    Json& sim = t.source["simulation"];
    if (sim.is_null()) sim = Json::object();
    if (sim.is_object())
      for (const auto& [key, value] : simulation_overrides.items()) sim[key] = value;
  }
  Diagnostics diag(label);
  Params root(t.source, "", diag, &topology_keys());
  t.name = root.get<std::string>("name", std::filesystem::path(label).stem().string());
  std::optional<ElementRegistry> with_plugins;
  const ElementRegistry& types = registry_with_plugins_key(root, label, base_dir, registry, with_plugins);
  t.plugins = types.plugins();
  t.model = building("the model (its elements and cable meshes)",
                     [&] { return build_model(root, types, base_dir); });
  t.settings = read_settings(root, t.name);
  if (t.model)
    for (const auto& node : t.model->nodes) node->check_run_length(t.settings.duration, diag);
  root.finish();
  name_override_problems(diag, overrides, overridden).throw_if_any();
  return t;
}

Topology load_topology(const std::string& path, const ElementRegistry& registry,
                       const Json& simulation_overrides, const std::vector<Override>& overrides) {
  std::string problem;
  const std::optional<std::string> text = read_input_file(path, kMaxTopologyBytes, "topology", problem);
  if (!text) throw InputError(path + ": " + problem);
  const std::string base = std::filesystem::path(path).parent_path().string();
  return load_topology_text(*text, path, base.empty() ? "." : base, registry, simulation_overrides,
                            overrides);
}

}  // namespace cablenet
