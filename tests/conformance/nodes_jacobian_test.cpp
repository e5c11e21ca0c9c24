// Conformance of the prescribed nodes (ship, anchor) and point bodies (ball_depressor,
// junction, drogue): autodiff Jacobian vs central differences, no dependence outside the
// declared couplings, finite at zero velocity (model.md M16), in transient, pseudo-steady
// and pure steady evaluations, with and without steady closures.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/autodiff.hpp"
#include "core/registry.hpp"
#include "elements/point_body/point_body.hpp"
#include "elements/prescribed/prescribed_node.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/fake_cable_ends.hpp"

namespace cablenet {
namespace {

using FakeEnds = testing::FakeCableEnds;

/// A stand-in cable for closure paths: chord = sum_j L (1 + e T_j) [C] t_j over its nodes,
/// nonlinear in every unknown it reads, like a real cable's trapezoidal chord. e is far
/// larger than a real cable's so that the T columns stand out of the difference noise.
class FakeCable : public CableBase {
 public:
  FakeCable(std::vector<UnknownBlock> nodes, const Eigen::Matrix3d& frame)
      : CableBase("fake", "/test/cable"),
        nodes_(std::move(nodes)),
        frame_(frame),
        segments_(nodes_.size() - 1, 10.0) {}
  std::string_view type() const override { return "fake_cable"; }
  void declare(BlockRegistry&) override {}
  void evaluate(const EvalContext&, ResidualSink&) const override {}
  CablePort port(CableEnd end) const override {
    CablePort p;
    p.cable = this;
    p.end = end;
    p.node = end == CableEnd::kStart ? nodes_.front() : nodes_.back();
    p.frame = frame_;
    return p;
  }
  const std::vector<UnknownBlock>& node_blocks() const override { return nodes_; }
  double length() const override { return 10.0 * static_cast<double>(segments_.size()); }
  const std::vector<double>& segment_lengths() const override { return segments_; }
  void add_chord(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, double sign) const override {
    for (UnknownBlock b : nodes_) {
      add_autodiff<kCableUnknowns>(ctx, sink, eq, {b}, [&](const auto* y, auto* r) {
        const auto f = cable_frame(y[kTheta], y[kPhi]);
        const auto chord = apply(frame_, (sign * 10.0 * (1.0 + 1e-4 * y[kTension])) * f.t);
        for (int i = 0; i < 3; ++i) r[i] = chord[i];
      });
    }
  }
  void shape(const StateView&, const Eigen::Vector3d&, std::vector<Eigen::Vector3d>&,
             std::vector<double>&) const override {}
  Eigen::Vector3d guess_from(CableEnd, const Eigen::Vector3d& pull, const Eigen::Vector3d&, double, double*,
                             const std::vector<int>&) const override {
    return pull;
  }
  void guess_between(const Eigen::Vector3d&, const Eigen::Vector3d&, double*,
                     const std::vector<int>&) const override {}

 private:
  std::vector<UnknownBlock> nodes_;
  Eigen::Matrix3d frame_;
  std::vector<double> segments_;
};

std::unique_ptr<NodeElement> make_node(const Json& j) {
  ElementRegistry registry;
  register_prescribed_elements(registry);
  register_point_body_elements(registry);
  Diagnostics diag;
  Params p(j, "/nodes/0", diag);
  const std::string id = p.string("id");
  const std::string type = p.string("type");
  Environment env;
  BuildContext ctx{&env, nullptr, ""};
  auto node = (*registry.node(type))(id, p, ctx);
  INFO(diag.format());
  REQUIRE(diag.ok());
  return node;
}

Eigen::Matrix3d rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// A test rig: fake cable ends bound to one node, optionally a closure on one port.
struct Rig {
  FakeEnds ends;
  std::unique_ptr<NodeElement> node;
  std::unique_ptr<FakeCable> cable;
  ClosurePath closure;
  BlockRegistry blocks;

