#include "conformance/element_conformance.hpp"

#include <filesystem>
#include <random>
#include <sstream>

#include "core/diagnostics.hpp"
#include "core/plugins.hpp"
#include "solver/jacobian_check.hpp"
#include "solver/simulation.hpp"
#include "solver/simulation_checkpoint.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

namespace {

/// Keys the builder reads for every node, and those every object may carry and no parser reads.
bool not_the_factorys(const std::string& k) { return k == "id" || k == "type" || ignored_key(k); }

/// `key` with its second and third letters swapped ("diameter" -> "daimeter"); empty when
/// that changes nothing (too short, or the letters are equal).
std::string misspelt(const std::string& key) {
  if (key.size() < 4 || key[1] == key[2]) return "";
  std::string s = key;
  std::swap(s[1], s[2]);
  return s;
}

class Checker {
 public:
  Checker(const ElementRegistry& registry, std::string file, std::string type, const ConformanceOptions& o)
      : registry_(registry), file_(std::move(file)), options_(o) {
    report_.type = std::move(type);
  }

  ConformanceReport run() {
    if (!load() || !steady()) return report_;
    jacobians();
    checkpoint_round_trip();
    json_errors();
    return report_;
  }

 private:
  void add(const std::string& name, bool passed, const std::string& detail) {
    report_.checks.push_back({name, passed, detail});
  }

