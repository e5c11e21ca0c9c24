#include "solver/steady_depth.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cablenet {

double DepthRoot::next(double g) {
  const double d = d_;
  if (g == 0.0) return d;
  // The bracket: g falls with d for a depth-keeping controller, so g > 0 marks a depth above
  // the root; a point replaces the end of its sign.
  const int side = g > 0.0 ? 1 : -1;
  if (side > 0) {
    lo_ = d;
    g_lo_ = g;
    have_lo_ = true;
  } else {
    hi_ = d;
    g_hi_ = g;
    have_hi_ = true;
  }
  double candidate = d + kFirstStep * g;
  const bool secant_ok = have_prev_ && g != g_prev_ && d != d_prev_;
  const double secant = secant_ok ? d - g * (d - d_prev_) / (g - g_prev_) : candidate;
  if (have_lo_ && have_hi_) {
    const double a = std::min(lo_, hi_), b = std::max(lo_, hi_);
    if (secant_ok && secant > a && secant < b) {
      candidate = secant;
    } else {
      // Illinois: the end kept twice in a row has its g halved, so the false position moves.
      if (side == last_side_) {
        if (side > 0)
          g_hi_ *= 0.5;
        else
          g_lo_ *= 0.5;
      }
      candidate = (lo_ * g_hi_ - hi_ * g_lo_) / (g_hi_ - g_lo_);
    }
  } else if (secant_ok && (g - g_prev_) / (d - d_prev_) < 0.0) {
    candidate = secant;  // towards the root while no sign change was seen yet
  }
  last_side_ = side;
  d_prev_ = d;
  g_prev_ = g;
  have_prev_ = true;
  d_ = candidate;
  return d_;
}

SteadyDepths::SteadyDepths(Model& model) {
  for (auto& n : model.nodes)
    if (n->reads_depth()) {
      bodies_.push_back(n.get());
      roots_.emplace_back(n->position().z());
      n->assume_steady_depth(n->position().z());
    }
}

double SteadyDepths::mismatch() const {
  double worst = 0.0;
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    worst = std::max(worst, std::abs(bodies_[i]->position().z() - roots_[i].assumed()));
  return worst;
}

void SteadyDepths::update() {
  // One root per body: the others' depths enter its g through the cables as they change.
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    bodies_[i]->assume_steady_depth(roots_[i].next(bodies_[i]->position().z() - roots_[i].assumed()));
}

std::string SteadyDepths::describe() const {
  std::ostringstream m;
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    m << (i ? "; " : "") << "body '" << bodies_[i]->id() << "' (" << bodies_[i]->where() << "): assumed "
      << roots_[i].assumed() << " m, placed " << bodies_[i]->position().z() << " m";
  return m.str();
}

}  // namespace cablenet
