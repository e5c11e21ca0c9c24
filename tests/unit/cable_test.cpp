// Unit tests of the cable element (elements/cable): the residual against an independent
// transcription of model.md M14 / M2 / M4, rigid translation as an exact discrete steady
// state (model.md M4), the steady guess against the critical angle of model.md M18 and
// against the discrete residual, positions (model.md M5), the catenary guess and the
// JSON factory.
#include "elements/cable/cable.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/autodiff.hpp"
#include "core/diagnostics.hpp"
#include "core/params.hpp"
#include "core/registry.hpp"
#include "solver/jacobian_check.hpp"

namespace cablenet {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRho = 1025.0, kG = 9.81;

/// The paper's primary cable (model.md section 11).
CableProperties primary() { return {2.7, 0.02, 0.02, 2.0, 2.0e7}; }
/// The paper's tow speed and the depressor ball's load (model.md section 11): drag 1/2 rho C_DD S_D V0^2.
constexpr double kV0 = 6.28;
const double kBallDrag = 0.5 * kRho * 0.5 * (kPi * 0.425 * 0.425) * kV0 * kV0;
constexpr double kBallWeight = 19620.0;

/// A cable, its blocks and a dense evaluator over it and any extra elements.
struct Rig {
  Environment env;
  BlockRegistry blocks;
  std::unique_ptr<Cable> cable;
  std::vector<std::unique_ptr<Element>> extra;
  std::unique_ptr<DenseEvaluator> ev;

