#pragma once
// A 6-DOF vehicle wired to fake cable ends, one per tow point, with a dense evaluator over
// them all: the fixture of the vehicle's unit and conformance tests.
#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/fake_cable_ends.hpp"

namespace cablenet {
void register_vehicle_elements(ElementRegistry& registry);  // elements/vehicle6dof
}

namespace cablenet::testing {

/// The registered "vehicle6dof" factory: builds a vehicle from JSON text as the loader would
/// (at pointer /nodes/2, default environment), recording problems in `diag`.
class VehicleFactory {
 public:
  VehicleFactory() {
    register_vehicle_elements(registry_);
    context_.env = &env_;
  }
  std::unique_ptr<NodeElement> operator()(const std::string& json, Diagnostics& diag) const {
    const Json j = Json::parse(json);
    Params p(j, "/nodes/2", diag);
    return (*registry_.node("vehicle6dof"))("veh", p, context_);
  }

 private:
  ElementRegistry registry_;
  Environment env_;
  BuildContext context_;
};

/// The model.md 10.7 default vehicle: L = 2 m, D = 0.3 m in the default environment.
inline VehicleParams default_vehicle() { return VehicleParams::defaults(2.0, 0.3, Environment{}); }

/// [E] of the attitude a = (roll, pitch, yaw) as a matrix, built from inertial_to_body.
inline Eigen::Matrix3d matrix_e(const double* a) {
  Eigen::Matrix3d e;
  for (int c = 0; c < 3; ++c) {
    V3<double> unit{c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0, c == 2 ? 1.0 : 0.0};
    e.col(c) = to_eigen(inertial_to_body(a[0], a[1], a[2], unit));
  }
  return e;
}

struct VehicleRig {
  /// Port k holds fake cable end k and is bound to tow point attachments[k] (the builder
  /// binds in its own order, so tests set the attachment as it would).
  explicit VehicleRig(const VehicleParams& p, CableEnd end = CableEnd::kEnd,
                      const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity(),
                      const std::vector<int>& attachments = {0})
      : fake(static_cast<int>(attachments.size()), 1000.0), vehicle("vehicle", "/nodes/0", p) {
    fake.declare(blocks);
    for (std::size_t k = 0; k < attachments.size(); ++k) {
      CablePort port;
      port.end = end;
      port.node = fake.nodes[k];
      port.frame = frame;
      port.attachment = attachments[k];
      vehicle.attach(port);
    }
    vehicle.declare(blocks);
    ev = std::make_unique<DenseEvaluator>(blocks, std::vector<const Element*>{&fake, &vehicle});
  }
  int n() const { return ev->dofs().unknowns(); }
  double* state(Eigen::VectorXd& x) {
    return x.data() + ev->dofs().unknown_offsets()[vehicle.state_block().id];
  }
  /// The unknowns of fake cable end k (port k).
  double* node(Eigen::VectorXd& x, int k = 0) {
    return x.data() + ev->dofs().unknown_offsets()[fake.nodes[k].id];
  }
  int row(EquationBlock e, int k) const { return ev->dofs().equation_offsets()[e.id] + k; }

  BlockRegistry blocks;
  FakeCableEnds fake;  ///< T scale 1000 N: the vehicle's tow force
  Vehicle6Dof vehicle;
  std::unique_ptr<DenseEvaluator> ev;
};

}  // namespace cablenet::testing
