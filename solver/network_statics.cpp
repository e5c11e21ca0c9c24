#include "solver/network_statics.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>

#include "solver/steady_start.hpp"

namespace cablenet {

namespace {

constexpr int kMaxStaticsIterations = 200;
constexpr double kStaticsTolerance = 1e-10;  ///< force imbalance / force scale of every core node
constexpr double kMaxMoveFraction =
    0.5;                             ///< a Newton step moves a node at most this part of its shortest cable
constexpr int kMaxDepthPasses = 30;  ///< tree guesses in a sheared current (M36)
constexpr double kGuessDepthTolerance = 1e-6;  ///< [m] depth change at which the guess's passes stop

std::string cable_name(const CableBase& c) { return "cable '" + c.id() + "' (" + c.where() + ")"; }
std::string node_name(const NodeElement& n) {
  return std::string(n.type()) + " '" + n.id() + "' (" + n.where() + ")";
}

/// One cable of the core: both its ends are core nodes or prescribed nodes.
struct CoreCable {
  int link = -1;
  int start = -1, end = -1;  ///< node indices
  Eigen::Vector3d U = Eigen::Vector3d::Zero();
  double start_depth = 0.0;  ///< where the span was last shot from (the current there, M34)
  std::optional<SteadySpan> span;
};

class NetworkStatics {
 public:
  NetworkStatics(Model& model, double t0)
      : model_(model), forest_(model.forest), t0_(t0), n_(static_cast<int>(model.nodes.size())) {}

  /// Steps 1-2 of docs/model.md 5.1: the tree guess of every cable from the leaves (as for a
  /// tow), node positions along the forest, and which nodes and cables form the core.
  void tree_guess(const DofMap& dofs, Eigen::VectorXd& x) {
    const auto& offsets = dofs.unknown_offsets();
    std::vector<Eigen::Vector3d> child_pull(n_, Eigen::Vector3d::Zero());
    on_parent_.assign(n_, Eigen::Vector3d::Zero());
    for (int i = 0; i < n_; ++i) model_.nodes[i]->guess(velocity(i), x.data(), offsets);
    // Leaves first: every non-root node needs its parent cable to balance its own load
    // and the pull of the cables it carries.
    for (auto it = forest_.order.rbegin(); it != forest_.order.rend(); ++it) {
      const int i = *it;
      const int l = forest_.parent_link[i];
      if (l < 0) continue;
      const CableLink& link = model_.links[l];
      const NodeElement* node = model_.nodes[i].get();
      const Eigen::Vector3d U = velocity(i);
      const CableEnd from = link.end == node ? CableEnd::kEnd : CableEnd::kStart;
      // The depth of the node's attachment at the last placement (M36; the caller repeats
      // the guess in a sheared current until the depths settle).
      const double depth = node->port_position(from == CableEnd::kEnd ? link.end_port : link.start_port).z();
      const Eigen::Vector3d needed =
          -(node->steady_external_force(through_water(U, node->position().z())) + child_pull[i]);
      on_parent_[i] = link.cable->guess_from(from, needed, U, depth, x.data(), offsets);
      child_pull[parent(i)] += on_parent_[i];
    }
    place_nodes(model_, StateView(offsets, x.data(), x.data()), t0_);
    classify();
  }

  bool has_core() const { return !cables_.empty(); }
  int core_nodes() const { return static_cast<int>(core_.size()); }
  int core_cables() const { return static_cast<int>(cables_.size()); }

