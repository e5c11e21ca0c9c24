// Conformance of the 6-DOF vehicle (model.md section 10, M29): autodiff Jacobian against central
// differences, finite everywhere (zero cross-flow included, model.md M16), and no
// dependence outside the declared couplings.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/autodiff.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/vehicle_rig.hpp"

namespace cablenet {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
/// Compliance e [1/N] of the fake cable: larger than a real one's so that the central
/// difference of its small T-derivative is not lost in round-off.
constexpr double kStretch = 1e-4;

/// A two-node "cable" whose chord is L (1+eT) (t0 + t1)/2 in its angle frame, enough to
/// drive a steady closure through the vehicle's coupling block.
class FakeCable final : public CableBase {
 public:
  FakeCable() : CableBase("fake cable", "") {}
  std::string_view type() const override { return "fake_cable"; }
  void declare(BlockRegistry& b) override {
    for (int i = 0; i < 2; ++i)
      nodes_.push_back(b.add_unknowns(*this, "node " + std::to_string(i),
                                      {"T", "vt", "vn", "vb", "theta", "phi"}, {1000, 1, 1, 1, 1, 1}));
  }
  void evaluate(const EvalContext&, ResidualSink&) const override {}
  CablePort port(CableEnd end) const override {
    CablePort p;
    p.cable = this;
    p.end = end;
    p.node = end == CableEnd::kStart ? nodes_[0] : nodes_[1];
    return p;
  }
  const std::vector<UnknownBlock>& node_blocks() const override { return nodes_; }
  double length() const override { return 5.0; }
  const std::vector<double>& segment_lengths() const override { return segments_; }
  void add_chord(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, double sign) const override {
    add_autodiff<12>(ctx, sink, eq, {nodes_[0], nodes_[1]}, [&](const auto* x, auto* r) {
      for (int n = 0; n < 2; ++n) {
        const auto* y = x + 6 * n;
        const auto f = cable_frame(y[kTheta], y[kPhi]);
        const auto s = (sign * 0.5 * length()) * (1.0 + kStretch * y[kTension]);
        for (int k = 0; k < 3; ++k) r[k] += s * f.t[k];
      }
    });
  }
  void shape(const StateView&, const Eigen::Vector3d&, std::vector<Eigen::Vector3d>&,
             std::vector<double>&) const override {}
  Eigen::Vector3d guess_from(CableEnd, const Eigen::Vector3d& pull, const Eigen::Vector3d&, double*,
                             const std::vector<int>&) const override {
    return -pull;
  }
  void guess_between(const Eigen::Vector3d&, const Eigen::Vector3d&, double*,
                     const std::vector<int>&) const override {}

 private:
  std::vector<UnknownBlock> nodes_;
  std::vector<double> segments_{5.0};
};

TimeLevels transient_levels() { return {Mode::kTransient, 1.0, 1.3, 1.0 / 0.3, 0.5, 0.5}; }
TimeLevels steady_levels(double inv_dt) { return {Mode::kSteady, 0.0, 0.0, inv_dt, 1.0, 0.0}; }

VehicleParams offset_params(bool munk) {
  VehicleParams p = VehicleParams::defaults(2.0, 0.3, Environment{});
  p.centre_of_gravity = {0.05, -0.01, 0.04};
  p.centre_of_buoyancy = {-0.02, 0.005, -0.01};
  p.weight *= 1.05;
  p.products = {0.3, -0.2, 0.4};
  p.tow_point = {-1.0, 0.05, -0.08};
  p.control_forces = {10, -5, 3, 1, -2, 0.5};
  p.munk_terms = munk;
  p.steady_roll = 3.0 * kDeg;
  return p;
}

using Rig = testing::VehicleRig;

/// Autodiff against central differences, with the shared checker (solver/jacobian_check)
/// and its one metric |J_ad - J_fd| / (|J_fd| + 1e-6 scale_row / scale_col). At its default
/// step (1e-6 x scale) for finiteness and as a coarse bound; the 1e-6 requirement at
/// h = 1e-5, i.e. the best of the steps 1e-7 .. 1e-4 x scale: a row of the dynamics holds
/// terms of ~1e3 N (drag, tow force) whose last-bit changes, ~2e-13 N, over 2e-6 already reach
/// 1e-5 of the floor on small entries (a cross-coupling through xG of ~3e-3), so such entries
/// need a larger step, while the strongly curved drag near zero cross-flow needs a small one.
/// At zero cross-flow (and at rest, zero u) the C1 drag's central differences carry an error
/// c h that the checker's extrapolation removes exactly. A wrong derivative fails at every step.
void expect_conformance(const DenseEvaluator& ev, const BlockRegistry& blocks, const TimeLevels& t,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& xo, bool zero_crossflow = false) {
  const Environment env;
  const JacobianCheck chk = check_jacobian(ev, blocks, t, env, x, xo, 1e-6);
  INFO("harness worst: " << chk.worst << " (" << chk.max_error << ")");
  CHECK(chk.finite);
  if (!zero_crossflow) CHECK(chk.max_error < 1e-4);
  std::string where;
  CHECK(ev.couplings_cover(central_difference_jacobian(ev, t, env, x, xo, 1e-6), 1e-9, &where));
  INFO(where);
  const JacobianCheck fine = check_jacobian(ev, blocks, t, env, x, xo, 1e-5);
  INFO("worst " << fine.worst << " (" << fine.max_error << ")");
  CHECK(fine.max_error < 1e-6);
}

/// An old level near the new one, as in a real step (a few per cent apart).
Eigen::VectorXd nudged(const Eigen::VectorXd& x, std::mt19937& gen, double rel) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Eigen::VectorXd y = x;
  for (int i = 0; i < y.size(); ++i) y[i] += rel * (std::abs(x[i]) + 0.1) * d(gen);
  return y;
}