  /// `ends_of`: CableEnd of each port; `closure_port` >= 0 adds a closure on that port,
  /// through a fake cable that shares the port's node plus one extra node.
  Rig(const Json& j, const std::vector<CableEnd>& ends_of, int closure_port = -1)
      : ends(static_cast<int>(ends_of.size()) + (closure_port >= 0 ? 1 : 0)), node(make_node(j)) {
    ends.declare(blocks);
    const Eigen::Matrix3d frames[] = {Eigen::Matrix3d::Identity(),
                                      rotation(1.5707963267948966, Eigen::Vector3d::UnitX()),
                                      rotation(0.7, Eigen::Vector3d(1.0, -2.0, 0.5))};
    for (std::size_t a = 0; a < ends_of.size(); ++a) {
      CablePort port;
      port.end = ends_of[a];
      port.node = ends.nodes[a];
      port.frame = frames[a % 3];
      node->attach(port);
    }
    if (closure_port >= 0) {
      cable = std::make_unique<FakeCable>(
          std::vector<UnknownBlock>{ends.nodes[closure_port], ends.nodes.back()}, frames[2]);
      closure.legs.push_back({cable.get(), -1.0});
      closure.target = Eigen::Vector3d(3.0, -4.0, 12.0);
      node->ports_mutable()[closure_port].closure = &closure;
    }
    node->declare(blocks);
  }
  int size() const { return 6 * static_cast<int>(ends.nodes.size()); }
};

/// Random cable-end states: small tension, angles anywhere useful, and velocity components
/// of 0.5..1.5 m/s with random signs (or exactly zero). |V| >= 0.87 m/s keeps the
/// truncation error of the differences of the quadratic drag, (h/|V|)^2, small.
Eigen::VectorXd random_state(int n, std::mt19937& rng, bool zero_velocity) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto speed = [&] { return zero_velocity ? 0.0 : std::copysign(1.0 + 0.5 * u(rng), u(rng)); };
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; i += 6) {
    x[i + kTension] = 300.0 + 250.0 * u(rng);
    x[i + kVt] = speed();
    x[i + kVn] = speed();
    x[i + kVb] = speed();
    x[i + kTheta] = 3.0 * u(rng);
    x[i + kPhi] = 1.2 * u(rng);
  }
  return x;
}

const TimeLevels kTransient{Mode::kTransient, 1.2, 1.5, 1.0 / 0.3, 0.5, 0.5};
const TimeLevels kOffCentred{Mode::kTransient, 1.2, 1.5, 1.0 / 0.3, 0.55, 0.45};
const TimeLevels kStage{Mode::kTransient, 1.2, 1.5, 1.0 / 0.3, 1.0, 0.0, true};  // model.md M47
const TimeLevels kPseudoSteady{Mode::kSteady, 0.0, 0.0, 1.0 / 20.0, 1.0, 0.0};
const TimeLevels kSteady{Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};

/// Runs every check at one state, with the shared checker (solver/jacobian_check): at zero
/// velocity the drag -c |V| V has zero derivative while its central difference is c h (C1,
/// not C2); the checker's extrapolation (4 D(h/4) - D(h))/3 is exact there, so zero-velocity
/// states are held to the same bound as the others.
void check_rig(const Rig& rig, const TimeLevels& tl, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old) {
  const Environment env;
  DenseEvaluator ev(rig.blocks, {&rig.ends, rig.node.get()});
  // Relative step of the central differences. The harness floor for a near-zero entry is
  // 1e-6 * (row scale / column scale). Rounding noise (eps |r| / 2h, |r| up to the row scale)
  // wants a large h, the truncation error of the quadratic drag (h^2 c / |V|) a small one;
  // h = 1e-4 (steps 1e-6 .. 1e-3 x scale) balances them (the default 1e-6 drowns near-zero
  // entries in noise).
  const double h = 1e-4;
  std::string where;
  CHECK(ev.couplings_cover(central_difference_jacobian(ev, tl, env, x, x_old, h), 1e-12, &where));
  INFO(where);
  const JacobianCheck c = check_jacobian(ev, rig.blocks, tl, env, x, x_old, h);
  INFO(c.worst << " (" << c.max_error << ")");
  CHECK(c.finite);
  CHECK(c.max_error < 1e-6);
}

/// Checks a rig at random states (and at zero velocity) in every kind of evaluation.
void check_all_levels(const Rig& rig, unsigned seed) {
  std::mt19937 rng(seed);
  for (const TimeLevels& tl : {kTransient, kOffCentred, kStage, kPseudoSteady, kSteady}) {
    for (int trial = 0; trial < 3; ++trial) {
      const bool zero = trial == 2;
      const Eigen::VectorXd x = random_state(rig.size(), rng, zero);
      const Eigen::VectorXd x_old = random_state(rig.size(), rng, zero);
      INFO("mode " << (tl.steady() ? "steady" : "transient") << " inv_dt " << tl.inv_dt << " trial "
                   << trial);
      check_rig(rig, tl, x, x_old);
    }
  }
}

const Json kShip = {{"id", "ship"},
                    {"type", "ship"},
                    {"position", {1.0, 2.0, 3.0}},
                    {"motion",
                     {{"type", "wave_path"},
                      {"speed", 6.28},
                      {"wave_amplitude", 1.0},
                      {"sway_amplitude", 8.0},
                      {"heave_phase", 40.0},
                      {"ramp_time", 5.0}}}};

}  // namespace