  /// Steps 3-4: Newton on the core nodes' positions (M32) from the tree guess shifted by the
  /// harmonic placement between the fixed points. Writes the core cables' unknowns.
  NetworkStaticsReport solve(const DofMap& dofs, Eigen::VectorXd& x) {
    NetworkStaticsReport report;
    report.core_nodes = core_nodes();
    report.core_cables = core_cables();
    Eigen::VectorXd X = initial_positions();
    Eigen::VectorXd R;
    std::string why;
    if (!evaluate(X, R, &why)) {
      // Spans that cannot reach between the first placement (heads of a spread all behind the
      // ship, a separation rope between them with no chord): place the core as taut strings
      // under its loads instead (M41) and shoot the spans from there.
      const std::string first_slack = slack_;
      std::string why_taut;
      bool placed = false;
      if (core_nodes() > 0) {
        slack_.clear();
        X = taut_positions(X);
        placed = evaluate(X, R, &why_taut);
      }
      if (!placed) {
        report.converged = false;
        report.failure =
            "at the first placement of the core nodes, " + why +
            (why_taut.empty() ? "" : "; placed again as taut strings under their loads, " + why_taut);
        report.slack = first_slack.empty() ? slack_ : first_slack;
        return report;
      }
    }
    double merit = scaled_merit(R);
    for (int it = 0;; ++it) {
      report.iterations = it;
      report.residual = scaled_max(R);
      if (report.residual < kStaticsTolerance) break;
      if (it == kMaxStaticsIterations) {
        report.converged = false;
        report.failure = "the core nodes found no force balance in " + std::to_string(it) +
                         " iterations; largest imbalance at " + worst_node(R);
        break;
      }
      Eigen::VectorXd step = newton_step(R);
      limit_step(step);
      bool improved = false;
      double lambda = 1.0;
      for (int ls = 0; ls < 30 && !improved; ++ls, lambda *= 0.5) {
        const Eigen::VectorXd trial = X + lambda * step;
        Eigen::VectorXd r;
        const std::vector<std::optional<SteadySpan>> kept = spans();
        if (evaluate(trial, r, &why) && scaled_merit(r) < merit) {
          X = trial;
          R = r;
          merit = scaled_merit(r);
          improved = true;
        } else {
          restore(kept);
        }
      }
      if (!improved) {
        report.converged = false;
        report.residual = scaled_max(R);
        report.failure = "the core nodes' force balance stalled after " + std::to_string(it) +
                         " iterations; largest imbalance at " + worst_node(R) +
                         (why.empty() ? "" : "; " + why);
        break;
      }
    }
    // Write what was found (the best positions even when not converged: the full Newton
    // solve may still get there).
    const auto& offsets = dofs.unknown_offsets();
    for (const CoreCable& c : cables_)
      if (c.span)
        model_.links[c.link].cable->write_span(c.span->start_force, c.U, c.start_depth, x.data(), offsets);
    place_nodes(model_, StateView(offsets, x.data(), x.data()), t0_);
    if (report.converged) report.above_surface = buoyant_node_above_surface(model_);
    return report;
  }

 private:
  Eigen::Vector3d velocity(int i) const { return model_.nodes[forest_.root[i]]->steady_velocity(); }
  /// The velocity U through the water at depth z: U minus the current there (M34).
  Eigen::Vector3d through_water(const Eigen::Vector3d& U, double z) const {
    return U - model_.env.current.at_depth(z);
  }
  int parent(int i) const {
    const CableLink& link = model_.links[forest_.parent_link[i]];
    return node_index(model_, link.end == model_.nodes[i].get() ? link.start : link.end);
  }
  bool prescribed(int i) const { return model_.nodes[i]->prescribed(); }

  /// Core nodes: free nodes on a path between two fixed points or on a loop, i.e. those
  /// whose forest subtree holds an end of a loop-closing cable. Everything else hangs from
  /// one node and only pulls on it (on_parent_).
  void classify() {
    std::vector<bool> marked(n_, false);
    for (int l : forest_.closing_links)
      for (NodeElement* e : {model_.links[l].start, model_.links[l].end})
        marked[node_index(model_, e)] = true;
    for (auto it = forest_.order.rbegin(); it != forest_.order.rend(); ++it)
      if (marked[*it] && forest_.parent_link[*it] >= 0) marked[parent(*it)] = true;
    core_index_.assign(n_, -1);
    for (int i : forest_.order)
      if (marked[i] && !prescribed(i)) {
        core_index_[i] = static_cast<int>(core_.size());
        core_.push_back(i);
      }
    pendant_pull_.assign(n_, Eigen::Vector3d::Zero());
    for (int i = 0; i < n_; ++i)
      if (!prescribed(i) && core_index_[i] < 0 && forest_.parent_link[i] >= 0)
        pendant_pull_[parent(i)] += on_parent_[i];
    for (std::size_t l = 0; l < model_.links.size(); ++l) {
      const int a = node_index(model_, model_.links[l].start), b = node_index(model_, model_.links[l].end);
      const bool in_a = prescribed(a) || core_index_[a] >= 0, in_b = prescribed(b) || core_index_[b] >= 0;
      if (!in_a || !in_b) continue;
      CoreCable c;
      c.link = static_cast<int>(l);
      c.start = a;
      c.end = b;
      c.U = velocity(a);
      cables_.push_back(c);
    }
    offsets_.resize(n_);
    scale_.assign(core_.size(), 1000.0);
    for (int i : core_) {
      const NodeElement& node = *model_.nodes[i];
      for (std::size_t p = 0; p < node.ports().size(); ++p)
        offsets_[i].push_back(node.port_position(static_cast<int>(p)) - node.position());
      double& s = scale_[core_index_[i]];
      s = std::max(
          s, (node.steady_external_force(through_water(velocity(i), node.position().z())) + pendant_pull_[i])
                 .norm());
    }
    for (const CoreCable& c : cables_) {
      const double w = model_.links[c.link].cable->tension_scale();
      for (int i : {c.start, c.end})
        if (core_index_[i] >= 0) scale_[core_index_[i]] = std::max(scale_[core_index_[i]], w);
    }
  }

