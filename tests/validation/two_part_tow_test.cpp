// The paper's two-part tow in time (Wu & Chwang 2000, section 4; model.md 9): the shipped
// topology as a user runs it, against what the paper reports.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/fixtures.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::Json;
using cablenet::testing::Run;

constexpr double kPi = 3.14159265358979323846;

struct History {
  std::vector<double> t, vehicle_z, depressor_z, vehicle_y, pitch, yaw, t_p0, t_dn, t_sn;
  double max_vehicle_gap = 0.0;
  cablenet::SolverStats stats;
};

int column(const cablenet::NodeElement& n, const std::string& name) {
  const auto cols = n.extra_columns();
  return static_cast<int>(std::find(cols.begin(), cols.end(), name) - cols.begin());
}

/// Runs the topology and records what the paper plots, plus the gap between the vehicle's
/// integrated tow point and the tow point rebuilt from the ship along primary + secondary.
History run_history(const Json& topology, double duration, double dt) {
  Run run(topology);
  History h;
  auto& vehicle = run.node("vehicle");
  const int pitch_col = column(vehicle, "pitch [deg]"), yaw_col = column(vehicle, "yaw [deg]");
  std::vector<double> extra;
  auto record = [&] {
    h.t.push_back(run.sim->time());
    h.vehicle_z.push_back(vehicle.position().z());
    h.vehicle_y.push_back(vehicle.position().y());
    h.depressor_z.push_back(run.node("depressor").position().z());
    extra.clear();
    vehicle.extra_values(run.sim->view(), extra);
    h.pitch.push_back(extra.at(pitch_col));
    h.yaw.push_back(extra.at(yaw_col));
    h.t_p0.push_back(run.tension("primary", CableEnd::kStart));
    h.t_dn.push_back(run.tension("depressor_cable", CableEnd::kEnd));
    h.t_sn.push_back(run.tension("secondary", CableEnd::kEnd));
    const auto primary = run.shape("primary");
    const auto secondary = run.shape("secondary");
    const Eigen::Vector3d rebuilt = primary.back() + (secondary.back() - secondary.front());
    h.max_vehicle_gap = std::max(h.max_vehicle_gap, (vehicle.port_position(0) - rebuilt).norm());
  };
  record();
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    run.sim->step(dt);
    record();
  }
  h.stats = run.sim->stats();
  return h;
}

/// Half the peak-to-peak over [t0, t1] after a least-squares linear trend is removed:
/// the paper's heave amplitude (model.md 11.6).
double amplitude(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) {
      n += 1;
      st += t[i];
      sv += v[i];
      stt += t[i] * t[i];
      stv += t[i] * v[i];
    }
  const double slope = (n * stv - st * sv) / (n * stt - st * st), icpt = (sv - slope * st) / n;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) {
      lo = std::min(lo, v[i] - icpt - slope * t[i]);
      hi = std::max(hi, v[i] - icpt - slope * t[i]);
    }
  return 0.5 * (hi - lo);
}

/// Amplitude of the sinusoid of angular frequency omega fitted by least squares (with a
/// linear trend) over [t0, t1]. Unlike a half peak-to-peak it is not biased by sampling a
/// slow oscillation at large steps.
double fitted_amplitude(const std::vector<double>& t, const std::vector<double>& v, double omega, double t0,
                        double t1) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) {
      const Eigen::Vector4d row(1.0, t[i], std::cos(omega * t[i]), std::sin(omega * t[i]));
      a += row * row.transpose();
      b += row * v[i];
    }
  const Eigen::Vector4d c = a.ldlt().solve(b);
  return std::hypot(c[2], c[3]);
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

Json shipped() { return cablenet::testing::read_json_file("topologies/two_part_tow.json"); }

const History& head_sea() {
  static const History h = run_history(shipped(), 600.0, 0.3);
  return h;
}

}  // namespace

