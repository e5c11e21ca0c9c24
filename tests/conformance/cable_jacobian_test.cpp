// Conformance of the cable element (elements/cable): autodiff Jacobian against central
// differences, and no dependence outside the declared couplings, over the states and
// evaluation modes the solver uses (model.md M2, M4, M16), the option variants of
// model.md M14 and a rotated angle frame (model.md M11). Also the chord of add_chord.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "elements/cable/cable.hpp"
#include "solver/jacobian_check.hpp"

namespace cablenet {
namespace {

/// The paper's primary cable (docs/model.md section 11).
CableProperties paper_cable() { return {2.7, 0.02, 0.02, 2.0, 2.0e7}; }

/// A 3-row equation block owned by the test, reading every node of the cable: the chord.
class ChordProbe final : public Element {
 public:
  ChordProbe(const Cable& cable, double sign) : Element("probe", "/test"), cable_(cable), sign_(sign) {}
  std::string_view type() const override { return "chord_probe"; }
  void declare(BlockRegistry& blocks) override {
    eq_ = blocks.add_equations(*this, "chord", {"x", "y", "z"}, {1.0, 1.0, 1.0}, cable_.node_blocks());
  }
  void evaluate(const EvalContext& ctx, ResidualSink& sink) const override {
    cable_.add_chord(ctx, sink, eq_, sign_);
  }

 private:
  const Cable& cable_;
  double sign_;
  EquationBlock eq_;
};

/// A cable with its blocks declared and a dense evaluator over it (and optional probe).
struct Rig {
  Environment env;
  BlockRegistry blocks;
  std::unique_ptr<Cable> cable;
  std::unique_ptr<ChordProbe> probe;
  std::unique_ptr<DenseEvaluator> ev;