  /// The tree guess shifted by the harmonic placement of the core between its fixed points
  /// (weights 1/L): a node between two anchors starts between them, a body towed by two
  /// ships starts behind both; a core with one fixed point keeps the tree guess.
  Eigen::VectorXd initial_positions() const {
    const int m = core_nodes();
    Eigen::VectorXd X(3 * m);
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 3);
    for (const CoreCable& c : cables_) {
      const double weight = 1.0 / model_.links[c.link].cable->length();
      const int a = core_index_[c.start], b = core_index_[c.end];
      for (auto [i, j, other] : {std::tuple{a, b, c.end}, std::tuple{b, a, c.start}}) {
        if (i < 0) continue;
        entries.emplace_back(i, i, weight);
        if (j >= 0)
          entries.emplace_back(i, j, -weight);
        else
          rhs.row(i) += weight * model_.nodes[other]->prescribed_position(t0_).transpose();
      }
    }
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    const Eigen::MatrixXd H = ldlt.solve(rhs);
    for (int k = 0; k < m; ++k) {
      const int i = core_[k];
      const Eigen::Vector3d root = model_.nodes[forest_.root[i]]->prescribed_position(t0_);
      const Eigen::Vector3d harmonic =
          ldlt.info() == Eigen::Success ? Eigen::Vector3d(H.row(k).transpose()) : root;
      X.segment<3>(3 * k) = model_.nodes[i]->position() + (harmonic - root);
    }
    return X;
  }

  /// The core as strings of 0.98 of their cables' lengths, taut under each core node's load
  /// (M41): dynamic relaxation from X0 (explicit pseudo-time steps with masses that keep them
  /// stable and damping that removes the motion), which needs no Jacobian and passes through
  /// slack strings, so it starts from any placement, coincident nodes included.
  Eigen::VectorXd taut_positions(const Eigen::VectorXd& X0) const {
    constexpr double kRestFraction = 0.98;  ///< a cable's chord is shorter than it: drag bows it
    constexpr double kStretch = 0.01;  ///< a string stretches this part of its length under the largest load
    constexpr double kTolerance = 1e-6;  ///< largest imbalance / largest load at which it stops
    constexpr int kMaxSteps = 200000;
    constexpr double kDamping = 0.9;  ///< of the velocity kept per step
    const int m = core_nodes();
    const double load = *std::max_element(scale_.begin(), scale_.end());
    std::vector<double> stiffness;
    Eigen::VectorXd mass = Eigen::VectorXd::Zero(m);
    for (const CoreCable& c : cables_) {
      const double L = model_.links[c.link].cable->length();
      stiffness.push_back(load / (kStretch * L));
      for (int i : {c.start, c.end})
        if (core_index_[i] >= 0) mass[core_index_[i]] += 2.0 * stiffness.back();  // stable at unit steps
    }
    Eigen::VectorXd X = X0, V = Eigen::VectorXd::Zero(3 * m), F(3 * m);
    // A string between coincident ends has no direction: nudge each node off the others.
    for (int k = 0; k < m; ++k) X[3 * k + 1] += 1e-3 * (k + 1);
    for (int step = 0; step < kMaxSteps; ++step) {
      for (int k = 0; k < m; ++k) {
        const int i = core_[k];
        F.segment<3>(3 * k) =
            model_.nodes[i]->steady_external_force(through_water(velocity(i), X[3 * k + 2])) +
            pendant_pull_[i];
      }
      for (std::size_t n = 0; n < cables_.size(); ++n) {
        const CoreCable& c = cables_[n];
        const CableLink& link = model_.links[c.link];
        const Eigen::Vector3d chord =
            attachment(X, c.end, link.end_port) - attachment(X, c.start, link.start_port);
        const double length = chord.norm();
        const double rest = kRestFraction * link.cable->length();
        if (!(length > rest)) continue;
        const Eigen::Vector3d pull = stiffness[n] * (length - rest) / length * chord;
        if (core_index_[c.start] >= 0) F.segment<3>(3 * core_index_[c.start]) += pull;
        if (core_index_[c.end] >= 0) F.segment<3>(3 * core_index_[c.end]) -= pull;
      }
      if (F.cwiseAbs().maxCoeff() < kTolerance * load) break;
      for (int k = 0; k < m; ++k)
        V.segment<3>(3 * k) = kDamping * V.segment<3>(3 * k) + F.segment<3>(3 * k) / mass[k];
      X += V;
    }
    return X;
  }