TEST_CASE("two-part tow, head sea: heave ratio, attitude, tensions and solver effort", "[validation]") {
  const History& h = head_sea();
  const double vehicle = amplitude(h.t, h.vehicle_z, 300, 600),
               depressor = amplitude(h.t, h.depressor_z, 300, 600);
  INFO("heave amplitude vehicle " << vehicle << " m, depressor " << depressor << " m, ratio "
                                  << vehicle / depressor);
  // Paper: about 1/6 (Fig. 5). Our drag and added-mass defaults are not the paper's unknown values.
  CHECK(vehicle / depressor > 0.1);
  CHECK(vehicle / depressor < 1.0 / 3.0);

  // Paper Fig. 8: |pitch| <= 1 deg; the vehicle responds in pitch and yaw.
  std::vector<double> pitch_late, yaw_late;
  for (std::size_t i = 0; i < h.t.size(); ++i)
    if (h.t[i] >= 300) {
      pitch_late.push_back(h.pitch[i]);
      yaw_late.push_back(h.yaw[i]);
    }
  INFO("max |pitch| over 300-600 s " << max_abs(pitch_late) << " deg, max |yaw| " << max_abs(yaw_late)
                                     << " deg");
  // The paper reports |pitch| <= 1 deg with its own (unpublished) vehicle coefficients; with
  // the documented defaults of model.md 5.5 we get about 1.06 deg (docs/validation.md), so
  // the bound here is the paper's order of magnitude, not its figure.
  CHECK(max_abs(pitch_late) <= 1.5);
  CHECK(max_abs(pitch_late) > 0.01);
  CHECK(max_abs(yaw_late) > 0.01);

  // Paper Fig. 9: the largest tension at the ship.
  CHECK(max_abs(h.t_p0) > max_abs(h.t_dn));
  CHECK(max_abs(h.t_dn) > max_abs(h.t_sn));

  // Paper: about 4 Newton iterations per step at dt = 0.3 s.
  const double mean_iterations = double(h.stats.newton_iterations) / h.stats.steps;
  INFO("Newton iterations per step: mean " << mean_iterations << ", max " << h.stats.max_iterations);
  CHECK(mean_iterations <= 6.0);
  CHECK(h.stats.retries == 0);
}

TEST_CASE("two-part tow: the vehicle's integrated tow point stays on the cables", "[validation]") {
  // With the inertial-form compatibility rows (model.md 3.1) the gap is at solver
  // tolerance for the whole 600 s, not a slow drift.
  CHECK(head_sea().max_vehicle_gap < 1e-6);
}

TEST_CASE("two-part tow, following sea: the vehicle heaves more than in head sea", "[validation]") {
  Json j = shipped();
  for (auto& n : j["nodes"])
    if (n["id"] == "ship") n["motion"]["sea"] = "following";
  const History f = run_history(j, 600.0, 0.3);
  const double head = amplitude(head_sea().t, head_sea().vehicle_z, 300, 600);
  const double following = amplitude(f.t, f.vehicle_z, 300, 600);
  INFO("vehicle heave: head " << head << " m, following " << following << " m, factor " << following / head);
  // Paper Fig. 14: about 2.5.
  CHECK(following / head > 1.5);
  CHECK(following / head < 5.0);
}

TEST_CASE("two-part tow in still water with the 150 s sway: stable at dt = 20 s", "[validation]") {
  Json j = shipped();
  for (auto& n : j["nodes"])
    if (n["id"] == "ship") n["motion"]["wave_amplitude"] = 0.0;
  // The paper's centred scheme: without waves nothing excites the junction ringing that
  // makes the shipped wave case use alpha = 0.51 (docs/model.md section 8).
  j["simulation"]["alpha"] = 0.5;
  const History fine = run_history(j, 600.0, 0.3);
  const History coarse = run_history(j, 1200.0, 20.0);
  const double omega = 2 * kPi / 150.0;  // the path's sway period
  const double a_fine = fitted_amplitude(fine.t, fine.vehicle_y, omega, 300, 600);
  const double a_coarse = fitted_amplitude(coarse.t, coarse.vehicle_y, omega, 300, 600);
  INFO("vehicle sway amplitude: dt 0.3 s " << a_fine << " m, dt 20 s " << a_coarse << " m");
  CHECK(std::abs(a_coarse / a_fine - 1.0) < 0.05);
  // No growth: the last sway periods are no larger than the earlier ones.
  CHECK(fitted_amplitude(coarse.t, coarse.vehicle_y, omega, 900, 1200) <=
        1.02 * fitted_amplitude(coarse.t, coarse.vehicle_y, omega, 300, 600));
  CHECK(coarse.stats.retries == 0);
}