  explicit Rig(CableOptions opts, bool with_probe = false, Current current = {}, Waves waves = {}) {
    env.current = std::move(current);
    env.waves = std::move(waves);
    cable = std::make_unique<Cable>("c", "/cables/0", paper_cable(),
                                    std::vector<double>{70.0, 130.0, 40.0, 210.0, 100.0}, env, opts);
    cable->declare(blocks);
    std::vector<const Element*> elements{cable.get()};
    if (with_probe) {
      probe = std::make_unique<ChordProbe>(*cable, -1.0);
      probe->declare(blocks);
      elements.push_back(probe.get());
    }
    ev = std::make_unique<DenseEvaluator>(blocks, elements);
  }
  int n() const { return ev->dofs().unknowns(); }
  const std::vector<int>& offsets() const { return ev->dofs().unknown_offsets(); }
};

/// Random node states: T in [t_lo, t_hi], velocities in [-3, 3], theta in [-4, 4], phi in [-1.4, 1.4].
Eigen::VectorXd random_state(int n, std::mt19937& rng, double t_lo = 100.0, double t_hi = 1e5) {
  std::uniform_real_distribution<double> tension(t_lo, t_hi), vel(-3.0, 3.0), th(-4.0, 4.0), ph(-1.4, 1.4);
  Eigen::VectorXd x(n);
  for (int k = 0; k < n / kCableUnknowns; ++k) {
    double* y = x.data() + kCableUnknowns * k;
    y[kTension] = tension(rng);
    y[kVt] = vel(rng);
    y[kVn] = vel(rng);
    y[kVb] = vel(rng);
    y[kTheta] = th(rng);
    y[kPhi] = ph(rng);
  }
  return x;
}

/// A distinct previous level: the state nudged by up to `amount` (relative for T).
Eigen::VectorXd nudged(const Eigen::VectorXd& x, std::mt19937& rng, double amount,
                       bool keep_velocity = false) {
  std::uniform_real_distribution<double> u(-amount, amount);
  Eigen::VectorXd out = x;
  for (int i = 0; i < x.size(); ++i) {
    const int c = i % kCableUnknowns;
    if (c == kTension)
      out[i] *= 1.0 + u(rng);
    else if (!keep_velocity || (c != kVt && c != kVn && c != kVb))
      out[i] += u(rng);
  }
  return out;
}

TimeLevels transient() { return {Mode::kTransient, 0.0, 0.3, 1.0 / 0.3, 0.5, 0.5}; }
/// A stage of the three-stage scheme (model.md M47): the time differences in their stage form.
TimeLevels stage() { return {Mode::kTransient, 0.0, 0.3, 1.0 / 0.3, 1.0, 0.0, true}; }
TimeLevels steady(double inv_dt) { return {Mode::kSteady, 0.0, 0.0, inv_dt, 1.0, 0.0}; }

/// The shared checker (solver/jacobian_check) at a larger step, h = 1e-3: its steps
/// 1e-5 .. 1e-2 x scale avoid the round-off eps |r| / h that the default 1e-6 carries once
/// T >> T_ref (T up to 1e5 N here), and its extrapolation is exact at the quadratic drag's
/// kink at zero velocity, so zero-velocity states need no allowance. The same metric
/// |J_ad - J_fd| / (|J_fd| + 1e-6 eq_scale/unknown_scale) as at the default step.
constexpr double kSharpStep = 1e-3;

/// The shared checker at its default step: one ulp of a 6 m/s velocity over the 2e-6 step
/// is already 4.4e-4 of its floor for an entry that is exactly zero (e.g. the x row of
/// dV/dphi for a tow along x), so it cannot be held to 1e-6 here; a wrong term gives O(1).
constexpr double kCheckerTolerance = 1e-3;
/// The checker at kSharpStep (a wrong term gives O(1)).
constexpr double kBestTolerance = 1e-5;

/// Runs the checkers and the coupling check in one evaluation mode; reports on failure.
/// `kinks`: some velocity is exactly zero (quadratic drag at its kink).
void check_state(const Rig& rig, const TimeLevels& tl, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                 const std::string& what, bool kinks = false) {
  INFO(what << " (mode " << (tl.steady() ? "steady" : "transient") << ", inv_dt " << tl.inv_dt << ")");
  const JacobianCheck jc = check_jacobian(*rig.ev, rig.blocks, tl, rig.env, x, x_old);
  CHECK(jc.finite);
  if (!kinks) {
    INFO("checker worst: " << jc.worst);
    CHECK(jc.max_error < kCheckerTolerance);
  }
  const JacobianCheck sharp = check_jacobian(*rig.ev, rig.blocks, tl, rig.env, x, x_old, kSharpStep);
  INFO("checker at h = " << kSharpStep << " worst: " << sharp.worst << " (" << sharp.max_error << ")");
  CHECK(sharp.max_error < kBestTolerance);
  std::string where;
  const bool covered =
      rig.ev->couplings_cover(central_difference_jacobian(*rig.ev, tl, rig.env, x, x_old), 1e-9, &where);
  INFO(where);
  CHECK(covered);
}

/// The states of the brief for one option set, in all three evaluation modes.
/// In a current or waves, mesh node k reads the water at (40 k, -15 k, 25 k) m (docs/model.md
/// M36: a constant of the evaluation per node, different from node to node; in waves different
/// at the two levels, with an acceleration, M44).
void check_all_states(const CableOptions& opts, const std::string& label, const Current& current = {},
                      const Waves& waves = {}) {
  Rig rig(opts, false, current, waves);
  if (!rig.env.still()) {
    std::vector<WaterLevels> water;
    for (std::size_t k = 0; k < rig.cable->node_blocks().size(); ++k)
      water.push_back(rig.env.water_at(Eigen::Vector3d(40.0 * k, -15.0 * k, 25.0 * k), 0.0, 0.3));
    rig.cable->set_water(water);
  }
  std::mt19937 rng(12345);
  std::vector<std::pair<std::string, std::pair<Eigen::VectorXd, Eigen::VectorXd>>> cases;
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd x = random_state(rig.n(), rng);
    cases.push_back({"random state " + std::to_string(k), {x, random_state(rig.n(), rng)}});
  }
  {
    Eigen::VectorXd x = random_state(rig.n(), rng);
    for (int i = 0; i < x.size(); ++i)
      if (i % kCableUnknowns >= kVt && i % kCableUnknowns <= kVb) x[i] = 0.0;
    cases.push_back({"zero velocities", {x, nudged(x, rng, 0.05, true)}});
  }
  {
    Eigen::VectorXd x = random_state(rig.n(), rng, 1e-3, 1e-3);
    cases.push_back({"small tension", {x, nudged(x, rng, 0.05)}});
  }
  {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
    rig.cable->guess_from(CableEnd::kEnd, {-7000.0, 300.0, -19620.0}, {-6.28, 0.4, 0.0}, 0.0, x.data(),
                          rig.offsets());
    cases.push_back({"steady tow guess", {x, nudged(x, rng, 0.02)}});
  }
  {
    // In-line tow guess: vb = 0 and theta = 0 exactly where C = I (a zero cross-flow
    // component in every binormal drag term).
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
    rig.cable->guess_from(CableEnd::kEnd, {-7000.0, 0.0, -19620.0}, {-6.28, 0.0, 0.0}, 0.0, x.data(),
                          rig.offsets());
    cases.push_back({"in-line tow guess", {x, x}});
  }
  for (const auto& [name, xs] : cases) {
    const std::string what = label + ", " + name;
    const bool kinks = name == "zero velocities";
    check_state(rig, transient(), xs.first, xs.second, what, kinks);
    check_state(rig, stage(), xs.first, xs.second, what + ", stage", kinks);
    check_state(rig, steady(0.0), xs.first, xs.second, what, kinks);
    check_state(rig, steady(0.1), xs.first, xs.second, what, kinks);
  }
}

}  // namespace