  Rig(CableProperties props, std::vector<double> ds, CableOptions opts = {}) {
    cable = std::make_unique<Cable>("c", "/cables/0", props, std::move(ds), env, opts);
    cable->declare(blocks);
  }
  void finish() {
    std::vector<const Element*> all{cable.get()};
    for (auto& e : extra) {
      e->declare(blocks);
      all.push_back(e.get());
    }
    ev = std::make_unique<DenseEvaluator>(blocks, all);
  }
  int n() const { return ev->dofs().unknowns(); }
  const std::vector<int>& offsets() const { return ev->dofs().unknown_offsets(); }
  Eigen::VectorXd residual(const TimeLevels& tl, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& x_old) const {
    return ev->residual(tl, env, x, x_old);
  }
  /// max_i |r_i| / scale_i over the cable's rows (rows 0 .. 6N-1).
  double scaled_max(const Eigen::VectorXd& r, int first = 0, int count = -1) const {
    const auto& s = ev->dofs().equation_scales();
    double m = 0.0;
    const int end = count < 0 ? static_cast<int>(r.size()) : first + count;
    for (int i = first; i < end; ++i) m = std::max(m, std::abs(r[i]) / s[i]);
    return m;
  }
};

std::vector<double> uniform(double L, int n) { return std::vector<double>(n, L / n); }

TimeLevels transient(double alpha, double dt) {
  return {Mode::kTransient, 0.0, dt, 1.0 / dt, alpha, 1.0 - alpha};
}
TimeLevels steady() { return {Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0}; }

// ---- independent transcription of model.md M14 (C = I) ------------------------------

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct ModelMatrices {
  Mat6 M, N;
  Vec6 Q;
};

/// M, N, Q of model.md M14 at one node, as printed there (rows in the paper's order).
ModelMatrices model_matrices(const CableProperties& p, const double* y, bool paper, bool normal_acc) {
  const double A = kPi * p.diameter * p.diameter / 4.0, m = p.mass_per_length, m1 = m + kRho * A;
  const double w = (m - kRho * A) * kG, e = 1.0 / p.axial_stiffness;
  const double T = y[0], vt = y[1], vn = y[2], vb = y[3], ph = y[5];
  const double cp = std::cos(ph), sp = std::sin(ph), s = std::sqrt(1.0 + e * T), un = std::hypot(vn, vb);
  ModelMatrices out;
  out.M << 1, 0, 0, 0, 0, 0,             //
      0, 1, 0, 0, vb * cp, -vn,          //
      0, 0, 1, 0, -vb * sp, vt,          //
      0, 0, 0, 1, vn * sp - vt * cp, 0,  //
      0, 0, 0, 0, -T * cp, 0,            //
      0, 0, 0, 0, 0, T;
  const double ntt = paper ? -m * e * vt / (1 + e * T) : 0.0;
  const double nbt = paper ? -e * m1 * vb / (1 + e * T) : 0.0;
  const double nnt = paper ? -e * m1 * vn / (1 + e * T) : 0.0;
  out.N << ntt, m, 0, 0, m1 * vb * cp, -m1 * vn,     //
      e, 0, 0, 0, 0, 0,                              //
      0, 0, 0, 0, 0, 1 + e * T,                      //
      0, 0, 0, 0, -(1 + e * T) * cp, 0,              //
      nbt, 0, 0, m1, m1 * vn * sp - m * vt * cp, 0,  //
      nnt, 0, m1, 0, -m1 * vb * sp, m * vt;
  if (normal_acc) {
    out.N(0, 4) = m * vb * cp;
    out.N(0, 5) = -m * vn;
    out.N(4, 4) = m1 * (vn * sp - vt * cp);
    out.N(5, 5) = m1 * vt;
  }
  const double ct = 0.5 * kRho * kPi * p.diameter * p.tangential_drag,
               cn = 0.5 * kRho * p.diameter * p.normal_drag;
  out.Q << -w * sp + ct * vt * std::abs(vt) * s, 0, 0, 0, cn * vb * un * s, -w * cp + cn * vn * un * s;
  return out;
}

/// Velocity [D](vt, vn, vb) with [D] as printed in model.md M11, and (1+eT) t.
Eigen::Vector3d model_velocity(const double* y) {
  const double ct = std::cos(y[4]), st = std::sin(y[4]), cp = std::cos(y[5]), sp = std::sin(y[5]);
  Eigen::Matrix3d D;
  D << ct * cp, -ct * sp, st, st * cp, -st * sp, -ct, sp, cp, 0;
  return D * Eigen::Vector3d(y[1], y[2], y[3]);
}
Eigen::Vector3d model_stretched_tangent(const CableProperties& p, const double* y) {
  const double ct = std::cos(y[4]), st = std::sin(y[4]), cp = std::cos(y[5]), sp = std::sin(y[5]);
  return (1.0 + y[0] / p.axial_stiffness) * Eigen::Vector3d(ct * cp, st * cp, sp);
}

/// Segment residual of paper eq. 33 times dS/4 (rows 1, 5, 6) and model.md M4 times dS/2
/// (compatibility), alpha = 0.5, in the element's row order.
Vec6 model_segment(const CableProperties& p, double ds, double dt, const double* y0, const double* y1,
                   const double* o0, const double* o1, bool paper, bool na) {
  using V6 = Eigen::Map<const Vec6>;
  const ModelMatrices a = model_matrices(p, y0, paper, na), b = model_matrices(p, y1, paper, na);
  const ModelMatrices ao = model_matrices(p, o0, paper, na), bo = model_matrices(p, o1, paper, na);
  const Vec6 box = (b.M + a.M) * (V6(y1) - V6(y0)) / ds + (bo.M + ao.M) * (V6(o1) - V6(o0)) / ds -
                   (b.N + bo.N) * (V6(y1) - V6(o1)) / dt - (a.N + ao.N) * (V6(y0) - V6(o0)) / dt -
                   (a.Q + b.Q + ao.Q + bo.Q);
  const Eigen::Vector3d comp =
      (model_velocity(y1) - model_velocity(y0) + model_velocity(o1) - model_velocity(o0)) / ds -
      (model_stretched_tangent(p, y1) - model_stretched_tangent(p, o1) + model_stretched_tangent(p, y0) -
       model_stretched_tangent(p, o0)) /
          dt;
  Vec6 out;
  out << ds / 4 * box[0], ds / 2 * comp[0], ds / 2 * comp[1], ds / 2 * comp[2], ds / 4 * box[4],
      ds / 4 * box[5];
  return out;
}

Eigen::VectorXd random_state(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> T(500.0, 5e4), v(-3.0, 3.0), th(-3.0, 3.0), ph(-1.3, 1.3);
  Eigen::VectorXd x(n);
  for (int k = 0; k < n; k += kCableUnknowns) {
    x[k + kTension] = T(rng);
    x[k + kVt] = v(rng);
    x[k + kVn] = v(rng);
    x[k + kVb] = v(rng);
    x[k + kTheta] = th(rng);
    x[k + kPhi] = ph(rng);
  }
  return x;
}

/// Test-side boundary conditions at the cable's end node (model.md M20): the body there needs
/// the cable to pull on it with `pull` (3 rows) and moves with velocity U (3 rows).
class TowedEnd final : public Element {
 public:
  TowedEnd(const Cable& cable, const Eigen::Vector3d& pull, const Eigen::Vector3d& U)
      : Element("body", "/test"), cable_(cable), pull_(pull), u_(U) {}
  std::string_view type() const override { return "towed_end"; }
  void declare(BlockRegistry& blocks) override {
    const double t = cable_.tension_scale();
    eq_ = blocks.add_equations(*this, "end", {"fx", "fy", "fz", "vx", "vy", "vz"}, {t, t, t, 1, 1, 1},
                               {cable_.port(CableEnd::kEnd).node});
  }
  void evaluate(const EvalContext& ctx, ResidualSink& sink) const override {
    const CablePort port = cable_.port(CableEnd::kEnd);
    add_autodiff<kCableUnknowns>(ctx, sink, eq_, {port.node}, [&](const auto* y, auto* r) {
      const auto f = port_pull(port, y);
      const auto v = port_velocity(port, y);
      for (int i = 0; i < 3; ++i) {
        r[i] = f[i] - pull_[i];
        r[3 + i] = v[i] - u_[i];
      }
    });
  }