TEST_CASE("ship and anchor: autodiff Jacobian matches central differences", "[conformance]") {
  SECTION("ship towing two cables, one of each orientation") {
    Rig rig(kShip, {CableEnd::kStart, CableEnd::kEnd});
    check_all_levels(rig, 1);
  }
  SECTION("ship with a steady closure on port 1") {
    Rig rig(kShip, {CableEnd::kStart, CableEnd::kStart}, 1);
    check_all_levels(rig, 2);
  }
  SECTION("anchor with a steady closure") {
    Rig rig({{"id", "a"}, {"type", "anchor"}, {"position", {0.0, 0.0, 100.0}}}, {CableEnd::kEnd}, 0);
    check_all_levels(rig, 3);
  }
}

namespace {

const Json kLumpedJunction = {{"id", "j"},          {"type", "junction"},        {"mass", 50.0},
                              {"added_mass", 10.0}, {"weight_in_water", -300.0}, {"drag_area", 0.2}};
const Json kDrogue = {{"id", "d"}, {"type", "drogue"}, {"drag_coefficient", 1.2}, {"area", 0.3}};

}  // namespace

TEST_CASE("point bodies: autodiff Jacobian matches central differences", "[conformance]") {
  SECTION("ball depressor on a cable end") {
    Rig rig({{"id", "ball"}, {"type", "ball_depressor"}, {"diameter", 0.85}, {"weight_in_water", 19620.0}},
            {CableEnd::kEnd});
    check_all_levels(rig, 4);
  }
  SECTION("ball depressor on a cable start") {
    Rig rig({{"id", "ball"}, {"type", "ball_depressor"}, {"diameter", 0.5}, {"weight_in_water", 500.0}},
            {CableEnd::kStart});
    check_all_levels(rig, 5);
  }
  SECTION("junction of three ends with a lumped body and a closure on port 2") {
    Rig rig(kLumpedJunction, {CableEnd::kEnd, CableEnd::kStart, CableEnd::kStart}, 2);
    check_all_levels(rig, 6);
  }
  SECTION("massless junction of two ends") {
    Rig rig({{"id", "j"}, {"type", "junction"}}, {CableEnd::kEnd, CableEnd::kStart});
    check_all_levels(rig, 7);
  }
  SECTION("drogue on a cable tail") {
    Rig rig(kDrogue, {CableEnd::kEnd});
    check_all_levels(rig, 8);
  }
  // The drag reads the velocity through the water (docs/model.md M34); the water's velocity
  // is a constant of the evaluation (M36), so these are the same checks in a current.
  SECTION("drogue in a current") {
    Rig rig(kDrogue, {CableEnd::kEnd});
    rig.node->set_water_velocity(Eigen::Vector3d(0.6, -0.4, 0.1));
    check_all_levels(rig, 9);
  }
  SECTION("junction with a lumped body in a current") {
    Rig rig(kLumpedJunction, {CableEnd::kEnd, CableEnd::kStart});
    rig.node->set_water_velocity(Eigen::Vector3d(-0.3, 0.8, 0.0));
    check_all_levels(rig, 10);
  }
  // In waves the water differs between the levels and accelerates (M44, M45): still constants
  // of the evaluation.
  SECTION("junction with a lumped body in waves") {
    Rig rig(kLumpedJunction, {CableEnd::kEnd, CableEnd::kStart});
    rig.node->set_water({{-0.3, 0.8, 0.0}, {0.4, -0.2, 0.3}, {0.2, 0.1, -0.5}, {-0.6, 0.3, 0.2}});
    check_all_levels(rig, 11);
  }
}

TEST_CASE("point body declares the equations the port count requires", "[conformance]") {
  // model.md section 3.5: a junction of k ends supplies 3k equations, a one-port body 3.
  Rig junction({{"id", "j"}, {"type", "junction"}}, {CableEnd::kEnd, CableEnd::kStart, CableEnd::kStart});
  CHECK(junction.blocks.equations().size() == 3);
  for (const auto& e : junction.blocks.equations()) CHECK(e.size() == 3);
  CHECK(junction.blocks.equations().back().scales[0] == 1000.0);
  Rig ball({{"id", "b"}, {"type", "ball_depressor"}, {"diameter", 0.85}, {"weight_in_water", 19620.0}},
           {CableEnd::kEnd});
  REQUIRE(ball.blocks.equations().size() == 1);
  CHECK(ball.blocks.equations()[0].scales[0] == 19620.0);
  Rig ship(kShip, {CableEnd::kStart, CableEnd::kStart, CableEnd::kEnd}, 1);
  REQUIRE(ship.blocks.equations().size() == 3);
  // The closure's cable shares the port's node: it is read once, plus the extra node.
  CHECK(ship.blocks.equations()[1].reads.size() == 2);
  CHECK(ship.blocks.equations()[0].reads.size() == 1);
}

}  // namespace cablenet