TEST_CASE("cable Jacobian: autodiff equals central differences, default options", "[conformance]") {
  check_all_states(CableOptions{}, "C = I");
}

TEST_CASE("cable Jacobian: horizontal pole angle frame", "[conformance]") {
  CableOptions o;
  o.angle_frame = angle_frame_from_pole({1.0, 0.0, 0.0});
  check_all_states(o, "pole i");
  o.angle_frame = angle_frame_from_pole({0.3, -1.0, 0.2});
  check_all_states(o, "oblique pole");
}

TEST_CASE("cable Jacobian: paper T-dot terms and normal-acceleration added mass", "[conformance]") {
  CableOptions paper;
  paper.paper_tdot_terms = true;
  check_all_states(paper, "paper_tdot_terms");
  CableOptions na;
  na.normal_acceleration_added_mass = true;
  check_all_states(na, "normal_acceleration");
  CableOptions both = na;
  both.paper_tdot_terms = true;
  both.angle_frame = angle_frame_from_pole({0.0, 1.0, 0.0});
  check_all_states(both, "both flags, pole j");
}

TEST_CASE("cable Jacobian: in a uniform and in a sheared current (model.md M34)", "[conformance]") {
  check_all_states(CableOptions{}, "uniform current", Current::uniform({1.2, -0.7, 0.1}));
  Current sheared;
  sheared.depths = {0.0, 30.0, 90.0};
  sheared.velocities = {{1.5, 0.4, 0.0}, {0.6, -0.3, 0.05}, {0.0, 0.0, 0.0}};
  check_all_states(CableOptions{}, "sheared current", sheared);
  CableOptions o;
  o.angle_frame = angle_frame_from_pole({0.3, -1.0, 0.2});
  o.normal_acceleration_added_mass = true;
  check_all_states(o, "sheared current, oblique pole, normal acceleration", sheared);
}

TEST_CASE("cable Jacobian: in waves and a current (model.md M44, M45)", "[conformance]") {
  Waves sea;
  sea.components = {{2.0, 9.0, 0.5, 0.3}, {0.7, 5.0, 2.0, 1.0}};
  sea.ramp_time = 0.0;
  check_all_states(CableOptions{}, "waves", {}, sea);
  CableOptions o;
  o.angle_frame = angle_frame_from_pole({0.3, -1.0, 0.2});
  check_all_states(o, "waves in a uniform current, oblique pole", Current::uniform({1.2, -0.7, 0.1}), sea);
}

TEST_CASE("cable Jacobian: off-centred weights (alpha = 0.55)", "[conformance]") {
  Rig rig(CableOptions{});
  std::mt19937 rng(7);
  const Eigen::VectorXd x = random_state(rig.n(), rng), x_old = random_state(rig.n(), rng);
  check_state(rig, {Mode::kTransient, 0.0, 20.0, 1.0 / 20.0, 0.55, 0.45}, x, x_old, "alpha 0.55");
}

TEST_CASE("cable chord: Jacobian and value against shape()", "[conformance]") {
  CableOptions o;
  o.angle_frame = angle_frame_from_pole({1.0, 0.5, 0.0});
  Rig rig(o, /*with_probe=*/true);
  std::mt19937 rng(99);
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd x = random_state(rig.n(), rng), x_old = random_state(rig.n(), rng);
    check_state(rig, steady(0.0), x, x_old, "chord " + std::to_string(k));
    check_state(rig, transient(), x, x_old, "chord, transient " + std::to_string(k));
    // Value: the probe adds -(R_N - R_0) (sign -1) with the trapezoidal shape of model.md M5.
    const Eigen::VectorXd r = rig.ev->residual(steady(0.0), rig.env, x, x_old);
    std::vector<Eigen::Vector3d> pos;
    std::vector<double> ten;
    const Eigen::Vector3d start(1.0, -2.0, 3.0);
    rig.cable->shape(StateView(rig.offsets(), x.data(), x_old.data()), start, pos, ten);
    const Eigen::Vector3d chord = r.tail<3>();
    CHECK((chord + (pos.back() - pos.front())).norm() < 1e-11 * rig.cable->length());
    CHECK(ten.back() == x[x.size() - kCableUnknowns + kTension]);
  }
}

}  // namespace cablenet
