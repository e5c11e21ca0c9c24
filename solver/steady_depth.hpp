#pragma once
// The steady depths of bodies whose forces read their own depth (NodeElement::reads_depth, a
// depth-keeping fin, a bird; docs/model.md 5.2). A steady state has no time levels and a body's
// depth is set by the cable shape, not by its own unknowns, so its steady equations read an
// assumed depth d, and the steady solve iterates d to the depths D(d) the bodies are then placed
// at. The plain fixed point d <- D(d) diverges where the loop slope exceeds 1 (about 53 for the
// example towfish), and one secant iteration per body fails where bodies are coupled (the birds
// of one streamer: each moves the depth of every bird behind it), so this is Newton's method on
// g(d) = D(d) - d for all bodies at once, with the loop's Jacobian dD/dd from the steady solve's
// own linearisation (Simulation::depth_sensitivity), and halved steps while the gap grows.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace cablenet {

/// Newton's method with backtracking on g(d) = D(d) - d, d a vector of assumed depths; the
/// caller evaluates D (a steady solve) between calls.
class DepthNewton {
 public:
  explicit DepthNewton(Eigen::VectorXd d0) : d_(std::move(d0)) {}
  const Eigen::VectorXd& assumed() const { return d_; }
  /// The next assumed depths from the gap g at the current ones; `sensitivity()` returns dD/dd
  /// there and is asked only when a new Newton step is taken (not while a step is halved).
  const Eigen::VectorXd& next(const Eigen::VectorXd& g, const std::function<Eigen::MatrixXd()>& sensitivity);

  /// A Newton step moves no depth by more than this [m]: a first guess reading a saturated
  /// controller may put the linearisation far from the root.
  static constexpr double kMaxStep = 20.0;
  /// Halvings of one step before it is taken whatever its gap (the pass limit then ends it).
  static constexpr int kMaxHalvings = 8;

 private:
  Eigen::VectorXd d_;
  bool have_base_ = false;
  Eigen::VectorXd base_, step_;  ///< the last point a step was taken from, and that step
  double base_gap_ = 0.0;        ///< max |g| there
  double fraction_ = 1.0;        ///< of step_ in the current trial
  int halvings_ = 0;
};

class SteadyDepths {
 public:
  /// Collects the bodies that read their depth; those with a steady_depth_hint() (a commanded
  /// depth) assume it, so that the first guess reads their controllers in their linear range.
  explicit SteadyDepths(Model& model);
  /// After the first guess: the others assume the depth it placed them at; the iteration
  /// starts from these assumed depths.
  void start();
  bool empty() const { return bodies_.empty(); }
  const std::vector<NodeElement*>& bodies() const { return bodies_; }
  /// The bodies' placed depths [m], in bodies() order.
  Eigen::VectorXd placed() const;
  /// After a solve and placement: the largest |placed - assumed| [m] (0 without such bodies).
  double mismatch() const;
  /// The next assumed depths, given to the bodies; `sensitivity` as for DepthNewton::next.
  void update(const std::function<Eigen::MatrixXd()>& sensitivity);
  /// "body 'towfish' (/nodes/3): assumed 31.2 m, placed 29.8 m" for the worst bodies, for a
  /// failure message.
  std::string describe() const;

 private:
  std::vector<NodeElement*> bodies_;
  DepthNewton newton_{Eigen::VectorXd()};
};

}  // namespace cablenet