 private:
  const Cable& cable_;
  Eigen::Vector3d pull_, u_;
  EquationBlock eq_;
};

/// Dense Newton on the steady equations from x; returns the final scaled update.
double newton(const Rig& rig, Eigen::VectorXd& x, int max_iter = 30) {
  const auto& us = rig.ev->dofs().unknown_scales();
  double last = 1.0;
  for (int it = 0; it < max_iter && last > 1e-13; ++it) {
    Eigen::MatrixXd J;
    const Eigen::VectorXd r = rig.ev->residual(steady(), rig.env, x, x, J);
    const Eigen::VectorXd dx = J.partialPivLu().solve(-r);
    x += dx;
    last = 0.0;
    for (int i = 0; i < dx.size(); ++i) last = std::max(last, std::abs(dx[i]) / us[i]);
  }
  return last;
}

/// Writes the guess_from state of a tow at U with the body's pull at the cable end.
Eigen::VectorXd tow_guess(const Rig& rig, const Eigen::Vector3d& pull, const Eigen::Vector3d& U,
                          Eigen::Vector3d* top_pull = nullptr) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  const Eigen::Vector3d p = rig.cable->guess_from(CableEnd::kEnd, pull, U, 0.0, x.data(), rig.offsets());
  if (top_pull) *top_pull = p;
  return x;
}

/// The ball's pull for a tow at V0 along -i: the cable must balance drag (+i) and weight (+k).
Eigen::Vector3d ball_pull() { return {-kBallDrag, 0.0, -kBallWeight}; }

}  // namespace

TEST_CASE("cable residual equals paper eq. 33 and model.md M4 (alpha 0.5) and the steady form", "[unit]") {
  CableProperties props = primary();
  props.axial_stiffness = 2e5;  // make the elastic terms visible
  const std::vector<double> ds{12.0, 30.0, 7.0};
  for (int variant = 0; variant < 3; ++variant) {
    CableOptions o;
    o.paper_tdot_terms = variant == 1;
    o.normal_acceleration_added_mass = variant == 2;
    Rig rig(props, ds, o);
    rig.finish();
    std::mt19937 rng(3 + variant);
    for (int trial = 0; trial < 4; ++trial) {
      const Eigen::VectorXd x = random_state(rig.n(), rng), xo = random_state(rig.n(), rng);
      const double dt = 0.3;
      const Eigen::VectorXd r = rig.residual(transient(0.5, dt), x, xo);
      const Eigen::VectorXd rs = rig.residual(steady(), x, xo);
      for (int j = 0; j < 3; ++j) {
        const double* y0 = x.data() + 6 * j;
        const double* o0 = xo.data() + 6 * j;
        const Vec6 expect = model_segment(props, ds[j], dt, y0, y0 + 6, o0, o0 + 6, o.paper_tdot_terms,
                                          o.normal_acceleration_added_mass);
        INFO("variant " << variant << " trial " << trial << " segment " << j);
        for (int i = 0; i < 6; ++i) CHECK(r[6 * j + i] == Approx(expect[i]).epsilon(1e-10).margin(1e-9));
        // Pure steady: M dY - dS Q (rows 1, 5, 6) and V_{j+1} - V_j.
        const ModelMatrices a = model_matrices(props, y0, false, false),
                            b = model_matrices(props, y0 + 6, false, false);
        const Vec6 mom = 0.5 * (a.M + b.M) * (Eigen::Map<const Vec6>(y0 + 6) - Eigen::Map<const Vec6>(y0)) -
                         0.5 * ds[j] * (a.Q + b.Q);
        const Eigen::Vector3d dv = model_velocity(y0 + 6) - model_velocity(y0);
        const double st[6] = {mom[0], dv[0], dv[1], dv[2], mom[4], mom[5]};
        for (int i = 0; i < 6; ++i) CHECK(rs[6 * j + i] == Approx(st[i]).epsilon(1e-10).margin(1e-9));
      }
    }
  }
}

