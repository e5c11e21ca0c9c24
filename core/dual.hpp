#pragma once
// Fixed-width forward-mode dual numbers (the Ceres "Jet" idea): a value and its
// derivatives with respect to W seeded inputs. Element residual kernels are written
// once as templates over the scalar and instantiated with double (residual only) or
// Dual<W> (residual plus exact Jacobian). Everything lives on the stack: no allocation.
#include <array>
#include <cmath>

#include "core/fast_trig.hpp"

namespace cablenet {

template <int W>
struct Dual {
  double v;                 ///< value
  std::array<double, W> d;  ///< derivatives with respect to the seeded inputs

  /// Tag for results whose every member is written next (skips zeroing W doubles).
  struct Uninitialized {};

  Dual() : v(0.0), d{} {}
  Dual(double value) : v(value), d{} {}  // NOLINT: implicit from constants is the point
  explicit Dual(Uninitialized) {}
  static Dual variable(double value, int index) {
    Dual x(value);
    x.d[index] = 1.0;
    return x;
  }
};

/// The value part of a scalar, whichever scalar it is.
inline double value_of(double x) { return x; }
template <int W>
double value_of(const Dual<W>& x) {
  return x.v;
}

template <int W>
Dual<W> operator-(const Dual<W>& a) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = -a.v;
  for (int i = 0; i < W; ++i) r.d[i] = -a.d[i];
  return r;
}
template <int W>
Dual<W> operator+(const Dual<W>& a, const Dual<W>& b) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = a.v + b.v;
  for (int i = 0; i < W; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int W>
Dual<W> operator-(const Dual<W>& a, const Dual<W>& b) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = a.v - b.v;
  for (int i = 0; i < W; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int W>
Dual<W> operator*(const Dual<W>& a, const Dual<W>& b) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = a.v * b.v;
  for (int i = 0; i < W; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int W>
Dual<W> operator/(const Dual<W>& a, const Dual<W>& b) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  const double inv = 1.0 / b.v;
  r.v = a.v * inv;
  for (int i = 0; i < W; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * inv;
  return r;
}
template <int W>
Dual<W> operator+(const Dual<W>& a, double b) {
  Dual<W> r = a;
  r.v += b;
  return r;
}
template <int W>
Dual<W> operator+(double a, const Dual<W>& b) {
  return b + a;
}
template <int W>
Dual<W> operator-(const Dual<W>& a, double b) {
  Dual<W> r = a;
  r.v -= b;
  return r;
}
template <int W>
Dual<W> operator-(double a, const Dual<W>& b) {
  Dual<W> r = -b;
  r.v += a;
  return r;
}
template <int W>
Dual<W> operator*(const Dual<W>& a, double b) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = a.v * b;
  for (int i = 0; i < W; ++i) r.d[i] = a.d[i] * b;
  return r;
}
template <int W>
Dual<W> operator*(double a, const Dual<W>& b) {
  return b * a;
}
template <int W>
Dual<W> operator/(const Dual<W>& a, double b) {
  return a * (1.0 / b);
}
template <int W>
Dual<W> operator/(double a, const Dual<W>& b) {
  return Dual<W>(a) / b;
}

template <int W>
Dual<W>& operator+=(Dual<W>& a, const Dual<W>& b) {
  return a = a + b;
}
template <int W>
Dual<W>& operator-=(Dual<W>& a, const Dual<W>& b) {
  return a = a - b;
}
template <int W>
Dual<W>& operator*=(Dual<W>& a, const Dual<W>& b) {
  return a = a * b;
}
template <int W>
Dual<W>& operator+=(Dual<W>& a, double b) {
  a.v += b;
  return a;
}
template <int W>
Dual<W>& operator-=(Dual<W>& a, double b) {
  a.v -= b;
  return a;
}
template <int W>
Dual<W>& operator*=(Dual<W>& a, double b) {
  return a = a * b;
}

template <int W>
bool operator<(const Dual<W>& a, const Dual<W>& b) {
  return a.v < b.v;
}
template <int W>
bool operator<(const Dual<W>& a, double b) {
  return a.v < b;
}
template <int W>
bool operator>(const Dual<W>& a, double b) {
  return a.v > b;
}

namespace detail {
// Applies the chain rule for a unary function with value f and derivative df at a.v.
template <int W>
Dual<W> chain(const Dual<W>& a, double f, double df) {
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = f;
  for (int i = 0; i < W; ++i) r.d[i] = df * a.d[i];
  return r;
}
}  // namespace detail

// sin and cos share one reduction and both kernels (core/fast_trig.hpp): the value of one is
// the derivative of the other.
template <int W>
Dual<W> sin(const Dual<W>& a) {
  double s, c;
  sincos_fast(a.v, s, c);
  return detail::chain(a, s, c);
}
template <int W>
Dual<W> cos(const Dual<W>& a) {
  double s, c;
  sincos_fast(a.v, s, c);
  return detail::chain(a, c, -s);
}
/// s = sin(a), c = cos(a) with one sincos_fast: d sin = cos da, d cos = -sin da.
template <int W>
void sincos(const Dual<W>& a, Dual<W>& s, Dual<W>& c) {
  double sv, cv;
  sincos_fast(a.v, sv, cv);
  s = detail::chain(a, sv, cv);
  c = detail::chain(a, cv, -sv);
}
template <int W>
Dual<W> tan(const Dual<W>& a) {
  const double t = std::tan(a.v);
  return detail::chain(a, t, 1.0 + t * t);
}
template <int W>
Dual<W> tanh(const Dual<W>& a) {
  const double t = std::tanh(a.v);  // a smooth limit (a fin's deflection, examples/custom_body)
  return detail::chain(a, t, 1.0 - t * t);
}
template <int W>
Dual<W> exp(const Dual<W>& a) {
  const double e = std::exp(a.v);
  return detail::chain(a, e, e);
}
template <int W>
Dual<W> log(const Dual<W>& a) {
  return detail::chain(a, std::log(a.v), 1.0 / a.v);
}
/// sqrt of a strictly positive argument. For quantities that can be zero use
/// smooth_norm / signed_square below (model.md section 3.2).
template <int W>
Dual<W> sqrt(const Dual<W>& a) {
  const double s = std::sqrt(a.v);
  return detail::chain(a, s, 0.5 / s);
}
template <int W>
Dual<W> abs(const Dual<W>& a) {
  return a.v < 0.0 ? -a : a;
}
template <int W>
Dual<W> atan2(const Dual<W>& y, const Dual<W>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = std::atan2(y.v, x.v);
  for (int i = 0; i < W; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}

// ---- functions whose value and derivative are finite at zero (model.md M16) ----

/// x|x|: derivative 2|x|, zero at zero.
template <class S>
S signed_square(const S& x) {
  using std::abs;
  return x * abs(x);
}

/// sqrt(a^2 + b^2) with the derivative taken as zero where the norm is zero.
inline double hypot_safe(double a, double b) { return std::sqrt(a * a + b * b); }
template <int W>
Dual<W> hypot_safe(const Dual<W>& a, const Dual<W>& b) {
  const double n = std::sqrt(a.v * a.v + b.v * b.v);
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = n;
  if (n > 0.0) {
    for (int i = 0; i < W; ++i) r.d[i] = (a.v * a.d[i] + b.v * b.d[i]) / n;
  } else {
    r.d.fill(0.0);
  }
  return r;
}
/// |(a,b,c)|_2 with zero derivative at zero.
inline double norm3_safe(double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); }
template <int W>
Dual<W> norm3_safe(const Dual<W>& a, const Dual<W>& b, const Dual<W>& c) {
  const double n = std::sqrt(a.v * a.v + b.v * b.v + c.v * c.v);
  Dual<W> r{typename Dual<W>::Uninitialized{}};
  r.v = n;
  if (n > 0.0) {
    for (int i = 0; i < W; ++i) r.d[i] = (a.v * a.d[i] + b.v * b.d[i] + c.v * c.d[i]) / n;
  } else {
    r.d.fill(0.0);
  }
  return r;
}

}  // namespace cablenet
