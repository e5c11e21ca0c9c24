// Conformance of the 6-DOF vehicle (model.md 10): autodiff Jacobian against central
// differences, finite everywhere (zero cross-flow included, model.md 2.3), and no
// dependence outside the declared couplings; with one tow point or a bridle of two, in both
// added-mass forms, and through a steady closure that passes between the bridle's points.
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
  explicit FakeCable(std::string id = "fake cable") : CableBase(std::move(id), "") {}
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
  Eigen::Vector3d guess_from(CableEnd, const Eigen::Vector3d& pull, const Eigen::Vector3d&, double, double*,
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
/// A stage of the three-stage scheme (model.md M47).
TimeLevels stage_levels() { return {Mode::kTransient, 1.0, 1.3, 1.0 / 0.3, 1.0, 0.0, true}; }
TimeLevels steady_levels(double inv_dt) { return {Mode::kSteady, 0.0, 0.0, inv_dt, 1.0, 0.0}; }

/// Two named tow points, off the axis and apart in x, y and z.
std::vector<TowPoint> bridle_points() {
  return {{"port", {-1.0, -0.2, 0.05}}, {"starboard", {-0.9, 0.25, -0.05}}};
}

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

/// Autodiff against central differences through the one harness (solver/jacobian_check.hpp):
/// every entry within 1e-6 of its metric at the best of its steps, where the extrapolated
/// difference is exact at the C1 kinks of the drag at zero cross-flow and at rest (model.md
/// 3.2); no dependence outside the declared couplings.
void expect_conformance(const DenseEvaluator& ev, const BlockRegistry& blocks, const TimeLevels& t,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& xo) {
  const Environment env;
  // Steps 1e-7 .. 1e-4 x scale (h = 1e-5): a dynamics row sums terms of ~1e3 N (drag, tow force)
  // whose last-bit changes, over the harness's default steps, reach 1e-6 of its floor on small
  // cross-couplings (through xG, ~3e-3), which then need the larger steps.
  const JacobianCheck chk = check_jacobian(ev, blocks, t, env, x, xo, 1e-5);
  INFO("worst " << chk.worst << " (" << chk.max_error << ")");
  CHECK(chk.finite);
  CHECK(chk.max_error < 1e-6);
  std::string where;
  CHECK(ev.couplings_cover(central_difference_jacobian(ev, t, env, x, xo), 1e-9, &where));
  INFO(where);
}

/// expect_conformance in a transient step, a Runge-Kutta stage, the pure steady and the
/// pseudo-transient problem.
void expect_conformance_in_every_mode(const DenseEvaluator& ev, const BlockRegistry& blocks,
                                      const Eigen::VectorXd& x, const Eigen::VectorXd& xo) {
  expect_conformance(ev, blocks, transient_levels(), x, xo);
  expect_conformance(ev, blocks, stage_levels(), x, xo);
  expect_conformance(ev, blocks, steady_levels(0.0), x, xo);
  expect_conformance(ev, blocks, steady_levels(0.1), x, xo);
}

/// The steady residual of port 0's coupling block (a closure there).
Eigen::Vector3d steady_coupling_rows(const Vehicle6Dof& v, const DenseEvaluator& ev, const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& xo) {
  const Eigen::VectorXd r = ev.residual(steady_levels(0.0), Environment{}, x, xo);
  return r.segment<3>(ev.dofs().equation_offsets()[v.coupling_block(0).id]);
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
  // Several ports (a bridle) share the pull.
  const int ports = static_cast<int>(rig.vehicle.ports().size());
  for (int k = 0; k < ports; ++k) {
    const CablePort& port = rig.vehicle.ports()[k];
    const double a = 20 * kDeg * one(gen), b = 20 * kDeg * one(gen);
    const V3<double> forward{-std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)};
    const Eigen::Vector3d pull_dir = to_eigen(body_to_inertial(s[kRoll], s[kPitch], s[kYaw], forward));
    const Eigen::Vector3d t = port.frame.transpose() * (port.pull_sign() * pull_dir);
    double* y = rig.node(x, k);
    y[kTension] = rig.vehicle.params().x_uu * s[kU] * s[kU] * (1.0 + 0.2 * one(gen)) / ports;
    y[kTheta] = std::atan2(t.y(), t.x());
    y[kPhi] = std::asin(t.z());
    y[kVt] = -6.0 + one(gen);
    y[kVn] = 0.5 * one(gen);
    y[kVb] = 0.5 * one(gen);
  }
}

