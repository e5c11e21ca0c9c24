// sincos_fast (core/fast_trig.hpp) against glibc's std::sin/std::cos (correctly rounded in
// practice) and against long double sinl/cosl; the Dual overloads' chain rule; the frames
// built on it (core/frames.hpp).
#include "core/fast_trig.hpp"

#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "core/dual.hpp"
#include "core/frames.hpp"

namespace {

using cablenet::sincos_fast;

/// Distance in units in the last place between two finite doubles: the number of doubles
/// strictly after the smaller one up to and including the larger (0 when equal, 1 for neighbours;
/// +0 and -0 count as equal).
std::int64_t ulp_distance(double a, double b) {
  auto ordered = [](double x) {
    const auto i = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(x));
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

/// Largest ulp distance of sincos_fast from std::sin/std::cos over the points fed to add().
struct UlpTally {
  std::int64_t worst = 0;
  double worst_x = 0.0;
  long count = 0, exact = 0;
  void add(double x) {
    double s, c;
    sincos_fast(x, s, c);
    const std::int64_t d = std::max(ulp_distance(s, std::sin(x)), ulp_distance(c, std::cos(x)));
    if (d > worst) {
      worst = d;
      worst_x = x;
    }
    ++count;
    if (d == 0) ++exact;
  }
};

}  // namespace

TEST_CASE("ulp_distance counts representable doubles", "[unit]") {
  CHECK(ulp_distance(1.0, 1.0) == 0);
  CHECK(ulp_distance(1.0, std::nextafter(1.0, 2.0)) == 1);
  CHECK(ulp_distance(1.0, std::nextafter(1.0, 0.0)) == 1);
  CHECK(ulp_distance(0.0, -0.0) == 0);
  CHECK(ulp_distance(std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min()) ==
        2);
  CHECK(ulp_distance(1.0, 1.0 + 4 * std::numeric_limits<double>::epsilon()) == 4);
}

TEST_CASE("sincos_fast is within 1 ulp of std::sin and std::cos on random angles", "[unit]") {
  std::mt19937_64 rng(20261215);
  for (double range : {10.0, 1.0e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    UlpTally tally;
    for (int i = 0; i < 1000000; ++i) tally.add(u(rng));
    INFO("range " << range << ", worst at x = " << tally.worst_x);
    CHECK(tally.worst <= 1);
    // The kernels' error is well below 1 ulp (fdlibm: < 0.8), so most results are the
    // correctly rounded ones (measured: 94%); a broken kernel or reduction would not be.
    CHECK(tally.exact > 0.9 * tally.count);
  }
}

TEST_CASE("sincos_fast near multiples of pi/4 and pi/2, where the reduction cancels", "[unit]") {
  const double pio4 = 0.78539816339744830962;
  UlpTally tally;
  // k pi/4 up to the fast range's end, and both neighbours of each: the cases that need the
  // second and third Cody-Waite parts.
  for (long k = -127324; k <= 127324; ++k) {
    const double x = static_cast<double>(k) * pio4;
    if (std::fabs(x) > cablenet::kFastTrigMax) continue;
    tally.add(x);
    tally.add(std::nextafter(x, 1e300));
    tally.add(std::nextafter(x, -1e300));
  }
  INFO("worst at x = " << tally.worst_x);
  CHECK(tally.count > 700000);
  CHECK(tally.worst <= 1);
}

TEST_CASE("sincos_fast edge cases: zeros, tiny, range boundary, inf, nan", "[unit]") {
  UlpTally tally;
  const double tiny[] = {std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::min(),
                         1e-300,
                         1e-20,
                         0x1p-27,
                         0x1p-26,
                         1e-8,
                         1e-4};
  for (double t : tiny) {
    tally.add(t);
    tally.add(-t);
  }
  for (double b : {cablenet::kFastTrigMax, -cablenet::kFastTrigMax}) {
    tally.add(b);
    tally.add(std::nextafter(b, 0.0));
    tally.add(std::nextafter(b, 2 * b));  // the std:: fallback
  }
  CHECK(tally.worst <= 1);

  double s, c;
  sincos_fast(0.0, s, c);
  CHECK(s == 0.0);
  CHECK_FALSE(std::signbit(s));
  CHECK(c == 1.0);
  sincos_fast(-0.0, s, c);
  CHECK(s == 0.0);
  CHECK(std::signbit(s));  // sin(-0) = -0
  CHECK(c == 1.0);
  sincos_fast(1e-300, s, c);
  CHECK(s == 1e-300);
  CHECK(c == 1.0);
  for (double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    sincos_fast(bad, s, c);
    CHECK(std::isnan(s));
    CHECK(std::isnan(c));
  }
}

TEST_CASE("sincos_fast is odd in sin and even in cos bit for bit", "[unit]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0e5);
  long asymmetric = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? u(rng) : u(rng) * 1e-4;
    double sp, cp, sm, cm;
    sincos_fast(x, sp, cp);
    sincos_fast(-x, sm, cm);
    if (sm != -sp || cm != cp) ++asymmetric;
  }
  CHECK(asymmetric == 0);
}

TEST_CASE("sincos_fast has error below 1 ulp against long double sinl/cosl", "[unit]") {
  // An independent reference (x87 extended precision, 11 more bits): the real-valued error of
  // sincos_fast, in ulps of the result, stays below 1 (faithful rounding).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double x = u(rng);
    double s, c;
    sincos_fast(x, s, c);
    const long double rs = sinl(static_cast<long double>(x)), rc = cosl(static_cast<long double>(x));
    const auto err = [](double got, long double ref) {
      const double r = static_cast<double>(ref);
      const double ulp = std::nextafter(std::fabs(r), 1e300) - std::fabs(r);
      return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
    };
    worst = std::max({worst, err(s, rs), err(c, rc)});
  }
  CHECK(worst < 1.0);
  CHECK(worst > 0.5);  // sanity: some results are not correctly rounded, or the metric is broken
}

