#pragma once
// The steady depths of bodies whose forces read their own depth (NodeElement::reads_depth, a
// depth-keeping fin; docs/model.md 5.2). A steady state has no time levels and the body's depth
// is set by the cable shape, not by its own unknowns, so its steady equations read an assumed
// depth d, and the steady solve iterates d to the depth D(d) the body is then placed at. The
// plain fixed point d <- D(d) diverges where |dD/dd| > 1 (about 9 for a PD fin behind the
// paper's 20 m secondary, over 100 for a stiff one): this is a safeguarded secant iteration on
// g(d) = D(d) - d, one per body, instead.
#include <string>
#include <vector>

#include "core/model.hpp"

namespace cablenet {

/// Root of one body's g(d) = D(d) - d: secant steps, kept inside the bracket once g has changed
/// sign (regula falsi with the Illinois modification there), so a saturating controller, whose g
/// is flat far from the root and steep near it, converges too.
class DepthRoot {
 public:
  explicit DepthRoot(double d0) : d_(d0) {}
  double assumed() const { return d_; }
  /// The next assumed depth from g at the current one.
  double next(double g);

  /// Without a sign change or a usable slope, the step is this fraction of g (the fixed point's
  /// step, relaxed): a loop slope dD/dd down to -9 then does not overshoot the root.
  static constexpr double kFirstStep = 0.1;

 private:
  double d_;
  bool have_prev_ = false;
  double d_prev_ = 0.0, g_prev_ = 0.0;
  bool have_lo_ = false, have_hi_ = false;  ///< lo: a depth with g > 0 (root deeper), hi: g < 0
  double lo_ = 0.0, g_lo_ = 0.0, hi_ = 0.0, g_hi_ = 0.0;
  int last_side_ = 0;  ///< +1: the last point replaced lo, -1: hi (Illinois)
};

class SteadyDepths {
 public:
  /// Collects the bodies that read their depth and has each assume its placed depth.
  explicit SteadyDepths(Model& model);
  bool empty() const { return bodies_.empty(); }
  /// After a solve and placement: the largest |placed - assumed| [m] (0 without such bodies).
  double mismatch() const;
  /// The next assumed depths, given to the bodies.
  void update();
  /// "body 'towfish' (/nodes/3): assumed 31.2 m, placed 29.8 m", for a failure message.
  std::string describe() const;

 private:
  std::vector<NodeElement*> bodies_;
  std::vector<DepthRoot> roots_;
};

}  // namespace cablenet