/// A rotation [C] far from the identity, as a near-vertical cable would use.
Eigen::Matrix3d tilted_frame() {
  Eigen::Matrix3d c;
  c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return c;
}

/// The chord a FakeCable's add_chord adds with sign +1, computed independently from x.
Eigen::Vector3d fake_chord(const FakeCable& cable, const DenseEvaluator& ev, const Eigen::VectorXd& x) {
  Eigen::Vector3d chord = Eigen::Vector3d::Zero();
  for (UnknownBlock b : cable.node_blocks()) {
    const double* y = x.data() + ev.dofs().unknown_offsets()[b.id];
    const auto f = cable_frame(y[kTheta], y[kPhi]);
    chord += 0.5 * cable.length() * (1.0 + kStretch * y[kTension]) * to_eigen(f.t);
  }
  return chord;
}

/// A state and an old level uniform in (-0.5, 0.5), with the fake cables' tensions at 800 N.
void random_closure_states(const DenseEvaluator& ev, const std::vector<const FakeCable*>& cables,
                           unsigned seed, Eigen::VectorXd& x, Eigen::VectorXd& xo) {
  const int n = ev.dofs().unknowns();
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  x.resize(n);
  xo.resize(n);
  for (int i = 0; i < n; ++i) {
    x[i] = d(gen);
    xo[i] = d(gen);
  }
  for (const FakeCable* c : cables)
    for (UnknownBlock b : c->node_blocks()) x[ev.dofs().unknown_offsets()[b.id] + kTension] = 800.0;
}

}  // namespace

TEST_CASE("vehicle6dof Jacobian at random states, transient and steady", "[conformance]") {
  std::mt19937 gen(7);
  // Variant 4: the inertial added-mass form on the offset vehicle. Variants 5 and 6: the
  // default and the offset vehicle (Munk terms) in a current: (u, v, w) - [E] U_c at the
  // unknown attitude (docs/model.md M35). Variant 7: the offset vehicle, made buoyant, in
  // waves: the water differs between the levels and accelerates (M44, M45).
  for (int variant = 0; variant < 8; ++variant) {
    VehicleParams p = variant == 0 || variant == 5
                          ? VehicleParams::defaults(2.0, 0.3, Environment{})
                          : offset_params(variant == 2 || variant == 3 || variant == 6);
    if (variant == 4) p.added_mass_form = AddedMassForm::kInertial;
    if (variant == 7) p.buoyancy = 1.3 * p.weight;
    const CableEnd end = variant == 3 ? CableEnd::kStart : CableEnd::kEnd;
    Rig rig(p, end, variant == 3 ? tilted_frame() : Eigen::Matrix3d::Identity());
    if (variant == 5 || variant == 6) rig.vehicle.set_water_velocity(Eigen::Vector3d(0.7, -0.5, 0.2));
    if (variant == 7)
      rig.vehicle.set_water({{0.7, -0.5, 0.2}, {-0.4, 0.3, 0.6}, {0.3, 0.2, -0.4}, {-0.5, 0.1, 0.2}});
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n()), xo = x;
      randomize(rig, x, gen);
      // Old level: a nearby state, as after one step (3% and 10% apart).
      xo = nudged(x, gen, trial == 2 ? 0.1 : 0.03);
      INFO("variant " << variant << " trial " << trial);
      expect_conformance_in_every_mode(*rig.ev, rig.blocks, x, xo);
    }
  }
}