TEST_CASE("cable angle frame from a pole is a proper rotation, identity for +k", "[unit]") {
  CHECK((angle_frame_from_pole({0, 0, 2}) - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  for (const Eigen::Vector3d& pole :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -1, 0.2), Eigen::Vector3d(0, 0, -1)}) {
    const Eigen::Matrix3d C = angle_frame_from_pole(pole);
    CHECK((C.transpose() * C - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    CHECK(C.determinant() == Approx(1.0).epsilon(1e-14));
    CHECK((C.col(2) - pole.normalized()).norm() < 1e-15);
  }
  CHECK_THROWS(angle_frame_from_pole(Eigen::Vector3d::Zero()));
}

TEST_CASE("cable: rigid translation is an exact discrete steady state (model.md M4)", "[unit]") {
  const Eigen::Vector3d U(-kV0, 0.8, 0.3);  // oblique: every angle and velocity component nonzero
  for (int frame = 0; frame < 2; ++frame) {
    CableOptions o;
    if (frame) o.angle_frame = angle_frame_from_pole({1.0, 0.2, 0.0});
    Rig rig(primary(), uniform(300.0, 30), o);
    rig.finish();
    const Eigen::VectorXd x = tow_guess(rig, {-kBallDrag, 500.0, -kBallWeight}, U);
    const Eigen::VectorXd rs = rig.residual(steady(), x, x);
    for (double alpha : {0.5, 0.55}) {
      INFO("frame " << frame << ", alpha " << alpha);
      // Any shape translating rigidly (Y_old = Y_new, V_j = U at every node): the inertial
      // compatibility rows vanish to round-off, the momentum rows reduce to the steady ones.
      const Eigen::VectorXd r = rig.residual(transient(alpha, 0.3), x, x);
      for (int j = 0; j < 30; ++j) {
        for (int i = 1; i <= 3; ++i) CHECK(std::abs(r[6 * j + i]) < 1e-13);
        for (int i : {0, 4, 5})
          CHECK(std::abs(r[6 * j + i] - rs[6 * j + i]) < 1e-13 * rig.cable->tension_scale());
      }
    }
  }
  // The discrete steady tow (Newton on the steady equations with the body's end conditions)
  // then satisfies every transient row to round-off at any step and alpha.
  Rig rig(primary(), uniform(300.0, 30));
  rig.extra.push_back(std::make_unique<TowedEnd>(*rig.cable, ball_pull(), U));
  rig.finish();
  Eigen::VectorXd x = tow_guess(rig, ball_pull(), U);
  CHECK(newton(rig, x) < 1e-12);
  for (double alpha : {0.5, 0.55})
    for (double dt : {0.3, 20.0}) {
      const Eigen::VectorXd r = rig.residual(transient(alpha, dt), x, x);
      CHECK(rig.scaled_max(r) < 1e-12);
    }
}

TEST_CASE("cable guess_from: the no-current tow reaches the critical angle (model.md M18)", "[unit]") {
  // Ship at the start (s = 0), the body at the end: the cable pulls the body with -T_N t_N,
  // so -T_N t_N + drag + weight = 0 with drag along +i (tow towards -i) and weight along +k.
  // A light body (500 N drag, 1000 N weight) leaves 300 m to settle onto the critical angle;
  // behind the 19.6 kN ball the approach length T / (dF/dphi) is ~100 m and 300 m leave
  // 0.6 deg, so the ball case uses 1000 m.
  struct Case {
    Eigen::Vector3d pull;
    double length;
  };
  for (const Case& c : {Case{{-500.0, 0.0, -1000.0}, 300.0}, Case{ball_pull(), 1000.0}})
    for (int n : {30, 300}) {
      Rig rig(primary(), uniform(c.length, n));
      rig.finish();
      Eigen::Vector3d top;
      const Eigen::VectorXd x = tow_guess(rig, c.pull, {-kV0, 0.0, 0.0}, &top);
      const double* y0 = x.data() + rig.offsets()[rig.cable->node_blocks().front().id];
      const double* y1 = x.data() + rig.offsets()[rig.cable->node_blocks()[1].id];
      const double* yn = x.data() + rig.offsets()[rig.cable->node_blocks().back().id];
      INFO(c.length << " m, " << n << " segments, body pull " << c.pull.transpose());
      // End node: T_N t_N = -pull, in-line (theta = 0).
      CHECK(yn[kTension] == Approx(c.pull.norm()).epsilon(1e-12));
      CHECK(yn[kPhi] == Approx(std::atan2(-c.pull.z(), -c.pull.x())).epsilon(1e-12));
      CHECK(std::abs(yn[kTheta]) < 1e-14);
      // Rigid tow velocities: vt = -V0 c_ph, vn = V0 s_ph, vb = 0 (model.md 2.5, the paper's eq. 32).
      CHECK(y0[kVt] == Approx(-kV0 * std::cos(y0[kPhi])).epsilon(1e-12));
      CHECK(y0[kVn] == Approx(kV0 * std::sin(y0[kPhi])).epsilon(1e-12));
      CHECK(std::abs(y0[kVb]) < 1e-12);
      // Far from the body: the critical angle 9.709 deg and T' = -28.61 N/m.
      CHECK(std::abs(y0[kPhi] / kDeg - 9.709) < 0.1);
      const double dTds = (y1[kTension] - y0[kTension]) / rig.cable->segment_lengths()[0];
      CHECK(dTds == Approx(-28.61).epsilon(0.01));
      // The cable pulls the ship (at its start) with +T_0 t_0: aft (+i) and down (+k).
      CHECK(top.x() > 0.0);
      CHECK(top.z() > 0.0);
      CHECK(top.norm() == Approx(y0[kTension]).epsilon(1e-12));
    }
}

TEST_CASE("cable guess_from: Ct = 0 inextensible tow matches the closed form of model.md M18", "[unit]") {
  // ln(T/T_N) = -(r/(c1-c2)) [ln|(c-c1)/(c-c2)|]_{c_N}^{c}, c = cos phi, r = w / (1/2 rho d Cn V0^2).
  CableProperties p = primary();
  p.tangential_drag = 0.0;
  p.axial_stiffness = 1e15;
  Rig rig(p, uniform(300.0, 30));
  rig.finish();
  const Eigen::VectorXd x = tow_guess(rig, ball_pull(), {-kV0, 0.0, 0.0});
  const double q = 0.5 * kRho * p.diameter * p.normal_drag * kV0 * kV0;
  const double r = rig.cable->submerged_weight() / q;
  const double c1 = (-r + std::sqrt(r * r + 4)) / 2, c2 = (-r - std::sqrt(r * r + 4)) / 2;
  auto F = [&](double c) { return std::log(std::abs((c - c1) / (c - c2))); };
  const double* yn = x.data() + rig.offsets()[rig.cable->node_blocks().back().id];
  const double cn = std::cos(yn[kPhi]);
  for (UnknownBlock b : rig.cable->node_blocks()) {
    const double* y = x.data() + rig.offsets()[b.id];
    const double expect = -(r / (c1 - c2)) * (F(std::cos(y[kPhi])) - F(cn));
    CHECK(std::log(y[kTension] / yn[kTension]) == Approx(expect).margin(1e-9));
  }
}

TEST_CASE("cable guess_from: a body at the start gives the mirrored cable", "[unit]") {
  // The same physical cable, s reversed: the body at s = 0 needs the same pull; the cable
  // then pulls on it with +T_0 t_0, so t flips and the node order reverses.
  const Eigen::Vector3d U(-kV0, 1.0, 0.0), pull(-2000.0, 300.0, -5000.0);
  Rig fwd(primary(), uniform(200.0, 20)), rev(primary(), uniform(200.0, 20));
  fwd.finish();
  rev.finish();
  Eigen::Vector3d top_f, top_r;
  const Eigen::VectorXd xf = tow_guess(fwd, pull, U, &top_f);
  Eigen::VectorXd xr = Eigen::VectorXd::Zero(rev.n());
  top_r = rev.cable->guess_from(CableEnd::kStart, pull, U, 0.0, xr.data(), rev.offsets());
  CHECK((top_f - top_r).norm() < 1e-9 * top_f.norm());
  std::vector<Eigen::Vector3d> pf, pr;
  std::vector<double> tf, tr;
  fwd.cable->shape(StateView(fwd.offsets(), xf.data(), xf.data()), Eigen::Vector3d::Zero(), pf, tf);
  rev.cable->shape(StateView(rev.offsets(), xr.data(), xr.data()), pf.back(), pr, tr);
  for (int j = 0; j <= 20; ++j) {
    CHECK(tr[j] == Approx(tf[20 - j]).epsilon(1e-12));
    CHECK((pr[j] - pf[20 - j]).norm() < 1e-9);
  }
  // Both states satisfy their own steady rows equally well (signs agree at either end).
  CHECK(rev.scaled_max(rev.residual(steady(), xr, xr)) ==
        Approx(fwd.scaled_max(fwd.residual(steady(), xf, xf))).epsilon(1e-6));
}

TEST_CASE("cable guess_from: the discrete steady residual is the truncation error", "[unit]") {
  // The guess integrates the continuous ODE; the box rows are trapezoid rules of it, so the
  // residual of the guess is O(dS^3) per segment: small at 30 segments (under 1% of T_ref,
  // while the terms dS Q reach ~7 kN next to the ball), and tending to 8x smaller at twice
  // the segments (pre-asymptotic at 30-60: the angle turns by 64 deg within ~100 m of the
  // ball). A sign disagreement between guess and residual would leave O(dS q) ~ kN.
  for (int frame = 0; frame < 2; ++frame) {
    CableOptions o;
    if (frame) o.angle_frame = angle_frame_from_pole({1.0, 0.0, 0.0});
    double prev = 0.0;
    std::vector<double> ratios;
    for (int n : {30, 60, 120, 240}) {
      Rig rig(primary(), uniform(300.0, n), o);
      rig.finish();
      const Eigen::VectorXd x = tow_guess(rig, ball_pull(), {-kV0, 0.5, 0.0});
      const Eigen::VectorXd r = rig.residual(steady(), x, x);
      double mom = 0.0, comp = 0.0;
      for (int j = 0; j < n; ++j) {
        for (int i : {0, 4, 5}) mom = std::max(mom, std::abs(r[6 * j + i]));
        for (int i : {1, 2, 3}) comp = std::max(comp, std::abs(r[6 * j + i]));
      }
      INFO("frame " << frame << ", " << n << " segments: max momentum residual " << mom << " N");
      CHECK(comp < 1e-13);  // rigid velocity: exact
      if (n == 30) CHECK(mom < 0.01 * rig.cable->tension_scale());
      if (prev > 0.0) ratios.push_back(mom / prev);
      prev = mom;
    }
    CHECK(ratios[0] < 0.25);  // better than second order from the start
    CHECK(ratios[1] < ratios[0]);
    CHECK(ratios[2] == Approx(0.125).margin(0.03));  // third order
  }
}

TEST_CASE("cable shape: straight cable with stretch, in any angle frame (model.md M5)", "[unit]") {
  CableProperties p = primary();
  p.axial_stiffness = 1e5;  // stretch of several per cent
  const std::vector<double> ds{3.0, 5.0, 2.0, 10.0};
  for (int frame = 0; frame < 2; ++frame) {
    CableOptions o;
    if (frame) o.angle_frame = angle_frame_from_pole({0.0, 1.0, 1.0});
    Rig rig(p, ds, o);
    rig.finish();
    const double th = 30 * kDeg, ph = 20 * kDeg;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
    const double T[5] = {1000, 3000, 2000, 6000, 500};
    for (int j = 0; j < 5; ++j) {
      x[6 * j + kTension] = T[j];
      x[6 * j + kTheta] = th;
      x[6 * j + kPhi] = ph;
    }
    std::vector<Eigen::Vector3d> pos;
    std::vector<double> ten;
    const Eigen::Vector3d start(10, -5, 2);
    rig.cable->shape(StateView(rig.offsets(), x.data(), x.data()), start, pos, ten);
    const Eigen::Vector3d t = o.angle_frame * Eigen::Vector3d(std::cos(th) * std::cos(ph),
                                                              std::sin(th) * std::cos(ph), std::sin(ph));
    double stretched = 0.0;
    for (int j = 0; j < 4; ++j) stretched += ds[j] * (1.0 + 0.5 * (T[j] + T[j + 1]) / p.axial_stiffness);
    CHECK(stretched > 20.0 * 1.02);
    CHECK((pos.back() - (start + stretched * t)).norm() < 1e-12);
    CHECK((pos[1] - (start + 3.0 * (1.0 + 2000.0 / p.axial_stiffness) * t)).norm() < 1e-12);
    for (int j = 0; j < 5; ++j) CHECK(ten[j] == T[j]);
  }
}

TEST_CASE("cable guess_between: catenary through two points at rest", "[unit]") {
  CableProperties p = primary();
  p.axial_stiffness = 1e15;                          // the guess is inextensible
  const Eigen::Vector3d a(0, 0, 10), b(60, 40, 30);  // span 72.1 m, 20 m deeper
  Rig rig(p, uniform(120.0, 400));
  rig.finish();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  rig.cable->guess_between(a, b, x.data(), rig.offsets());
  std::vector<Eigen::Vector3d> pos;
  std::vector<double> ten;
  rig.cable->shape(StateView(rig.offsets(), x.data(), x.data()), a, pos, ten);
  CHECK((pos.back() - b).norm() < 1e-3);  // trapezoid error only
  const double w = rig.cable->submerged_weight();
  double lowest = a.z();
  for (int j = 0; j <= 400; ++j) {
    const double* y = x.data() + 6 * j;
    CHECK(y[kVt] == 0.0);
    CHECK(y[kVn] == 0.0);
    CHECK(y[kVb] == 0.0);
    // Catenary: T - w y is constant (y up = -z); the horizontal tension is constant.
    CHECK(ten[j] - ten[0] == Approx(-w * (pos[j].z() - pos[0].z())).margin(2e-3 * w));
    lowest = std::max(lowest, pos[j].z());
  }
  CHECK(lowest > b.z() + 1.0);  // a slack 120 m line sags below both ends
  // The tangent is in the vertical plane through the points.
  const Eigen::Vector3d side = Eigen::Vector3d(b - a).cross(Eigen::Vector3d::UnitZ()).normalized();
  for (int j = 0; j < 400; ++j) CHECK(std::abs((pos[j + 1] - pos[j]).dot(side)) < 1e-12);

  // Taut or weightless: a straight line, T = max(1, |w| L).
  Rig taut(p, uniform(50.0, 5));
  taut.finish();
  Eigen::VectorXd xt = Eigen::VectorXd::Zero(taut.n());
  taut.cable->guess_between(a, b, xt.data(), taut.offsets());
  taut.cable->shape(StateView(taut.offsets(), xt.data(), xt.data()), a, pos, ten);
  CHECK((pos.back() - (a + 50.0 * (b - a).normalized())).norm() < 1e-9);
  CHECK(ten[0] == Approx(std::abs(w) * 50.0));
  CableProperties neutral = p;
  neutral.mass_per_length = kRho * kPi * 0.01 * 0.01;  // w = 0
  Rig light(neutral, uniform(120.0, 4));
  light.finish();
  Eigen::VectorXd xl = Eigen::VectorXd::Zero(light.n());
  light.cable->guess_between(a, b, xl.data(), light.offsets());
  CHECK(xl[kTension] == 1.0);
}

TEST_CASE("cable angles stay continuous along the guess (no wrapping)", "[unit]") {
  // A tow along +i with theta near pi: theta from atan2 would jump between +pi and -pi.
  Rig rig(primary(), uniform(300.0, 30));
  rig.finish();
  const Eigen::VectorXd x = tow_guess(rig, {3000.0, 0.0, -2000.0}, {kV0, -0.05, 0.0});
  for (int j = 0; j < 30; ++j) CHECK(std::abs(x[6 * (j + 1) + kTheta] - x[6 * j + kTheta]) < 0.1);
  CHECK(std::abs(std::abs(x[kTheta]) - kPi) < 0.1);
}

namespace {

/// Runs the "cable" factory on one JSON object of a topology's "cables" array.
struct Built {
  Diagnostics diag;
  std::unique_ptr<CableBase> cable;
  const Cable* get() const { return dynamic_cast<const Cable*>(cable.get()); }
  bool has_problem(const std::string& pointer, const std::string& text = "") const {
    for (const Problem& p : diag.problems())
      if (p.pointer == pointer && p.message.find(text) != std::string::npos) return true;
    return false;
  }
};

Built build(const std::string& json_text) {
  ElementRegistry reg;
  register_cable_elements(reg);
  const Environment env;
  const std::map<std::string, CableType> types{{"primary", {"primary", 2.7, 0.02, 0.02, 2.0, 2e7}},
                                               {"secondary", {"secondary", 0.322, 0.02, 0.02, 2.0, 2e7}}};
  BuildContext ctx{&env, &types, ""};
  Built out;
  const Json j = Json::parse(json_text);
  Params p(j, "/cables/0", out.diag);
  out.cable = (*reg.cable("cable"))("P", p, ctx);
  return out;
}

}  // namespace

TEST_CASE("cable factory: JSON keys, meshes and problems at their pointers", "[unit]") {
  {
    const Built b = build(R"({"cable_type": "primary", "length": 300, "segments": 30})");
    REQUIRE(b.diag.ok());
    REQUIRE(b.get());
    CHECK(b.get()->segments() == 30);
    CHECK(b.get()->length() == Approx(300.0));
    CHECK(b.get()->segment_lengths()[7] == Approx(10.0));
    CHECK(b.get()->properties().mass_per_length == 2.7);
    CHECK(b.get()->where() == "/cables/0");
    CHECK(!b.get()->options().paper_tdot_terms);
    CHECK(!b.get()->options().normal_acceleration_added_mass);
    CHECK(b.get()->options().angle_frame == Eigen::Matrix3d::Identity());
  }
  {
    const Built b = build(R"({"cable_type": "primary", "length": 10, "segment_lengths": [1, 2, 3, 4],
                              "paper_tdot_terms": true, "added_mass_form": "normal_acceleration",
                              "angle_frame": {"pole": [2, 0, 0]}})");
    REQUIRE(b.diag.ok());
    CHECK(b.get()->segment_lengths() == std::vector<double>{1, 2, 3, 4});
    CHECK(b.get()->options().paper_tdot_terms);
    CHECK(b.get()->options().normal_acceleration_added_mass);
    const Eigen::Matrix3d& C = b.get()->options().angle_frame;
    CHECK((C.col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-15);
    CHECK(C.determinant() == Approx(1.0));
  }
  for (const char* toward : {"start", "end"}) {
    const Built b = build(std::string(R"({"cable_type": "primary", "length": 100,
                              "grading": {"segments": 5, "ratio": 8, "toward": ")") +
                          toward + "\"}}");
    REQUIRE(b.diag.ok());
    const auto& ds = b.get()->segment_lengths();
    REQUIRE(ds.size() == 5);
    double sum = 0.0;
    for (double d : ds) sum += d;
    CHECK(sum == Approx(100.0).epsilon(1e-14));
    const double shortest = std::string(toward) == "start" ? ds.front() : ds.back();
    const double longest = std::string(toward) == "start" ? ds.back() : ds.front();
    CHECK(longest / shortest == Approx(8.0).epsilon(1e-12));
    CHECK(ds[1] / ds[2] == Approx(ds[2] / ds[3]).epsilon(1e-12));  // geometric
  }
  CHECK(build(R"({"cable_type": "primery", "length": 300, "segments": 30})")
            .has_problem("/cables/0/cable_type", "did you mean \"primary\""));
  CHECK(build(R"({"length": 300, "segments": 30})").has_problem("/cables/0/cable_type", "missing"));
  CHECK(build(R"({"cable_type": "primary", "segments": 30})").has_problem("/cables/0/length"));
  CHECK(build(R"({"cable_type": "primary", "length": -3, "segments": 30})").has_problem("/cables/0/length"));
  CHECK(build(R"({"cable_type": "primary", "length": 300})").has_problem("/cables/0", "exactly one of"));
  CHECK(
      build(
          R"({"cable_type": "primary", "length": 300, "segments": 3, "grading": {"segments": 3, "ratio": 2}})")
          .has_problem("/cables/0", "exactly one of"));
  CHECK(
      build(R"({"cable_type": "primary", "length": 300, "segments": 0})").has_problem("/cables/0/segments"));
  CHECK(build(R"({"cable_type": "primary", "length": 300, "segments": 2.5})")
            .has_problem("/cables/0/segments"));
  CHECK(build(R"({"cable_type": "primary", "length": 10, "segment_lengths": [1, 2, 3]})")
            .has_problem("/cables/0/segment_lengths", "sum"));
  CHECK(build(R"({"cable_type": "primary", "length": 6, "segment_lengths": [1, 0, 5]})")
            .has_problem("/cables/0/segment_lengths/1"));
  CHECK(build(R"({"cable_type": "primary", "length": 6, "grading": {"segments": 3, "ratio": -1}})")
            .has_problem("/cables/0/grading/ratio"));
  CHECK(
      build(
          R"({"cable_type": "primary", "length": 6, "grading": {"segments": 3, "ratio": 2, "towards": "end"}})")
          .has_problem("/cables/0/grading/towards", "did you mean \"toward\""));
  CHECK(build(R"({"cable_type": "primary", "length": 6, "segments": 3, "angle_frame": {"pole": [0, 0, 0]}})")
            .has_problem("/cables/0/angle_frame/pole", "nonzero"));
  CHECK(build(R"({"cable_type": "primary", "length": 6, "segments": 3, "added_mass_form": "normal"})")
            .has_problem("/cables/0/added_mass_form"));
  CHECK(build(R"({"cable_type": "primary", "length": 6, "segments": 3, "segmnts": 4})")
            .has_problem("/cables/0/segmnts", "unknown key"));
  // Bad input still yields a usable element (problems are collected, not thrown).
  const Built bad = build(R"({"cable_type": "nope", "length": 6, "segment_lengths": [1, 2]})");
  CHECK(!bad.diag.ok());
  CHECK(bad.get() != nullptr);
}

}  // namespace cablenet
