// Conformance of the cable element (elements/cable): autodiff Jacobian against central
// differences, and no dependence outside the declared couplings, over the states and
// evaluation modes the solver uses (model.md 3, 3.1, 3.2), the option variants of
// model.md 2.3 and a rotated angle frame (model.md 1.2). Also the chord of add_chord.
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

/// The paper's primary cable (paper-case.md).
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

  explicit Rig(CableOptions opts, bool with_probe = false) {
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
TimeLevels steady(double inv_dt) { return {Mode::kSteady, 0.0, 0.0, inv_dt, 1.0, 0.0}; }

/// Central-difference Jacobian with steps h * scale_k (the checker's convention).
Eigen::MatrixXd fd_jacobian(const Rig& rig, const TimeLevels& tl, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& x_old, double h = 1e-6) {
  const auto& scales = rig.ev->dofs().unknown_scales();
  Eigen::MatrixXd J(rig.ev->dofs().equations(), x.size());
  for (int c = 0; c < x.size(); ++c) {
    const double step = h * scales[c];
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += step;
    xm[c] -= step;
    J.col(c) =
        (rig.ev->residual(tl, rig.env, xp, x_old) - rig.ev->residual(tl, rig.env, xm, x_old)) / (2.0 * step);
  }
  return J;
}

/// A sharper comparison than plain central differences, with the checker's error measure
/// |J_ad - J_fd| / (|J_fd| + 1e-6 eq_scale/unknown_scale). Central differences D(h) at
/// h = 1e-6 carry round-off of order eps |r| / h, which is above that floor once T >> T_ref
/// (brief: T up to 1e5 N), and at a zero velocity the quadratic drag x|x| makes D(h) = c h
/// (first order). Here, at h = 1e-3: Richardson (4 D(h/2) - D(h))/3 removes the h^2 error of
/// smooth entries, 2 D(h/2) - D(h) removes the exact c h of a drag kink; an entry passes
/// with the better of the two (both are consistent estimates of the same derivative, so a
/// wrong autodiff entry fails both).
double best_fd_error(const Rig& rig, const TimeLevels& tl, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& x_old, std::string* worst) {
  Eigen::MatrixXd ad;
  rig.ev->residual(tl, rig.env, x, x_old, ad);
  const Eigen::MatrixXd d1 = fd_jacobian(rig, tl, x, x_old, 1e-3), d2 = fd_jacobian(rig, tl, x, x_old, 5e-4);
  const Eigen::MatrixXd rich = (4.0 * d2 - d1) / 3.0, kink = 2.0 * d2 - d1;
  const auto& us = rig.ev->dofs().unknown_scales();
  const auto& es = rig.ev->dofs().equation_scales();
  double out = 0.0;
  for (int i = 0; i < ad.rows(); ++i)
    for (int c = 0; c < ad.cols(); ++c) {
      const double floor = 1e-6 * es[i] / us[c];
      const double e = std::min(std::abs(ad(i, c) - rich(i, c)) / (std::abs(rich(i, c)) + floor),
                                std::abs(ad(i, c) - kink(i, c)) / (std::abs(kink(i, c)) + floor));
      if (!(e <= out)) {
        out = e;
        *worst = rig.ev->dofs().describe_equation(rig.blocks, i) + " / " +
                 rig.ev->dofs().describe_unknown(rig.blocks, c);
      }
    }
  return out;
}

/// The shared checker at its default step: one ulp of a 6 m/s velocity over the 2e-6 step
/// is already 4.4e-4 of its floor for an entry that is exactly zero (e.g. the x row of
/// dV/dphi for a tow along x), so it cannot be held to 1e-6 here; a wrong term gives O(1).
constexpr double kCheckerTolerance = 1e-3;
/// The sharpened comparison (observed worst: 1.3e-6 smooth states, 5e-6 at the drag kinks).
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
  std::string worst;
  const double best = best_fd_error(rig, tl, x, x_old, &worst);
  INFO("sharpened worst: " << worst);
  CHECK(best < kBestTolerance);
  std::string where;
  const bool covered = rig.ev->couplings_cover(fd_jacobian(rig, tl, x, x_old), 1e-9, &where);
  INFO(where);
  CHECK(covered);
}

/// The states of the brief for one option set, in all three evaluation modes.
void check_all_states(const CableOptions& opts, const std::string& label) {
  Rig rig(opts);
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
    rig.cable->guess_from(CableEnd::kEnd, {-7000.0, 300.0, -19620.0}, {-6.28, 0.4, 0.0}, x.data(),
                          rig.offsets());
    cases.push_back({"steady tow guess", {x, nudged(x, rng, 0.02)}});
  }
  {
    // In-line tow guess: vb = 0 and theta = 0 exactly where C = I (a zero cross-flow
    // component in every binormal drag term).
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
    rig.cable->guess_from(CableEnd::kEnd, {-7000.0, 0.0, -19620.0}, {-6.28, 0.0, 0.0}, x.data(),
                          rig.offsets());
    cases.push_back({"in-line tow guess", {x, x}});
  }
  for (const auto& [name, xs] : cases) {
    const std::string what = label + ", " + name;
    const bool kinks = name == "zero velocities";
    check_state(rig, transient(), xs.first, xs.second, what, kinks);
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
    // Value: the probe adds -(R_N - R_0) (sign -1) with the trapezoidal shape of model.md 2.4.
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
