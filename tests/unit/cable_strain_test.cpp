// CableBase::max_strain (elements/cable/cable_strain.cpp): the largest T/EA over the mesh nodes
// (model.md 2.1), what the results writer compares with the 1% warning bound.
#include <catch2/catch.hpp>

#include "elements/cable/cable.hpp"

TEST_CASE("Cable::max_strain is the largest tension over EA of any mesh node", "[unit]") {
  cablenet::BlockRegistry blocks;
  const double ea = 2.0e7;
  cablenet::Cable cable("rope", "/cables/0", {2.7, 0.02, 0.02, 2.0, ea}, {10.0, 10.0, 20.0, 20.0},
                        cablenet::Environment{});
  cable.declare(blocks);
  std::vector<int> offsets;
  for (int j = 0; j <= 4; ++j) offsets.push_back(6 * j);
  std::vector<double> x(30, 0.0);
  const auto strain_with = [&](std::initializer_list<double> tensions) {
    int j = 0;
    for (double t : tensions) x[6 * j++ + cablenet::kTension] = t;
    return cable.max_strain(cablenet::StateView(offsets, x.data(), x.data()));
  };
  CHECK(strain_with({500.0, 2.0e5, 1.0e4, 0.0, -1.0}) == 2.0e5 / ea);  // an inner node
  CHECK(strain_with({3.0e5, 2.0e5, 1.0e4, 0.0, -1.0}) == 3.0e5 / ea);  // the start
  CHECK(strain_with({0.0, 0.0, 0.0, 0.0, 0.0}) == 0.0);
  CHECK(cablenet::kStrainWarning == 0.01);  // the documented bound (docs/reliability.md)
}
