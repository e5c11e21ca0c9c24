#include "topologies/loader/builder.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/network.hpp"
#include "topologies/loader/memory_estimate.hpp"
#include "topologies/loader/read_current.hpp"
#include "topologies/loader/read_waves.hpp"
#include "topologies/loader/safe_id.hpp"
#include "topologies/loader/steady_feasibility.hpp"
#include "topologies/loader/topology_keys.hpp"

namespace cablenet {

namespace {

Environment read_environment(Params& root) {
  Params p = root.sub("environment");
  Environment env;
  env.water_density = p.get<double>("water_density");
  env.gravity = p.get<double>("gravity");
  if (p.has("current")) env.current = read_current(p);
  if (p.has("waves")) env.waves = read_waves(p, env.gravity);
  p.finish();
  return env;
}

std::map<std::string, CableType> read_cable_types(Params& root, double root_env_density) {
  std::map<std::string, CableType> out;
  const Json* types = root.raw("cable_types");
  if (!types) {
    root.diagnostics().add("/cable_types", "missing; expected an object of named cable types");
    return out;
  }
  if (!types->is_object() || types->empty()) {
    root.diagnostics().add("/cable_types", "expected a non-empty object of named cable types");
    return out;
  }
  for (auto it = types->begin(); it != types->end(); ++it) {
    Params p(it.value(), "/cable_types/" + pointer_escape(it.key()), root.diagnostics(), &cable_type_keys());
    CableType t;
    t.name = it.key();
    t.diameter = p.get<double>("diameter");
    // A neutrally buoyant cable (the paper's secondary) has m = rho A exactly, w = 0.
    if (p.get<bool>("neutrally_buoyant")) {
      if (p.has("mass_per_length"))
        p.diagnostics().add(p.pointer("mass_per_length"),
                            "give either mass_per_length or neutrally_buoyant, not both");
      p.accept("mass_per_length");  // reported above, not also as an unknown key
      t.mass_per_length = root_env_density * 3.14159265358979323846 * 0.25 * t.diameter * t.diameter;
    } else {
      t.mass_per_length = p.get<double>("mass_per_length");
    }
    t.tangential_drag = p.get<double>("tangential_drag");
    t.normal_drag = p.get<double>("normal_drag");
    t.axial_stiffness = p.get<double>("axial_stiffness");
    if (p.has("breaking_load")) t.breaking_load = p.get<double>("breaking_load", 0.0);
    p.finish();
    out[t.name] = t;
  }
  return out;
}

const Json* read_array(Params& root, const std::string& key) {
  const Json* a = root.raw(key);
  if (!a) {
    root.diagnostics().add("/" + key, "missing; expected a non-empty array");
    return nullptr;
  }
  if (!a->is_array() || a->empty()) {
    root.diagnostics().add("/" + key, "expected a non-empty array");
    return nullptr;
  }
  return a;
}

std::string quoted_list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "\"" : ", \"") + x + "\"";
  return s;
}