  Eigen::Vector3d attachment(const Eigen::VectorXd& X, int node, int port) const {
    if (core_index_[node] < 0) return model_.nodes[node]->prescribed_position(t0_);
    return Eigen::Vector3d(X.segment<3>(3 * core_index_[node])) + offsets_[node][port];
  }

  /// Force imbalance of every core node (M32) at positions X; false (with why) when a span
  /// has no steady shape there.
  bool evaluate(const Eigen::VectorXd& X, Eigen::VectorXd& R, std::string* why) {
    R = Eigen::VectorXd::Zero(X.size());
    for (int k = 0; k < core_nodes(); ++k) {
      const int i = core_[k];
      const double z = X[3 * k + 2];
      R.segment<3>(3 * k) =
          model_.nodes[i]->steady_external_force(through_water(velocity(i), z)) + pendant_pull_[i];
    }
    for (CoreCable& c : cables_) {
      const CableLink& link = model_.links[c.link];
      const Eigen::Vector3d start = attachment(X, c.start, link.start_port);
      const Eigen::Vector3d chord = attachment(X, c.end, link.end_port) - start;
      std::string reason;
      const Eigen::Vector3d* hint = c.span ? &c.span->start_force : nullptr;
      std::optional<SteadySpan> span = link.cable->steady_span(chord, c.U, start.z(), hint, &reason);
      if (!span && hint) span = link.cable->steady_span(chord, c.U, start.z(), nullptr, &reason);
      c.start_depth = start.z();
      if (!span) {
        if (reason.rfind(kSlackSpan, 0) == 0)
          slack_ = cable_name(*link.cable) + ": " + reason.substr(std::strlen(kSlackSpan));
        if (why) *why = cable_name(*link.cable) + ": " + reason;
        return false;
      }
      c.span = span;
      // The cable pulls on what is at its start with +T t, at its end with -T t (M20).
      if (core_index_[c.start] >= 0) R.segment<3>(3 * core_index_[c.start]) += span->start_force;
      if (core_index_[c.end] >= 0) R.segment<3>(3 * core_index_[c.end]) -= span->end_force;
    }
    return true;
  }

  /// Newton step from the spans' stiffnesses (d force / d chord, chord = end - start).
  Eigen::VectorXd newton_step(const Eigen::VectorXd& R) const {
    const int m = core_nodes();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3 * m, 3 * m);
    for (const CoreCable& c : cables_) {
      const int a = core_index_[c.start], b = core_index_[c.end];
      const Eigen::Matrix3d& S0 = c.span->start_stiffness;
      const Eigen::Matrix3d& SL = c.span->end_stiffness;
      if (a >= 0) {
        J.block<3, 3>(3 * a, 3 * a) -= S0;
        if (b >= 0) J.block<3, 3>(3 * a, 3 * b) += S0;
      }
      if (b >= 0) {
        J.block<3, 3>(3 * b, 3 * b) -= SL;
        if (a >= 0) J.block<3, 3>(3 * b, 3 * a) += SL;
      }
    }
    return Eigen::FullPivLU<Eigen::MatrixXd>(J).solve(-R);
  }