TEST_CASE("Dual sin, cos and sincos carry the derivatives cos and -sin", "[unit]") {
  using D = cablenet::Dual<2>;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 1000; ++i) {
    D a = D::variable(u(rng), 0);
    a.d[1] = -2.5;  // a second direction: d/dx2 = -2.5 * f'(a)
    double s, c;
    sincos_fast(a.v, s, c);
    D ds, dc;
    sincos(a, ds, dc);
    const D s1 = sin(a), c1 = cos(a);
    CHECK(ds.v == s);
    CHECK(dc.v == c);
    CHECK(ds.d[0] == c);
    CHECK(dc.d[0] == -s);
    CHECK(ds.d[1] == -2.5 * c);
    CHECK(dc.d[1] == 2.5 * s);
    CHECK(s1.v == ds.v);
    CHECK(c1.v == dc.v);
    CHECK(s1.d == ds.d);
    CHECK(c1.d == dc.d);
    // The derivative against a central difference of the value (no shared code path).
    const double h = 1e-6;
    CHECK(ds.d[0] == Approx((std::sin(a.v + h) - std::sin(a.v - h)) / (2 * h)).margin(1e-8));
  }
}

TEST_CASE("cable_frame and vehicle rotation with sincos_fast stay orthonormal and agree with std", "[unit]") {
  using cablenet::V3;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-7.0, 7.0);
  for (int i = 0; i < 2000; ++i) {
    const double th = u(rng), ph = u(rng), ps = u(rng);
    const auto f = cablenet::cable_frame(th, ph);
    // The model.md M11 formulas with glibc's sin/cos.
    const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ph), sp = std::sin(ph);
    CHECK(f.t.x == Approx(ct * cp).margin(1e-15));
    CHECK(f.t.z == Approx(sp).margin(1e-15));
    CHECK(f.n.y == Approx(-st * sp).margin(1e-15));
    CHECK(f.b.x == Approx(st).margin(1e-15));
    CHECK(dot(f.t, f.n) == Approx(0.0).margin(1e-15));
    CHECK(dot(f.t, f.t) == Approx(1.0).epsilon(1e-15));
    const V3<double> a{0.3, -1.2, 2.0};
    const V3<double> back = cablenet::body_to_inertial(ph, th, ps, cablenet::inertial_to_body(ph, th, ps, a));
    CHECK(back.x == Approx(a.x).margin(1e-14));
    CHECK(back.y == Approx(a.y).margin(1e-14));
    CHECK(back.z == Approx(a.z).margin(1e-14));
    // [E] (1,0,0) = first column of [E] (model.md M12).
    const V3<double> e1 = cablenet::inertial_to_body(ph, th, ps, V3<double>{1.0, 0.0, 0.0});
    CHECK(e1.x == Approx(std::cos(th) * std::cos(ps)).margin(1e-15));
    CHECK(e1.z ==
          Approx((std::sin(ph) * std::sin(ps) + std::cos(ph) * std::cos(ps) * std::sin(th))).margin(1e-15));
  }
}