/// The attachment point a cable end names (`from_point` / `to_point` at `where`) on node n:
/// its index, 0 for a node whose ends all meet at one point, -1 (reported) when wrong.
int bind_attachment(const NodeElement& n, const std::optional<std::string>& name, const std::string& where,
                    Diagnostics& diag) {
  const std::vector<std::string> points = n.attachment_points();
  if (points.empty()) {
    if (name)
      diag.add(where, "node \"" + n.id() + "\" of type \"" + std::string(n.type()) +
                          "\" has one attachment point; remove this key");
    return name ? -1 : 0;
  }
  if (!name) {
    if (points.size() == 1) return 0;
    diag.add(where, "missing; node \"" + n.id() + "\" has the attachment points " + quoted_list(points) +
                        ": say which this cable end takes");
    return -1;
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    if (points[k] == *name) return static_cast<int>(k);
  const std::string hint = did_you_mean(*name, points);
  diag.add(where, "node \"" + n.id() + "\" has no attachment point \"" + *name + "\"" +
                      (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") + "; it has " +
                      quoted_list(points));
  return -1;
}

}  // namespace

std::unique_ptr<Model> build_model(Params& root, const ElementRegistry& registry,
                                   const std::string& base_dir) {
  Diagnostics& diag = root.diagnostics();
  auto model = std::make_unique<Model>();
  model->env = read_environment(root);
  const std::map<std::string, CableType> cable_types = read_cable_types(root, model->env.water_density);
  BuildContext ctx{&model->env, &cable_types, base_dir, &model->data_files};
  std::map<std::string, std::string> ids;  // id -> pointer of its definition

  auto claim_id = [&](Params& p, const std::string& what) -> std::string {
    std::string id = p.string("id");
    if (p.has("id") && id.empty()) diag.add(p.pointer("id"), "expected a non-empty string");
    if (id.empty() || !check_safe_id(diag, p.pointer("id"), id)) return id;
    auto [it, fresh] = ids.emplace(id, p.pointer());
    if (!fresh)
      diag.add(p.pointer("id"), "duplicate id \"" + id + "\" (" + what + "); first defined at " + it->second);
    return id;
  };

  // Nodes.
  std::map<std::string, NodeElement*> nodes_by_id;
  std::map<std::string, std::string> node_pointer;
  if (const Json* nodes = read_array(root, "nodes")) {
    for (std::size_t i = 0; i < nodes->size(); ++i) {
      Params p((*nodes)[i], "/nodes/" + std::to_string(i), diag);
      const std::string id = claim_id(p, "node");
      const std::string type = p.string("type");
      if (!p.has("type")) continue;
      const NodeFactory* f = registry.node(type);
      if (!f) {
        std::string hint = did_you_mean(type, registry.node_types());
        diag.add(p.pointer("type"),
                 "unknown node type \"" + type + "\"" +
                     (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
                     "; known types: " + quoted_list(registry.node_types()) +
                     " (a type of a plug-in needs --plugin LIB.so or the \"plugins\" key)");
        continue;
      }
      std::unique_ptr<NodeElement> node = (*f)(id, p, ctx);
      if (!node) continue;
      if (!id.empty() && !nodes_by_id.count(id)) {
        nodes_by_id[id] = node.get();
        node_pointer[id] = p.pointer();
      }
      model->nodes.push_back(std::move(node));
    }
  }

  // Memory estimate: a problem too large for the machine is refused here, before any
  // cable allocates its mesh (memory_estimate.hpp, docs/reliability.md "Memory").
  const bool fits = check_memory(root, count_nodes(model->nodes));
  // Cables and the links they make.
  struct AttachmentKeys {
    std::optional<std::string> from, to;
    std::string cable_pointer;
  };
  std::vector<AttachmentKeys> attachment_keys;  // per cable, in JSON order
  std::vector<int> link_cable;                  // per link: index into attachment_keys
  if (const Json* cables = fits ? read_array(root, "cables") : nullptr) {
    for (std::size_t i = 0; i < cables->size(); ++i) {
      Params p((*cables)[i], "/cables/" + std::to_string(i), diag);
      const std::string id = claim_id(p, "cable");
      const std::string from = p.string("from"), to = p.string("to");
      // Which attachment point of a node with several (a vehicle's tow points) each end takes.
      attachment_keys.push_back({p.has("from_point") ? std::optional(p.string("from_point")) : std::nullopt,
                                 p.has("to_point") ? std::optional(p.string("to_point")) : std::nullopt,
                                 p.pointer()});
      const std::string element = p.string("element", "cable");
      NodeElement* a = nullptr;
      NodeElement* b = nullptr;
      for (auto [key, name, slot] : {std::tuple{"from", from, &a}, std::tuple{"to", to, &b}}) {
        if (!p.has(key)) continue;
        auto it = nodes_by_id.find(name);
        if (it != nodes_by_id.end()) {
          *slot = it->second;
          continue;
        }
        std::vector<std::string> known;
        for (const auto& [k, v] : nodes_by_id) known.push_back(k);
        std::string hint = did_you_mean(name, known);
        diag.add(p.pointer(key), "no node with id \"" + name + "\"" +
                                     (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
                                     (known.empty() ? "" : "; nodes: " + quoted_list(known)));
      }
      if (a && a == b)
        diag.add(p.pointer("to"), "a cable must join two different nodes; both ends are \"" + from + "\"");
      const CableFactory* f = registry.cable(element);
      if (!f) {
        diag.add(p.pointer("element"),
                 "unknown cable element \"" + element + "\"; known: " + quoted_list(registry.cable_types()));
        continue;
      }
      std::unique_ptr<CableBase> cable = (*f)(id, p, ctx);
      if (!cable) continue;
      if (a && b && a != b) {
        model->links.push_back({cable.get(), a, -1, b, -1});
        link_cable.push_back(static_cast<int>(attachment_keys.size()) - 1);
      }
      model->cables.push_back(std::move(cable));
    }
  }
  if (!diag.ok()) return nullptr;

  // Ports per node: counts, then binding with each node's parent link first so that
  // port 0 is never a closure port (the forest's tree edges come first).
  // Cables first: their end nodes' blocks must exist before ports hand them out.
  for (auto& c : model->cables) c->declare(model->blocks);
  model->forest = build_forest(*model);  // once: the solver and the results read this one
  const SpanningForest& forest = model->forest;
  std::vector<std::vector<int>> links_of(model->nodes.size());
  for (std::size_t i = 0; i < model->nodes.size(); ++i) {
    if (forest.parent_link[i] >= 0) links_of[i].push_back(forest.parent_link[i]);
  }
  for (std::size_t l = 0; l < model->links.size(); ++l)
    for (NodeElement* n : {model->links[l].start, model->links[l].end}) {
      const int i = node_index(*model, n);
      if (forest.parent_link[i] != static_cast<int>(l)) links_of[i].push_back(static_cast<int>(l));
    }
  for (std::size_t i = 0; i < model->nodes.size(); ++i) {
    NodeElement* n = model->nodes[i].get();
    const int k = static_cast<int>(links_of[i].size());
    if (k < n->min_ports() || k > n->max_ports()) {
      std::ostringstream m;
      m << "node \"" << n->id() << "\" of type \"" << n->type() << "\" has " << k << " cable end"
        << (k == 1 ? "" : "s") << " attached; it takes ";
      if (n->min_ports() == n->max_ports())
        m << "exactly " << n->min_ports();
      else
        m << n->min_ports() << " to " << n->max_ports();
      diag.add(node_pointer[n->id()], m.str());
    }
    std::map<int, std::string> taken;  // attachment index -> the cable end's pointer
    for (int l : links_of[i]) {
      CableLink& link = model->links[l];
      const bool at_start = link.start == n;
      const AttachmentKeys& keys = attachment_keys[link_cable[l]];
      const std::string key = at_start ? "from_point" : "to_point";
      const std::string where = keys.cable_pointer + "/" + key;
      const int attachment = bind_attachment(*n, at_start ? keys.from : keys.to, where, diag);
      if (attachment >= 0 && !n->attachment_points().empty()) {
        auto [it, fresh] = taken.emplace(attachment, where);
        if (!fresh)
          diag.add(where, "attachment point \"" + n->attachment_points()[attachment] + "\" of node \"" +
                              n->id() + "\" already holds the cable end at " + it->second +
                              "; each takes one cable end");
      }
      (at_start ? link.start_port : link.end_port) = static_cast<int>(n->ports().size());
      CablePort port = link.cable->port(at_start ? CableEnd::kStart : CableEnd::kEnd);
      port.attachment = std::max(attachment, 0);
      n->attach(port);
    }
  }
  for (const auto& comp : forest.unreached_components) {
    std::string names;
    for (int i : comp) names += (names.empty() ? "\"" : ", \"") + model->nodes[i]->id() + "\"";
    diag.add(node_pointer[model->nodes[comp.front()]->id()],
             "nodes " + names +
                 " are not connected to any ship or anchor; every part of the network needs a "
                 "prescribed-motion node");
  }
  if (!diag.ok()) return nullptr;

  // Each cable that closes a loop replaces the velocity condition at its end node by
  // the geometric closure of the loop in the steady problem.
  for (int l : forest.closing_links) {
    std::unique_ptr<ClosurePath> closure = loop_closure(*model, forest, l);
    const CableLink& link = model->links[l];
    link.end->ports_mutable()[link.end_port].closure = closure.get();
    model->closures.push_back(std::move(closure));
  }
  check_steady_feasibility(*model, forest, diag);
  if (!diag.ok()) return nullptr;

  for (auto& n : model->nodes) n->declare(model->blocks);

  // Exactly as many equations as unknowns (model.md 3.5).
  std::map<const Element*, std::pair<int, int>> counts;
  int unknowns = 0, equations = 0;
  for (const auto& u : model->blocks.unknowns()) {
    counts[u.owner].first += u.size();
    unknowns += u.size();
  }
  for (const auto& e : model->blocks.equations()) {
    counts[e.owner].second += e.size();
    equations += e.size();
  }
  if (unknowns != equations) {
    std::ostringstream m;
    m << "the system has " << unknowns << " unknowns but " << equations << " equations:";
    for (const Element* e : model->elements())
      m << " " << e->type() << " '" << e->id() << "' " << counts[e].first << "/" << counts[e].second << ";";
    diag.add("", m.str() + " (unknowns/equations per element)");
    return nullptr;
  }
  return model;
}

}  // namespace cablenet