/// Random state of the kind Newton visits near a tow: u about -6 m/s with cross-flow,
/// rates, Euler angles up to 30 deg, and a cable end whose pull roughly balances the axial
/// drag: along the body's forward axis within 20 deg, T = X_uu u^2 within 20%. (Far from
/// any balance, rows of ~3e3 N make the central differences' round-off exceed the
/// harness's floor on small entries; the unrelated-old-state case is covered at rest.)
void randomize(Rig& rig, Eigen::VectorXd& x, std::mt19937& gen) {
  std::uniform_real_distribution<double> one(-1.0, 1.0);
  double* s = rig.state(x);
  s[kU] = -6.0 + one(gen);
  s[kV] = 0.5 * one(gen);
  s[kW] = 0.5 * one(gen);
  for (int i = kP; i <= kR; ++i) s[i] = 0.3 * one(gen);
  for (int i = kRoll; i <= kYaw; ++i) s[i] = 30 * kDeg * one(gen);
  const CablePort& port = rig.vehicle.ports()[0];
  const double a = 20 * kDeg * one(gen), b = 20 * kDeg * one(gen);
  const V3<double> forward{-std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)};
  const Eigen::Vector3d pull_dir = to_eigen(body_to_inertial(s[kRoll], s[kPitch], s[kYaw], forward));
  const Eigen::Vector3d t = port.frame.transpose() * (port.pull_sign() * pull_dir);
  double* y = rig.node(x);
  y[kTension] = rig.vehicle.params().x_uu * s[kU] * s[kU] * (1.0 + 0.2 * one(gen));
  y[kTheta] = std::atan2(t.y(), t.x());
  y[kPhi] = std::asin(t.z());
  y[kVt] = -6.0 + one(gen);
  y[kVn] = 0.5 * one(gen);
  y[kVb] = 0.5 * one(gen);
}

/// A rotation [C] far from the identity, as a near-vertical cable would use.
Eigen::Matrix3d tilted_frame() {
  Eigen::Matrix3d c;
  c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return c;
}

}  // namespace

TEST_CASE("vehicle6dof Jacobian at random states, transient and steady", "[conformance]") {
  std::mt19937 gen(7);
  for (int variant = 0; variant < 4; ++variant) {
    const VehicleParams p =
        variant == 0 ? VehicleParams::defaults(2.0, 0.3, Environment{}) : offset_params(variant >= 2);
    const CableEnd end = variant == 3 ? CableEnd::kStart : CableEnd::kEnd;
    Rig rig(p, end, variant == 3 ? tilted_frame() : Eigen::Matrix3d::Identity());
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n()), xo = x;
      randomize(rig, x, gen);
      // Old level: a nearby state, as after one step (3% and 10% apart).
      xo = nudged(x, gen, trial == 2 ? 0.1 : 0.03);
      INFO("variant " << variant << " trial " << trial);
      expect_conformance(*rig.ev, rig.blocks, transient_levels(), x, xo);
      expect_conformance(*rig.ev, rig.blocks, steady_levels(0.0), x, xo);
      expect_conformance(*rig.ev, rig.blocks, steady_levels(0.1), x, xo);
    }
  }
}

