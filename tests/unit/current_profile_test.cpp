// The water's velocity against depth (core/environment.hpp, docs/model.md M34): linear between
// the rows, held beyond the first and last depth, and differentiated exactly where the depth
// is a Dual.
#include <catch2/catch.hpp>

#include "core/dual.hpp"
#include "core/environment.hpp"

namespace cablenet {

namespace {

/// Out of line, so that the compiler does not propagate one table's sizes into the others'
/// branches (g++ 12 then warns -Warray-bounds on the branch it cannot rule out).
[[gnu::noinline]] Eigen::Vector3d at(const Current& c, double z) { return c.at_depth(z); }

}  // namespace

TEST_CASE("current profile: linear between rows, held beyond its ends (model.md M34)", "[unit]") {
  Current c;
  c.depths = {10.0, 50.0, 100.0};
  c.velocities = {{1.0, 0.5, 0.0}, {0.2, -0.3, 0.1}, {0.0, 0.0, 0.0}};
  CHECK(c.sheared());
  CHECK_FALSE(c.still());
  // Above the first row and below the last: held.
  CHECK(at(c, 0.0) == Eigen::Vector3d(1.0, 0.5, 0.0));
  CHECK(at(c, -5.0) == Eigen::Vector3d(1.0, 0.5, 0.0));
  CHECK(at(c, 400.0) == Eigen::Vector3d::Zero());
  // At the rows and a quarter of the way from 10 to 50 m.
  CHECK((at(c, 50.0) - Eigen::Vector3d(0.2, -0.3, 0.1)).norm() < 1e-15);
  CHECK((at(c, 20.0) - Eigen::Vector3d(0.8, 0.3, 0.025)).norm() < 1e-15);
  CHECK((at(c, 75.0) - Eigen::Vector3d(0.1, -0.15, 0.05)).norm() < 1e-15);
  // The derivative with respect to a Dual depth is the row's slope, zero where held.
  const V3<Dual<1>> u = c.at(Dual<1>::variable(30.0, 0));
  CHECK(u.x.d[0] == Approx(-0.8 / 40.0));
  CHECK(u.y.d[0] == Approx(-0.8 / 40.0));
  CHECK(u.z.d[0] == Approx(0.1 / 40.0));
  CHECK(c.at(Dual<1>::variable(120.0, 0)).x.d[0] == 0.0);
}

TEST_CASE("current: uniform, and still water", "[unit]") {
  const Current u = Current::uniform({0.3, -0.2, 0.0});
  CHECK_FALSE(u.sheared());
  CHECK_FALSE(u.still());
  CHECK(at(u, -10.0) == at(u, 3000.0));
  const Current none;
  CHECK(none.still());
  CHECK(at(none, 25.0) == Eigen::Vector3d::Zero());
  CHECK(Current::uniform(Eigen::Vector3d::Zero()).still());
}

}  // namespace cablenet
