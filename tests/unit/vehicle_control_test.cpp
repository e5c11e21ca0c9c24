// A body built on the vehicle (elements/vehicle6dof/README.md, "Body components"): a VehicleBody
// names its own type, and its components add their forces to `control_forces` instead of
// replacing them.
#include <catch2/catch.hpp>
#include <memory>

#include "elements/vehicle6dof/vehicle_body.hpp"
#include "tests/support/vehicle_rig.hpp"

TEST_CASE("vehicle6dof: components add to control_forces; a vehicle body has its own type", "[unit]") {
  const Eigen::Vector3d U(-2.0, 0.3, 0.1);  // a tow with some sway and heave [m/s]
  cablenet::VehicleParams p = cablenet::testing::default_vehicle();
  const cablenet::Vehicle6Dof bare("veh", "/nodes/0", p);
  p.control_forces = {0.0, 0.0, 500.0, 0.0, 0.0, 0.0};  // heave force [N, body frame]
  const cablenet::Vehicle6Dof all_constant("veh", "/nodes/0", p);
  p.control_forces = {0.0, 0.0, 200.0, 0.0, 0.0, 0.0};
  cablenet::VehicleBody added("test_towfish", "veh", "/nodes/0", p);
  added.add_component(cablenet::make_body_component(cablenet::ConstantForce{{0, 0, 100, 0, 0, 0}}));
  added.add_component(cablenet::make_body_component(cablenet::ConstantForce{{0, 0, 200, 0, 0, 0}}));

  const Eigen::Vector3d f500 = all_constant.steady_external_force(U);
  const Eigen::Vector3d f200_300 = added.steady_external_force(U);
  // 200 N from control_forces and 100 + 200 N from the components: the 500 N of control_forces
  // alone, but for the rounding of adding in three parts (ulps of the forces summed: under
  // 2e-12 N for forces under 1e4 N; the bound is 1e-9 N).
  CHECK((f200_300 - f500).norm() <= 1e-9);
  // And the 500 N are there at all: 500 N more than the bare vehicle, along the body heave axis.
  CHECK((f500 - bare.steady_external_force(U)).norm() == Approx(500.0).epsilon(1e-12));

  const cablenet::NodeElement& as_node = added;
  CHECK(as_node.type() == "test_towfish");
  CHECK(bare.type() == "vehicle6dof");
  CHECK_FALSE(as_node.reads_depth());  // constant forces read no depth
}