TEST_CASE("vehicle6dof Jacobian at rest, in the steady tow and at small tension", "[conformance]") {
  for (bool munk : {false, true}) {
    VehicleParams p = VehicleParams::defaults(2.0, 0.3, Environment{});
    p.munk_terms = munk;
    Rig rig(p);
    // At rest: zero velocities and rates, so the cross-flow is exactly zero everywhere.
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(rig.n());
    rig.node(rest)[kTension] = 1.0;
    // Steady tow (model.md section 5): u = -V0, cable end along +i with T = X_uu V0^2.
    const double v0 = 6.28;
    Eigen::VectorXd tow = Eigen::VectorXd::Zero(rig.n());
    rig.state(tow)[kU] = -v0;
    rig.node(tow)[kTension] = p.x_uu * v0 * v0;
    rig.node(tow)[kVt] = -v0;
    // Small tension: a very slow tow (drag ~ tension, as in any state near a solution),
    // with some pitching.
    const double slow = 0.005;
    Eigen::VectorXd slack = Eigen::VectorXd::Zero(rig.n());
    rig.state(slack)[kU] = -slow;
    rig.state(slack)[kW] = 0.002;
    rig.state(slack)[kQ] = 0.01;
    rig.state(slack)[kPitch] = 2 * kDeg;
    rig.node(slack)[kTension] = p.x_uu * slow * slow;
    rig.node(slack)[kVt] = -slow;
    rig.node(slack)[kPhi] = 1 * kDeg;
    std::mt19937 gen(5);
    for (const Eigen::VectorXd* x : {&rest, &tow, &slack}) {
      const Eigen::VectorXd near = nudged(*x, gen, 0.02);
      for (const Eigen::VectorXd* xo : {x, &near}) {
        const bool kink = x != &slack, at_rest = x == &rest;
        INFO("munk " << munk << " rest " << at_rest << " kink " << kink);
        expect_conformance(*rig.ev, rig.blocks, transient_levels(), *x, *xo, kink);
        expect_conformance(*rig.ev, rig.blocks, steady_levels(0.0), *x, *xo, kink);
        expect_conformance(*rig.ev, rig.blocks, steady_levels(0.1), *x, *xo, kink);
      }
    }
  }
}

TEST_CASE("vehicle6dof steady closure replaces the tow point coupling", "[conformance]") {
  BlockRegistry blocks;
  FakeCable cable;
  cable.declare(blocks);
  ClosurePath closure;
  closure.legs.push_back({&cable, 1.0});
  closure.target = {4.0, 0.5, 1.0};
  Vehicle6Dof vehicle("vehicle", "/nodes/0", offset_params(true));
  CablePort port = cable.port(CableEnd::kEnd);
  port.closure = &closure;
  vehicle.attach(port);
  vehicle.declare(blocks);
  // The coupling reads the closure's blocks too, without duplicates.
  const auto& reads = blocks.info(vehicle.coupling_block(0)).reads;
  REQUIRE(reads.size() == 3);
  DenseEvaluator ev(blocks, {&cable, &vehicle});
  const int n = ev.dofs().unknowns();
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  Eigen::VectorXd x(n), xo(n);
  for (int i = 0; i < n; ++i) {
    x[i] = d(gen);
    xo[i] = d(gen);
  }
  for (UnknownBlock b : cable.node_blocks()) x[ev.dofs().unknown_offsets()[b.id]] = 800.0;
  expect_conformance(ev, blocks, steady_levels(0.0), x, xo);
  expect_conformance(ev, blocks, steady_levels(0.1), x, xo);
  expect_conformance(ev, blocks, transient_levels(), x, xo);

  // Steady: the coupling rows are the closure (chord - target), not the velocity match.
  const Environment env;
  const Eigen::VectorXd r = ev.residual(steady_levels(0.0), env, x, xo);
  const int row0 = ev.dofs().equation_offsets()[vehicle.coupling_block(0).id];
  Eigen::Vector3d chord = Eigen::Vector3d::Zero();
  for (UnknownBlock b : cable.node_blocks()) {
    const double* y = x.data() + ev.dofs().unknown_offsets()[b.id];
    const auto f = cable_frame(y[kTheta], y[kPhi]);
    chord += 2.5 * (1.0 + kStretch * y[kTension]) * to_eigen(f.t);
  }
  for (int k = 0; k < 3; ++k) CHECK(r[row0 + k] == Approx(chord[k] - closure.target[k]).margin(1e-12));
}

}  // namespace cablenet