TEST_CASE("vehicle6dof Jacobian at rest, in the steady tow and at small tension", "[conformance]") {
  // Potential form without and with the Munk terms, then the inertial form.
  for (int form = 0; form < 3; ++form) {
    const bool munk = form == 1;
    VehicleParams p = VehicleParams::defaults(2.0, 0.3, Environment{});
    p.munk_terms = munk;
    if (form == 2) p.added_mass_form = AddedMassForm::kInertial;
    Rig rig(p);
    // At rest: zero velocities and rates, so the cross-flow is exactly zero everywhere.
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(rig.n());
    rig.node(rest)[kTension] = 1.0;
    // Steady tow (model.md 2.5, 10.5): u = -V0, cable end along +i with T = X_uu V0^2.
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
        INFO("form " << form << " rest " << (x == &rest) << " zero cross-flow " << (x != &slack));
        expect_conformance(*rig.ev, rig.blocks, transient_levels(), *x, *xo);
        expect_conformance(*rig.ev, rig.blocks, steady_levels(0.0), *x, *xo);
        expect_conformance(*rig.ev, rig.blocks, steady_levels(0.1), *x, *xo);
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
  Eigen::VectorXd x, xo;
  random_closure_states(ev, {&cable}, 11, x, xo);
  expect_conformance_in_every_mode(ev, blocks, x, xo);

  // Steady: the coupling rows are the closure (chord - target), not the velocity match.
  const Eigen::Vector3d r = steady_coupling_rows(vehicle, ev, x, xo);
  const Eigen::Vector3d chord = fake_chord(cable, ev, x);
  for (int k = 0; k < 3; ++k) CHECK(r[k] == Approx(chord[k] - closure.target[k]).margin(1e-12));
}

TEST_CASE("vehicle6dof with a bridle of two tow points: Jacobian at random states", "[conformance]") {
  // Ports bound in the reverse order of the tow points, as the builder may bind them.
  std::mt19937 gen(23);
  for (int variant = 0; variant < 3; ++variant) {
    VehicleParams p = offset_params(variant == 1);
    p.tow_points = bridle_points();
    if (variant == 2) p.added_mass_form = AddedMassForm::kInertial;
    Rig rig(p, CableEnd::kEnd, variant == 1 ? tilted_frame() : Eigen::Matrix3d::Identity(), {1, 0});
    REQUIRE(rig.vehicle.ports().size() == 2);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
      randomize(rig, x, gen);
      const Eigen::VectorXd xo = nudged(x, gen, trial == 2 ? 0.1 : 0.03);
      INFO("variant " << variant << " trial " << trial);
      expect_conformance_in_every_mode(*rig.ev, rig.blocks, x, xo);
    }
  }
}

