#pragma once
// One templated force functor behind a component interface's two virtual overloads, double and
// dual (the body components of elements/vehicle6dof/body_component.hpp and
// elements/point_body/point_body_component.hpp): the functor is written once, so the value and
// the exact Jacobian cannot disagree. The interface names what its overloads take:
//   template <class S> using Level = ...;   what the component sees at one time level
//   template <class S> using Out = ...;     where it adds its force
//   using DualScalar = Dual<N>;             the scalar of the Jacobian evaluation
#include <memory>
#include <utility>

namespace cablenet {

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

 private:
  F f_;
};

}  // namespace cablenet
