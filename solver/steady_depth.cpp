#include "solver/steady_depth.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace cablenet {

const Eigen::VectorXd& DepthNewton::next(const Eigen::VectorXd& g,
                                         const std::function<Eigen::MatrixXd()>& sensitivity) {
  const double gap = g.size() ? g.cwiseAbs().maxCoeff() : 0.0;
  // A trial whose gap grew is halved back towards the point it was taken from: the Newton
  // step of a saturating controller overshoots where its gain is flat (docs/model.md 5.2).
  if (have_base_ && !(gap < base_gap_) && halvings_ < kMaxHalvings) {
    fraction_ *= 0.5;
    ++halvings_;
    d_ = base_ + fraction_ * step_;
    return d_;
  }
  base_ = d_;
  base_gap_ = gap;
  have_base_ = true;
  halvings_ = 0;
  fraction_ = 1.0;
  // (dD/dd - I) step = -g; a singular loop (D following d one for one) takes the fixed
  // point's step instead.
  const Eigen::MatrixXd slope = sensitivity() - Eigen::MatrixXd::Identity(g.size(), g.size());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(slope);
  step_ = lu.solve(-g);
  if (!step_.allFinite() || !(std::abs(lu.determinant()) > 0.0)) step_ = g;
  const double largest = step_.cwiseAbs().maxCoeff();
  if (largest > kMaxStep) step_ *= kMaxStep / largest;
  d_ = base_ + step_;
  return d_;
}

namespace {

Eigen::VectorXd placed_depths(const std::vector<NodeElement*>& bodies) {
  Eigen::VectorXd z(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) z[i] = bodies[i]->position().z();
  return z;
}

std::vector<NodeElement*> depth_readers(Model& model) {
  std::vector<NodeElement*> bodies;
  for (auto& n : model.nodes)
    if (n->reads_depth()) bodies.push_back(n.get());
  return bodies;
}

}  // namespace

SteadyDepths::SteadyDepths(Model& model) : bodies_(depth_readers(model)) {
  for (NodeElement* b : bodies_)
    if (const std::optional<double> hint = b->steady_depth_hint()) b->assume_steady_depth(*hint);
}

void SteadyDepths::start() {
  Eigen::VectorXd d(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    d[i] = bodies_[i]->steady_depth_hint().value_or(bodies_[i]->position().z());
    bodies_[i]->assume_steady_depth(d[i]);
  }
  newton_ = DepthNewton(d);
}

Eigen::VectorXd SteadyDepths::placed() const { return placed_depths(bodies_); }

double SteadyDepths::mismatch() const {
  return bodies_.empty() ? 0.0 : (placed() - newton_.assumed()).cwiseAbs().maxCoeff();
}

void SteadyDepths::update(const std::function<Eigen::MatrixXd()>& sensitivity) {
  const Eigen::VectorXd& d = newton_.next(placed() - newton_.assumed(), sensitivity);
  for (std::size_t i = 0; i < bodies_.size(); ++i) bodies_[i]->assume_steady_depth(d[i]);
}

std::string SteadyDepths::describe() const {
  // The worst few bodies: a spread has hundreds of birds.
  constexpr std::size_t kNamed = 3;
  const Eigen::VectorXd gap = (placed() - newton_.assumed()).cwiseAbs();
  std::vector<std::size_t> order(bodies_.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gap[a] > gap[b]; });
  std::ostringstream m;
  for (std::size_t k = 0; k < std::min(kNamed, order.size()); ++k) {
    const std::size_t i = order[k];
    m << (k ? "; " : "") << "body '" << bodies_[i]->id() << "' (" << bodies_[i]->where() << "): assumed "
      << newton_.assumed()[i] << " m, placed " << bodies_[i]->position().z() << " m";
  }
  if (order.size() > kNamed) m << "; and " << order.size() - kNamed << " more bodies that read their depth";
  return m.str();
}

}  // namespace cablenet