TEST_CASE("vehicle6dof bridle: a steady closure through the body adds [E]^T (r_T(to) - r_T(from))",
          "[conformance]") {
  // Loop ship -> cable a -> tow point "port" -> (through the body) -> tow point "starboard"
  // -> cable b back to the ship: on cable b's end, the closure chord(a) + offset - chord(b).
  BlockRegistry blocks;
  FakeCable a("a"), b("b");
  a.declare(blocks);
  b.declare(blocks);
  VehicleParams p = offset_params(true);
  p.tow_points = bridle_points();
  Vehicle6Dof vehicle("vehicle", "/nodes/0", p);
  ClosurePath closure;
  closure.legs = {{&a, 1.0}, {&b, -1.0}};
  // Cable b is bound first (port 0, tow point "starboard"), cable a second (port 1, "port").
  closure.bodies = {{&vehicle, 1, 0, 1.0}};
  closure.target = {0.2, -0.1, 0.3};
  CablePort pb = b.port(CableEnd::kEnd);
  pb.attachment = 1;
  pb.closure = &closure;
  CablePort pa = a.port(CableEnd::kEnd);
  pa.attachment = 0;
  vehicle.attach(pb);
  vehicle.attach(pa);
  vehicle.declare(blocks);
  REQUIRE(vehicle.attachment_points() == std::vector<std::string>{"port", "starboard"});
  REQUIRE(vehicle.offset_reads() == std::vector<UnknownBlock>{vehicle.state_block()});
  // The closure's coupling reads the state, b's end, a's two nodes and b's start: no duplicates.
  CHECK(blocks.info(vehicle.coupling_block(0)).reads.size() == 5);
  CHECK(blocks.info(vehicle.coupling_block(0)).name == "tow point coupling starboard");
  CHECK(blocks.info(vehicle.coupling_block(1)).name == "tow point coupling port");
  DenseEvaluator ev(blocks, {&a, &b, &vehicle});
  Eigen::VectorXd x, xo;
  random_closure_states(ev, {&a, &b}, 29, x, xo);
  double* s = x.data() + ev.dofs().unknown_offsets()[vehicle.state_block().id];
  s[kRoll] = 20 * kDeg;  // an attitude far from zero, so that [E] mixes all three components
  s[kPitch] = -15 * kDeg;
  s[kYaw] = 35 * kDeg;
  expect_conformance_in_every_mode(ev, blocks, x, xo);

  // The closure rows: chord(a) - chord(b) + [E]^T (r_starboard - r_port) - target.
  const Eigen::Vector3d r = steady_coupling_rows(vehicle, ev, x, xo);
  Eigen::Vector3d expected = fake_chord(a, ev, x) - fake_chord(b, ev, x) - closure.target;
  const Eigen::Vector3d offset = p.tow_points[1].position - p.tow_points[0].position;  // to - from
  expected += to_eigen(
      body_to_inertial(s[kRoll], s[kPitch], s[kYaw], V3<double>{offset.x(), offset.y(), offset.z()}));
  for (int k = 0; k < 3; ++k) CHECK(r[k] == Approx(expected[k]).margin(1e-12));
  // The offset is not trivial here: 0.46 m between the tow points.
  CHECK(offset.norm() > 0.4);
}

TEST_CASE("vehicle6dof: a stage's change of the velocity through the water is the derivative (model.md M47)",
          "[conformance]") {
  // through_water(x + e d, U + e dU) - through_water(x, U) over e, as e -> 0, against the stage
  // form at e = 1 scaled: the rotation of [E] U by the Euler angles' change and the water's own.
  const VehicleParams p = offset_params(true);
  Rig rig(p);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d water(0.7, -0.5, 0.2), water_change(0.1, 0.3, -0.2);
  for (int trial = 0; trial < 5; ++trial) {
    double x[kVehicleUnknowns], d[kVehicleUnknowns];
    for (int i = 0; i < kVehicleUnknowns; ++i) {
      x[i] = 2.0 * u(gen);
      d[i] = u(gen);
    }
    double stage[kVehicleUnknowns], plus[kVehicleUnknowns], minus[kVehicleUnknowns], xp[kVehicleUnknowns],
        xm[kVehicleUnknowns];
    rig.vehicle.stage_change_through_water(x, d, water, water - water_change, stage);
    const double e = 1e-5;
    for (int i = 0; i < kVehicleUnknowns; ++i) {
      xp[i] = x[i] + e * d[i];
      xm[i] = x[i] - e * d[i];
    }
    rig.vehicle.through_water(xp, Eigen::Vector3d(water + e * water_change), plus);
    rig.vehicle.through_water(xm, Eigen::Vector3d(water - e * water_change), minus);
    for (int i = 0; i < kVehicleUnknowns; ++i) {
      INFO("trial " << trial << " unknown " << i);
      CHECK(stage[i] == Approx((plus[i] - minus[i]) / (2.0 * e)).margin(1e-8));
    }
  }
}

}  // namespace cablenet
