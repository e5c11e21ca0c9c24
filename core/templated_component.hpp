#pragma once
// One templated force functor behind a component interface's two virtual overloads, double and
// dual (the body components of elements/vehicle6dof/body_component.hpp and
// elements/point_body/point_body_component.hpp): the functor is written once, so the value and
// the exact Jacobian cannot disagree. The interface names what its overloads take:
//   template <class S> using Level = ...;   what the component sees at one time level
//   template <class S> using Out = ...;     where it adds its force
//   using DualScalar = Dual<N>;             the scalar of the Jacobian evaluation
#include <memory>
#include <optional>
#include <utility>

namespace cablenet {

/// The first of a body's components' steady_depth_hint()s (NodeElement::steady_depth_hint).
template <class Components>
std::optional<double> first_depth_hint(const Components& components) {
  for (const auto& c : components)
    if (std::optional<double> hint = c->steady_depth_hint()) return hint;
  return std::nullopt;
}

template <class Interface, class F>
class TemplatedComponent final : public Interface {
 public:
  using D = typename Interface::DualScalar;
  explicit TemplatedComponent(F f) : f_(std::move(f)) {}
  void add(const typename Interface::template Level<double>& body,
           typename Interface::template Out<double> f) const override {
    f_(body, f);
  }
  void add(const typename Interface::template Level<D>& body,
           typename Interface::template Out<D> f) const override {
    f_(body, f);
  }
  bool reads_depth() const override { return f_.reads_depth(); }
  /// F's `steady_depth_hint()` when it has one (a depth controller's commanded depth).
  std::optional<double> steady_depth_hint() const override {
    if constexpr (requires { f_.steady_depth_hint(); })
      return f_.steady_depth_hint();
    else
      return std::nullopt;
  }

 private:
  F f_;
};

}  // namespace cablenet
