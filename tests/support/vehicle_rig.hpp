#pragma once
// A 6-DOF vehicle wired to one fake cable end, with a dense evaluator over both: the
// fixture of the vehicle's unit and conformance tests.
#include <memory>

#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/fake_cable_ends.hpp"

namespace cablenet::testing {

struct VehicleRig {
  explicit VehicleRig(const VehicleParams& p, CableEnd end = CableEnd::kEnd,
                      const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity())
      : vehicle("vehicle", "/nodes/0", p) {
    fake.declare(blocks);
    CablePort port;
    port.end = end;
    port.node = fake.nodes[0];
    port.frame = frame;
    vehicle.attach(port);
    vehicle.declare(blocks);
    ev = std::make_unique<DenseEvaluator>(blocks, std::vector<const Element*>{&fake, &vehicle});
  }
  int n() const { return ev->dofs().unknowns(); }
  double* state(Eigen::VectorXd& x) {
    return x.data() + ev->dofs().unknown_offsets()[vehicle.state_block().id];
  }
  double* node(Eigen::VectorXd& x) { return x.data() + ev->dofs().unknown_offsets()[fake.nodes[0].id]; }
  int row(EquationBlock e, int k) const { return ev->dofs().equation_offsets()[e.id] + k; }

  BlockRegistry blocks;
  FakeCableEnds fake{1, 1000.0};  ///< T scale 1000 N: the vehicle's tow force
  Vehicle6Dof vehicle;
  std::unique_ptr<DenseEvaluator> ev;
};

}  // namespace cablenet::testing
