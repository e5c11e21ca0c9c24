#pragma once
// A three-vector over any scalar (double or Dual<W>), small enough that residual
// kernels can build one on the stack. Eigen is used for plain-double geometry.
#include <Eigen/Core>
#include <array>

namespace cablenet {

template <class S>
struct V3 {
  S x{}, y{}, z{};
  S& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  const S& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

template <class S>
V3<S> make_v3(const Eigen::Vector3d& v) {
  return {S(v.x()), S(v.y()), S(v.z())};
}
inline Eigen::Vector3d to_eigen(const V3<double>& v) { return {v.x, v.y, v.z}; }

template <class A, class B>
auto operator+(const V3<A>& a, const V3<B>& b) -> V3<decltype(a.x + b.x)> {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class A, class B>
auto operator-(const V3<A>& a, const V3<B>& b) -> V3<decltype(a.x - b.x)> {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class S>
V3<S> operator-(const V3<S>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class A, class K>
auto operator*(const K& k, const V3<A>& a) -> V3<decltype(k * a.x)> {
  return {k * a.x, k * a.y, k * a.z};
}
template <class A, class B>
auto dot(const V3<A>& a, const V3<B>& b) -> decltype(a.x * b.x) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class A, class B>
auto cross(const V3<A>& a, const V3<B>& b) -> V3<decltype(a.x * b.x)> {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// A 3x3 rotation applied to a V3: out = R v (R plain double).
template <class S>
V3<S> apply(const Eigen::Matrix3d& R, const V3<S>& v) {
  return {R(0, 0) * v.x + R(0, 1) * v.y + R(0, 2) * v.z, R(1, 0) * v.x + R(1, 1) * v.y + R(1, 2) * v.z,
          R(2, 0) * v.x + R(2, 1) * v.y + R(2, 2) * v.z};
}
/// out = R^T v.
template <class S>
V3<S> apply_transpose(const Eigen::Matrix3d& R, const V3<S>& v) {
  return {R(0, 0) * v.x + R(1, 0) * v.y + R(2, 0) * v.z, R(0, 1) * v.x + R(1, 1) * v.y + R(2, 1) * v.z,
          R(0, 2) * v.x + R(1, 2) * v.y + R(2, 2) * v.z};
}

}  // namespace cablenet