  bool load() {
    try {
      topo_ = load_topology(file_, registry_);
    } catch (const std::exception& e) {
      add("the topology loads", false, e.what());
      return false;
    }
    // By the JSON type the factory was registered under (an element's own type() may be
    // another: a factory may build a shipped class).
    const auto& nodes = topo_.source["nodes"];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].value("type", "") != report_.type) continue;
      if (json_index_ < 0) json_index_ = static_cast<int>(i);
      if (NodeElement* e = topo_.model->find_node(nodes[i].value("id", ""))) elements_.push_back(e);
    }
    const bool found = !elements_.empty() && json_index_ >= 0;
    add("the topology loads", found,
        found ? std::to_string(elements_.size()) + " node(s) of the type"
              : "it has no node of type \"" + report_.type + "\"");
    return found;
  }

  bool steady() {
    sim_ = std::make_unique<Simulation>(*topo_.model, topo_.settings.solver);
    try {
      const SteadyReport r = sim_->solve_steady();
      add("the steady state solves from the defaults", true,
          std::to_string(r.pseudo_steps) + " pseudo-steps, " + std::to_string(r.newton_iterations) +
              " Newton iterations");
      return true;
    } catch (const std::exception& e) {
      add("the steady state solves from the defaults", false, e.what());
      return false;
    }
  }

  /// The largest error of the element's Jacobian, and whether the finite differences stay
  /// inside its declared couplings, at (x, x_old).
  void jacobian_at(const DenseEvaluator& ev, const TimeLevels& time, const Eigen::VectorXd& x,
                   const Eigen::VectorXd& x_old, JacobianCheck& worst, std::string& undeclared) const {
    const JacobianCheck c = check_jacobian(ev, topo_.model->blocks, time, topo_.model->env, x, x_old, 1e-5);
    if (!c.finite) worst.finite = false;
    if (c.max_error > worst.max_error || worst.worst.empty())
      worst = JacobianCheck{c.max_error, c.worst, worst.finite};
    std::string where;
    if (undeclared.empty() &&
        !ev.couplings_cover(central_difference_jacobian(ev, time, topo_.model->env, x, x_old, 1e-5), 1e-9,
                            &where))
      undeclared = where;
  }

  void jacobians() {
    std::vector<const Element*> mine(elements_.begin(), elements_.end());
    const DenseEvaluator ev(topo_.model->blocks, mine);
    const Eigen::VectorXd x = sim_->state();
    const double dt = options_.dt;
    const TimeLevels step{Mode::kTransient, 0.0, dt, 1.0 / dt, 0.5, 0.5};
    const TimeLevels steady{Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};
    auto verdict = [&](const std::string& name, const JacobianCheck& w, const std::string& undeclared) {
      std::ostringstream d;
      d << "largest error " << w.max_error << " (tolerance " << options_.jacobian_tolerance << ") at "
        << w.worst;
      add(name, w.finite && w.max_error < options_.jacobian_tolerance,
          w.finite ? d.str() : "not finite: " + d.str());
      add(name + ": inside the declared couplings", undeclared.empty(),
          undeclared.empty() ? "yes" : undeclared);
    };
    JacobianCheck at_steady;
    std::string undeclared;
    for (const TimeLevels& t : {steady, step}) jacobian_at(ev, t, x, x, at_steady, undeclared);
    verdict("Jacobian against finite differences at the steady state", at_steady, undeclared);

    std::mt19937_64 rng(options_.seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const std::vector<double>& scales = ev.dofs().unknown_scales();
    auto perturbed = [&] {
      Eigen::VectorXd p = x;
      for (int k = 0; k < p.size(); ++k) p[k] += options_.perturbation * scales[k] * unit(rng);
      return p;
    };
    JacobianCheck random;
    undeclared.clear();
    for (int s = 0; s < options_.random_states; ++s) {
      const Eigen::VectorXd xr = perturbed(), xo = perturbed();
      jacobian_at(ev, step, xr, xo, random, undeclared);
    }
    verdict("Jacobian against finite differences at " + std::to_string(options_.random_states) +
                " perturbed states (seed " + std::to_string(options_.seed) + ")",
            random, undeclared);
  }

  std::vector<double> saved_states() const {
    std::vector<double> out;
    for (const NodeElement* e : elements_) e->save_state(out);
    return out;
  }

  void checkpoint_round_trip() {
    try {
      sim_->step(options_.dt);
      const SimulationCheckpoint cp = sim_->save_checkpoint();
      const std::vector<double> at_checkpoint = saved_states();
      sim_->step(options_.dt);
      sim_->step(options_.dt);
      const Eigen::VectorXd a = sim_->state();
      const std::vector<double> a_states = saved_states();
      sim_->restore_checkpoint(cp);
      const bool restored = saved_states() == at_checkpoint;
      sim_->step(options_.dt);
      sim_->step(options_.dt);
      const bool same = sim_->state() == a && saved_states() == a_states;
      add("two steps after a checkpoint is restored repeat the original bit for bit", restored && same,
          !restored ? "load_state did not restore what save_state saved"
          : same    ? "state and element states equal"
                    : "the repeated steps differ");
    } catch (const std::exception& e) {
      add("two steps after a checkpoint is restored repeat the original bit for bit", false, e.what());
    }
    for (NodeElement* e : elements_) {
      std::vector<double> first, second;
      e->save_state(first);
      const double* in = first.data();
      e->load_state(in);
      e->save_state(second);
      const bool exact = in == first.data() + first.size() && first == second;
      if (!exact) {
        add("save_state / load_state round trip", false,
            "element '" + e->id() + "' reads back another state");
        return;
      }
    }
    add("save_state / load_state round trip", true, "exact for every element of the type");
  }

  /// The problems the loader reports for the topology with `change` applied to the element's
  /// JSON object; empty when it loads.
  std::vector<Problem> problems_with(const std::function<void(Json&)>& change) const {
    Json j = topo_.source;
    change(j["nodes"][json_index_]);
    try {
      load_topology_text(j.dump(), file_, std::filesystem::path(file_).parent_path().string(), registry_);
    } catch (const InputError& e) {
      return e.problems().empty() ? std::vector<Problem>{{"", e.what()}} : e.problems();
    } catch (const std::exception& e) {
      return {{"(not an input error)", e.what()}};
    }
    return {};
  }

  /// The type declares its keys (core/key_table.hpp), so `cablenet schema` describes them; that
  /// its factory reads no other key, the load has shown (Params refuses an undeclared one).
  void key_declarations() {
    // A type of a plug-in the topology's "plugins" key loaded is in the loader's registry, not
    // in the one given: the same libraries (loaded once, so these are the same types) add it.
    std::vector<std::string> libraries;
    if (!registry_.has(report_.type))
      for (const PluginRecord& p : topo_.plugins) libraries.push_back(p.path);
    const ElementRegistry types = with_plugins(registry_, libraries, file_ + ": /plugins");
    const std::shared_ptr<const KeyTable> keys = types.keys(report_.type);
    std::string undeclared;
    if (keys)
      for (const auto& [key, value] : topo_.source["nodes"][json_index_].items())
        if (!not_the_factorys(key) && !keys->find(key)) undeclared += (undeclared.empty() ? "" : ", ") + key;
    add("its JSON keys are declared", keys && undeclared.empty(),
        !keys ? "registered without a key table: register it with add_node(type, summary, keys, factory)"
        : undeclared.empty() ? std::to_string(keys->keys.size()) + " keys declared"
                             : "keys read but not declared: " + undeclared);
  }

  void json_errors() {
    key_declarations();
    const std::string at = "/nodes/" + std::to_string(json_index_) + "/";
    const std::vector<Problem> unknown = problems_with([](Json& o) { o["conformance_unknown_key"] = 1; });
    bool named = false;
    for (const Problem& p : unknown) named |= p.pointer == at + "conformance_unknown_key";
    add("an unknown key is refused with its JSON pointer", named,
        named ? "refused at " + at + "conformance_unknown_key"
        : unknown.empty()
            ? "the topology loads with it"
            : "refused, but not at its pointer: " + unknown[0].pointer + ": " + unknown[0].message);

    const Json& object = topo_.source["nodes"][json_index_];
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string key = it.key(), wrong = misspelt(key);
      if (not_the_factorys(key) || wrong.empty() || object.contains(wrong)) continue;
      const std::vector<Problem> found = problems_with([&](Json& o) {
        o[wrong] = o[key];
        o.erase(key);
      });
      bool hinted = false;
      for (const Problem& p : found)
        hinted |=
            p.pointer == at + wrong && p.message.find("did you mean \"" + key + "\"") != std::string::npos;
      add("a misspelt key gets a did-you-mean", hinted,
          hinted ? "\"" + wrong + "\": did you mean \"" + key + "\""
                 : "\"" + wrong + "\" got no hint of \"" + key + "\"");
      return;
    }
    add("a misspelt key gets a did-you-mean", true, "skipped: the element's object has no key to misspell");
  }

  const ElementRegistry& registry_;
  std::string file_;
  ConformanceOptions options_;
  ConformanceReport report_;
  Topology topo_;
  std::unique_ptr<Simulation> sim_;
  std::vector<NodeElement*> elements_;
  int json_index_ = -1;
};

}  // namespace

bool ConformanceReport::ok() const {
  if (checks.empty()) return false;
  for (const ConformanceCheck& c : checks)
    if (!c.passed) return false;
  return true;
}

std::string ConformanceReport::text() const {
  std::string out;
  for (const ConformanceCheck& c : checks)
    out += std::string(c.passed ? "PASS " : "FAIL ") + c.name + ": " + c.detail + "\n";
  return out;
}

ConformanceReport check_node_type(const ElementRegistry& registry, const std::string& topology_file,
                                  const std::string& type, const ConformanceOptions& options) {
  return Checker(registry, topology_file, type, options).run();
}

}  // namespace cablenet