  void limit_step(Eigen::VectorXd& step) const {
    double factor = 1.0;
    for (const CoreCable& c : cables_) {
      const double reach = kMaxMoveFraction * model_.links[c.link].cable->length();
      for (int i : {c.start, c.end})
        if (core_index_[i] >= 0) {
          const double move = step.segment<3>(3 * core_index_[i]).norm();
          if (move > reach) factor = std::min(factor, reach / move);
        }
    }
    if (std::isfinite(factor)) step *= factor;
  }

  double scaled_merit(const Eigen::VectorXd& R) const {
    double sum = 0.0;
    for (int k = 0; k < core_nodes(); ++k) sum += R.segment<3>(3 * k).squaredNorm() / (scale_[k] * scale_[k]);
    return sum;
  }
  double scaled_max(const Eigen::VectorXd& R) const {
    double worst = 0.0;
    for (int k = 0; k < core_nodes(); ++k) worst = std::max(worst, R.segment<3>(3 * k).norm() / scale_[k]);
    return worst;
  }
  std::string worst_node(const Eigen::VectorXd& R) const {
    int worst = 0;
    for (int k = 1; k < core_nodes(); ++k)
      if (R.segment<3>(3 * k).norm() / scale_[k] > R.segment<3>(3 * worst).norm() / scale_[worst]) worst = k;
    std::ostringstream m;
    m << node_name(*model_.nodes[core_[worst]]) << " (" << R.segment<3>(3 * worst).norm() << " N)";
    return m.str();
  }
  std::vector<std::optional<SteadySpan>> spans() const {
    std::vector<std::optional<SteadySpan>> out;
    for (const CoreCable& c : cables_) out.push_back(c.span);
    return out;
  }
  void restore(const std::vector<std::optional<SteadySpan>>& kept) {
    for (std::size_t k = 0; k < cables_.size(); ++k) cables_[k].span = kept[k];
  }

  Model& model_;
  const SpanningForest& forest_;
  double t0_;
  int n_;
  std::vector<Eigen::Vector3d> on_parent_;  ///< per node: its parent cable's pull on the parent (tree guess)
  std::vector<Eigen::Vector3d> pendant_pull_;  ///< per node: pull of the parts hanging from it
  std::vector<int> core_;                      ///< core node indices
  std::vector<int> core_index_;                ///< per node: index in core_ or -1
  std::vector<CoreCable> cables_;
  std::vector<std::vector<Eigen::Vector3d>> offsets_;  ///< per core node and port: attachment - position
  std::vector<double> scale_;                          ///< per core node: force scale [N]
  std::string slack_;                                  ///< the last span found slack, named
};

}  // namespace

std::string buoyant_node_above_surface(const Model& model) {
  for (const auto& n : model.nodes) {
    // Buoyancy at rest: drag in a horizontal tow has no vertical part.
    const double lift = -n->steady_external_force(Eigen::Vector3d::Zero()).z();
    if (n->prescribed() || !(lift > 0.0) || !(n->position().z() < 0.0)) continue;
    std::ostringstream m;
    m << node_name(*n) << " would float " << -n->position().z()
      << " m above the surface in the steady state (its "
      << "net buoyancy " << lift << " N pulls its cables up until they hold it there); the model has no free "
      << "surface: shorten its lines, reduce its buoyancy or anchor it deeper";
    return m.str();
  }
  return "";
}

NetworkStaticsReport guess_steady_state(Model& model, const DofMap& dofs, Eigen::VectorXd& x, double t0) {
  auto statics = std::make_unique<NetworkStatics>(model, t0);
  statics->tree_guess(dofs, x);
  if (model.env.current.sheared()) {
    // The tree guess reads the current at each node's depth from the last placement (M36):
    // repeat it until the depths settle (the full steady solve iterates the same way).
    for (int pass = 0; pass < kMaxDepthPasses; ++pass) {
      std::vector<double> before;
      for (const auto& n : model.nodes) before.push_back(n->position().z());
      statics = std::make_unique<NetworkStatics>(model, t0);
      statics->tree_guess(dofs, x);
      double change = 0.0;
      for (std::size_t i = 0; i < model.nodes.size(); ++i)
        change = std::max(change, std::abs(model.nodes[i]->position().z() - before[i]));
      if (change < kGuessDepthTolerance) break;
    }
  }
  if (!statics->has_core()) return {};
  return statics->solve(dofs, x);
}

}  // namespace cablenet
