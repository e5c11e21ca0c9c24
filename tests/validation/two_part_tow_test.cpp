// The paper's two-part tow in time (Wu & Chwang 2000, section 4; docs/validation.md): the shipped
// topology as a user runs it, against what the paper reports.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "io/harmonic_fit.hpp"
#include "io/results.hpp"
#include "run/run_driver.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::Json;
using cablenet::testing::Run;

constexpr double kPi = 3.14159265358979323846;

struct History {
  std::vector<double> t, vehicle_z, depressor_z, vehicle_y, tow_point_z, pitch, yaw, t_p0, t_dn, t_sn;
  double max_vehicle_gap = 0.0;
  cablenet::SolverStats stats;
  cablenet::VehicleParams vehicle;
  Json summary;  ///< summary.json of the same run, when run_history was asked to write it
};

int column(const cablenet::NodeElement& n, const std::string& name) {
  const auto cols = n.extra_columns();
  return static_cast<int>(std::find(cols.begin(), cols.end(), name) - cols.begin());
}

/// Runs the topology and records what the paper plots, plus the gap between the vehicle's
/// integrated tow point and the tow point rebuilt from the ship along primary + secondary.
/// With `summary`, the run also goes through the results writer, as `cablenet run` does, and
/// its summary.json is kept.
History run_history(const Json& topology, double duration, double dt, bool summary = false) {
  Run run(topology);
  History h;
  auto& vehicle = run.node("vehicle");
  h.vehicle = dynamic_cast<const cablenet::Vehicle6Dof&>(vehicle).params();
  cablenet::testing::TempDir dir;
  std::unique_ptr<cablenet::ResultsWriter> writer;
  if (summary) {
    writer = std::make_unique<cablenet::ResultsWriter>(run.topology, *run.sim, dir.path.string());
    writer->begin(cablenet::SteadyReport{});
  }
  const int pitch_col = column(vehicle, "pitch [deg]"), yaw_col = column(vehicle, "yaw [deg]");
  std::vector<double> extra;
  auto record = [&] {
    h.t.push_back(run.sim->time());
    h.vehicle_z.push_back(vehicle.position().z());
    h.vehicle_y.push_back(vehicle.position().y());
    h.tow_point_z.push_back(vehicle.port_position(0).z());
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
  run.topology.settings.duration = duration;
  run.topology.settings.dt = dt;
  cablenet::RunHooks hooks;
  hooks.after_step = [&](double) { record(); };
  cablenet::RunDriver driver(run.topology, *run.sim, writer.get(),
                             cablenet::RunOptions{"two_part_tow_test", false, /*checkpoints=*/false}, hooks);
  REQUIRE(driver.run(0, run.sim->time()).completed);
  h.stats = run.sim->stats();
  if (writer) {
    std::ifstream in(dir.path / "summary.json");
    h.summary = Json::parse(in);
  }
  return h;
}

/// Half the peak-to-peak over [t0, t1] after a least-squares linear trend is removed:
/// the paper's heave amplitude (model.md section 12.6).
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

/// The shipped topology in the given sea ("head" or "following"), every cable's segment
/// count times `refine` (30/3/5 -> 60/6/10 -> 120/12/20).
Json variant(const std::string& sea, int refine) {
  Json j = shipped();
  for (auto& n : j["nodes"])
    if (n["id"] == "ship") n["motion"]["sea"] = sea;
  for (auto& c : j["cables"]) c["segments"] = c["segments"].get<int>() * refine;
  return j;
}

/// Each run of the study once per test process: the shipped head sea (dt 0.3 s, 30/3/5,
/// through the results writer), and its refinements in dt and in segments.
const History& run_of(const std::string& sea, double dt, int refine) {
  static std::map<std::tuple<std::string, double, int>, History> runs;
  const auto key = std::make_tuple(sea, dt, refine);
  auto it = runs.find(key);
  if (it == runs.end()) {
    const bool shipped_run = sea == "head" && dt == 0.3 && refine == 1;
    it = runs.emplace(key, run_history(variant(sea, refine), 600.0, dt, /*summary=*/shipped_run)).first;
  }
  return it->second;
}

const History& head_sea() { return run_of("head", 0.3, 1); }
const History& following_sea() { return run_of("following", 0.3, 1); }

constexpr double kHeadSeaOmega = 1.749;  // encounter frequencies, model.md M22 [rad/s]
constexpr double kFollowingSeaOmega = 0.345;
/// Twice the ship's sway frequency (sway period 150 s): the pitch's slow part [rad/s].
constexpr double kSlowPitchOmega = 2 * 2 * kPi / 150.0;

/// Samples of v at t >= t0.
std::vector<double> from(const History& h, const std::vector<double>& v, double t0) {
  std::vector<double> out;
  for (std::size_t i = 0; i < h.t.size(); ++i)
    if (h.t[i] >= t0) out.push_back(v[i]);
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// The figures docs/validation.md documents for one run, over the window 300-600 s.
struct Figures {
  double heave_vehicle, heave_depressor, heave_ratio;  ///< half peak-to-peak, trend removed [m]
  double wave_vehicle, wave_depressor, wave_ratio;     ///< at the encounter frequency [m]
  double max_pitch, pitch_wave;                        ///< [deg]
  /// The pitch's parts over 300-600 s [deg]: its mean, its 2nd and 3rd harmonics of the
  /// encounter frequency, and its slow part at twice the sway frequency (the tow point's depth
  /// changes alike at +-y); and the start-up maximum over 0-300 s and its time [s].
  double pitch_mean, pitch_2nd, pitch_3rd, pitch_slow, startup_max_pitch, startup_max_pitch_time;
  double pitch_per_tow_point_heave;  ///< wave-frequency parts [rad/m]
  double p0_mean, p0_amplitude, dn_mean, dn_amplitude, sn_mean, sn_amplitude;  ///< [kN]
  double newton_mean;                                                          ///< iterations per step
};

Figures figures_of(const History& h, double omega) {
  Figures f{};
  const std::vector<double> t = from(h, h.t, 300);
  f.heave_vehicle = amplitude(h.t, h.vehicle_z, 300, 600);
  f.heave_depressor = amplitude(h.t, h.depressor_z, 300, 600);
  f.heave_ratio = f.heave_vehicle / f.heave_depressor;
  f.wave_vehicle = fitted_amplitude(h.t, h.vehicle_z, omega, 300, 600);
  f.wave_depressor = fitted_amplitude(h.t, h.depressor_z, omega, 300, 600);
  f.wave_ratio = f.wave_vehicle / f.wave_depressor;
  f.max_pitch = max_abs(from(h, h.pitch, 300));
  f.pitch_wave = fitted_amplitude(h.t, h.pitch, omega, 300, 600);
  f.pitch_mean = mean(from(h, h.pitch, 300));
  f.pitch_2nd = fitted_amplitude(h.t, h.pitch, 2 * omega, 300, 600);
  f.pitch_3rd = fitted_amplitude(h.t, h.pitch, 3 * omega, 300, 600);
  f.pitch_slow = fitted_amplitude(h.t, h.pitch, kSlowPitchOmega, 300, 600);
  for (std::size_t i = 0; i < h.t.size() && h.t[i] < 300; ++i)
    if (std::abs(h.pitch[i]) > f.startup_max_pitch) {
      f.startup_max_pitch = std::abs(h.pitch[i]);
      f.startup_max_pitch_time = h.t[i];
    }
  f.pitch_per_tow_point_heave =
      f.pitch_wave * kPi / 180.0 / fitted_amplitude(h.t, h.tow_point_z, omega, 300, 600);
  auto kn = [](std::vector<double> v) {
    for (double& x : v) x *= 1e-3;
    return v;
  };
  f.p0_mean = mean(kn(from(h, h.t_p0, 300)));
  f.dn_mean = mean(kn(from(h, h.t_dn, 300)));
  f.sn_mean = mean(kn(from(h, h.t_sn, 300)));
  f.p0_amplitude = amplitude(h.t, kn(h.t_p0), 300, 600);
  f.dn_amplitude = amplitude(h.t, kn(h.t_dn), 300, 600);
  f.sn_amplitude = amplitude(h.t, kn(h.t_sn), 300, 600);
  f.newton_mean = double(h.stats.newton_iterations) / h.stats.steps;
  return f;
}

/// A documented figure: its value for the shipped run (dt 0.3 s, 30/3/5 segments) and its
/// tolerance, the largest change of the figure over the convergence study (dt 0.1 and 0.05 s
/// at 30/3/5; 60/6/10 and 120/12/20 segments at dt 0.3 s), rounded up. `mesh_only`: a
/// solver figure that depends on dt by nature (iterations per step), studied in segments only.
struct Claim {
  const char* name;
  double Figures::*field;
  double value, tolerance;
  bool mesh_only = false;
};

// docs/validation.md, "The paper's case in time": one row per claim.
const Claim kHeadSeaClaims[] = {
    {"vehicle heave amplitude [m]", &Figures::heave_vehicle, 0.0796, 0.002},
    {"depressor heave amplitude [m]", &Figures::heave_depressor, 0.2907, 0.005},
    {"heave ratio vehicle/depressor", &Figures::heave_ratio, 0.274, 0.008},
    {"vehicle heave at the wave frequency [m]", &Figures::wave_vehicle, 0.0311, 0.0005},
    {"depressor heave at the wave frequency [m]", &Figures::wave_depressor, 0.2476, 0.006},
    {"heave ratio at the wave frequency", &Figures::wave_ratio, 0.126, 0.002},
    {"max |pitch| over 300-600 s [deg]", &Figures::max_pitch, 1.06, 0.15},
    {"pitch at the wave frequency [deg]", &Figures::pitch_wave, 1.01, 0.02},
    {"pitch mean [deg]", &Figures::pitch_mean, -0.13, 0.04},
    {"pitch 2nd harmonic [deg]", &Figures::pitch_2nd, 0.14, 0.03},
    {"pitch 3rd harmonic [deg]", &Figures::pitch_3rd, 0.02, 0.03},
    {"pitch slow part [deg]", &Figures::pitch_slow, 0.025, 0.006},
    {"start-up max |pitch| [deg]", &Figures::startup_max_pitch, 1.68, 0.07},
    {"time of the start-up max |pitch| [s]", &Figures::startup_max_pitch_time, 2.4, 0.15},
    {"pitch / tow point heave at the wave frequency [rad/m]", &Figures::pitch_per_tow_point_heave, 0.463,
     0.01},
    {"T_P0 mean [kN]", &Figures::p0_mean, 30.32, 0.01},
    {"T_P0 amplitude [kN]", &Figures::p0_amplitude, 3.57, 0.16},
    {"T_DN mean [kN]", &Figures::dn_mean, 20.45, 0.01},
    {"T_DN amplitude [kN]", &Figures::dn_amplitude, 2.23, 0.1},
    {"T_SN mean [kN]", &Figures::sn_mean, 1.216, 0.001},
    {"T_SN amplitude [kN]", &Figures::sn_amplitude, 0.117, 0.008},
    {"Newton iterations per step", &Figures::newton_mean, 4.97, 0.05, true},
};
const Claim kFollowingSeaClaims[] = {
    {"vehicle heave amplitude [m]", &Figures::heave_vehicle, 0.1401, 0.0005},
    {"depressor heave amplitude [m]", &Figures::heave_depressor, 0.2614, 0.0005},
    {"vehicle heave at the wave frequency [m]", &Figures::wave_vehicle, 0.0952, 0.0002},
    {"Newton iterations per step", &Figures::newton_mean, 4.34, 0.3, true},
};
/// Following over head sea, total and wave-frequency parts of the vehicle's heave.
constexpr double kFollowingOverHead = 1.76, kFollowingOverHeadTolerance = 0.05;
constexpr double kFollowingOverHeadWave = 3.06, kFollowingOverHeadWaveTolerance = 0.05;
/// The max |pitch| converged in dt (dt 0.05 s, 30/3/5 segments) and its tolerance: its change
/// from dt 0.1 s (0.004 deg) plus the change of the shipped figure from 30 to 120 segments
/// (0.024 deg), rounded up.
constexpr double kConvergedMaxPitch = 1.205, kConvergedMaxPitchTolerance = 0.03;
/// The tension means are documented to 0.01 kN; their study changes by less than this [kN].
constexpr double kTensionMeanStudyChange = 0.006;

/// The refinements of the convergence study: (dt, segment factor).
const std::pair<double, int> kRefinements[] = {{0.1, 1}, {0.05, 1}, {0.3, 2}, {0.3, 4}};

/// docs/validation.md, the table of the convergence study: one row per figure, its value in
/// the shipped run and in each refinement of kRefinements, asserted to half a unit of the last
/// digit the table prints (`digit`).
struct StudyRow {
  const char* name;
  double (*value)(const Figures& head, const Figures& following);
  double shipped, refined[std::size(kRefinements)];
  double digit;
};
// One row per line, as in the document's table.
// clang-format off
const StudyRow kStudyTable[] = {
    {"vehicle heave amplitude [m]", [](const Figures& h, const Figures&) { return h.heave_vehicle; },
     0.07956, {0.07771, 0.07773, 0.07988, 0.07997}, 5e-6},
    {"heave ratio", [](const Figures& h, const Figures&) { return h.heave_ratio; },
     0.2737, {0.2666, 0.2666, 0.2713, 0.2708}, 5e-5},
    {"vehicle heave at the wave frequency [m]", [](const Figures& h, const Figures&) { return h.wave_vehicle; },
     0.03110, {0.03143, 0.03145, 0.03147, 0.03156}, 5e-6},
    {"depressor heave at the wave frequency [m]", [](const Figures& h, const Figures&) { return h.wave_depressor; },
     0.2476, {0.2476, 0.2477, 0.2517, 0.2527}, 5e-5},
    {"max |pitch| [deg]", [](const Figures& h, const Figures&) { return h.max_pitch; },
     1.059, {1.201, 1.205, 1.079, 1.083}, 5e-4},
    {"pitch at the wave frequency [deg]", [](const Figures& h, const Figures&) { return h.pitch_wave; },
     1.010, {0.999, 0.998, 1.023, 1.026}, 5e-4},
    {"pitch / tow point heave [rad/m]", [](const Figures& h, const Figures&) { return h.pitch_per_tow_point_heave; },
     0.4631, {0.4575, 0.4572, 0.4634, 0.4635}, 5e-5},
    {"pitch mean [deg]", [](const Figures& h, const Figures&) { return h.pitch_mean; },
     -0.1286, {-0.0987, -0.0978, -0.1346, -0.1361}, 5e-5},
    {"pitch 2nd harmonic [deg]", [](const Figures& h, const Figures&) { return h.pitch_2nd; },
     0.1433, {0.1273, 0.1198, 0.1587, 0.1626}, 5e-5},
    {"pitch 3rd harmonic [deg]", [](const Figures& h, const Figures&) { return h.pitch_3rd; },
     0.0211, {0.0472, 0.0506, 0.0196, 0.0192}, 5e-5},
    {"pitch slow part [deg]", [](const Figures& h, const Figures&) { return h.pitch_slow; },
     0.0247, {0.0300, 0.0298, 0.0245, 0.0244}, 5e-5},
    {"start-up max |pitch| [deg]", [](const Figures& h, const Figures&) { return h.startup_max_pitch; },
     1.677, {1.733, 1.738, 1.687, 1.690}, 5e-4},
    {"time of the start-up max |pitch| [s]",
     [](const Figures& h, const Figures&) { return h.startup_max_pitch_time; },
     2.4, {2.3, 2.3, 2.4, 2.4}, 5e-2},
    {"T_P0 mean [kN]", [](const Figures& h, const Figures&) { return h.p0_mean; },
     30.318, {30.318, 30.317, 30.322, 30.323}, 5e-4},
    {"T_P0 amplitude [kN]", [](const Figures& h, const Figures&) { return h.p0_amplitude; },
     3.570, {3.428, 3.416, 3.606, 3.615}, 5e-4},
    {"T_DN amplitude [kN]", [](const Figures& h, const Figures&) { return h.dn_amplitude; },
     2.229, {2.138, 2.130, 2.260, 2.268}, 5e-4},
    {"Newton iterations per step, head sea", [](const Figures& h, const Figures&) { return h.newton_mean; },
     4.9695, {5.3860, 5.4157, 4.9345, 4.9420}, 5e-5},
    {"Newton iterations per step, following sea", [](const Figures&, const Figures& f) { return f.newton_mean; },
     4.3360, {4.8283, 3.9344, 4.1270, 4.0750}, 5e-5},
    {"following / head vehicle heave",
     [](const Figures& h, const Figures& f) { return f.heave_vehicle / h.heave_vehicle; },
     1.761, {1.805, 1.805, 1.752, 1.749}, 5e-4},
    {"same, wave-frequency parts", [](const Figures& h, const Figures& f) { return f.wave_vehicle / h.wave_vehicle; },
     3.061, {3.032, 3.031, 3.024, 3.015}, 5e-4},
};
// clang-format on

/// Checks one column of kStudyTable (column -1: the shipped run) and prints it when verbose.
void check_study_column(int column, const Figures& head, const Figures& following) {
  for (const StudyRow& row : kStudyTable) {
    const double got = row.value(head, following);
    const double expected = column < 0 ? row.shipped : row.refined[column];
    if (std::getenv("CABLENET_VALIDATION_VERBOSE"))
      std::printf("study column %d | %s %.9g\n", column, row.name, got);
    INFO("convergence study table, column " << column << ", " << row.name << ": " << got << " against "
                                            << expected << " +- " << row.digit);
    CHECK(std::abs(got - expected) <= row.digit);
  }
}

void print_figures(const char* sea, double dt, int refine, const Figures& f, const Claim* claims,
                   std::size_t n) {
  if (!std::getenv("CABLENET_VALIDATION_VERBOSE")) return;
  std::printf("%s sea, dt %.2f s, %d/%d/%d segments:", sea, dt, 30 * refine, 3 * refine, 5 * refine);
  for (std::size_t k = 0; k < n; ++k) std::printf(" | %s %.5g", claims[k].name, f.*(claims[k].field));
  std::printf("\n");
}

}  // namespace

TEST_CASE("two-part tow, head sea: the documented figures of the shipped run", "[validation]") {
  const History& h = head_sea();
  const Figures f = figures_of(h, kHeadSeaOmega);
  print_figures("head", 0.3, 1, f, kHeadSeaClaims, std::size(kHeadSeaClaims));
  // Each figure of docs/validation.md at the tolerance its convergence study justifies (the
  // study itself is the test case "the convergence study bounds every documented tolerance").
  for (const Claim& c : kHeadSeaClaims) {
    INFO(c.name << ": " << f.*(c.field) << " against " << c.value << " +- " << c.tolerance);
    CHECK(std::abs(f.*(c.field) - c.value) <= c.tolerance);
  }
  // Paper Fig. 5: about 1/6; Fig. 9: the largest tension at the ship, and the larger the mean,
  // the larger the amplitude.
  CHECK(f.p0_mean > f.dn_mean);
  CHECK(f.dn_mean > f.sn_mean);
  CHECK(f.p0_amplitude > f.dn_amplitude);
  CHECK(f.dn_amplitude > f.sn_amplitude);
  // Paper Fig. 8: the paper's |pitch| <= 1 deg is read as "about 1 deg": the bound is the max
  // |pitch| converged in dt plus its tolerance (docs/validation.md, "Pitch").
  CHECK(f.max_pitch <= kConvergedMaxPitch + kConvergedMaxPitchTolerance);
  CHECK(max_abs(from(h, h.yaw, 300)) > 0.01);  // the vehicle responds in yaw to the sway
  CHECK(h.stats.retries == 0);
}

TEST_CASE("two-part tow, head sea: the pitch is the rigid-body response to the tow point's heave",
          "[validation]") {
  // Linearised about the steady tow (u = -V0, tow point at x_T = -a on the axis, no drag):
  // heave (m - Z_wdot) w' + m V0 q = F_z, pitch (Iy - M_qdot) q' = a F_z, and the tow point
  // moves with z_T' = w + V0 theta + a theta' (model.md M24, M29, M28). Eliminating the cable
  // force F_z gives theta / z_T = a M3 w^2 / |-(I5 + a^2 M3) w^2 + i a (M3 - m) V0 w|, with
  // M3 = m - Z_wdot and I5 = Iy - M_qdot: 0.447 rad/m for the default vehicle. The pitch is
  // set by the inertia and the added mass (the cross-flow drag adds about 2%), so it can only
  // be smaller if the tow point heaves less.
  const History& h = head_sea();
  const cablenet::VehicleParams& v = h.vehicle;
  const double a = -v.tow_point.x(), w = kHeadSeaOmega, v0 = 6.28;
  const double m3 = v.mass - v.added_mass[2], i5 = v.inertia.y() - v.added_mass[4];
  const double gain = a * m3 * w * w / std::hypot(-(i5 + a * a * m3) * w * w, a * (m3 - v.mass) * v0 * w);
  const std::vector<double> t = from(h, h.t, 300), pitch = from(h, h.pitch, 300);
  const double z_tow = fitted_amplitude(t, from(h, h.tow_point_z, 300), w, 300, 600);
  const double pitch_wave = fitted_amplitude(t, pitch, w, 300, 600) * kPi / 180.0;
  INFO("tow point heave at the wave frequency " << z_tow << " m, pitch " << pitch_wave * 180 / kPi
                                                << " deg, ratio " << pitch_wave / z_tow << " rad/m against "
                                                << gain << " rad/m");
  CHECK(gain == Approx(0.447).margin(5e-4));  // (M10) for the defaults of model.md section 10.7
  // The linear model has no cross-flow drag and no harmonics: 5% covers them (the run is 3.6% above).
  CHECK(pitch_wave / z_tow == Approx(gain).epsilon(0.05));
  // The wave-frequency part is most of the pitch; the 150 s sway adds little to it.
  CHECK(pitch_wave * 180 / kPi > 0.9 * amplitude(t, pitch, 300, 600));
  CHECK(fitted_amplitude(t, pitch, kSlowPitchOmega, 300, 600) < 0.1 * pitch_wave * 180 / kPi);
}

TEST_CASE("two-part tow, head sea: the summary reports both heave amplitudes", "[validation]") {
  // The run of the first test case, written through the results writer as `cablenet run`
  // writes it; the summary's fits (io/harmonic_fit) against this file's own.
  const History& h = head_sea();
  const Json& s = h.summary;
  REQUIRE(s.contains("nodes"));
  CHECK(s["wave_excitation_frequency [rad/s]"].get<double>() == Approx(kHeadSeaOmega).margin(5e-4));
  const double w = s["wave_excitation_frequency [rad/s]"].get<double>();
  const Json& window = s["nodes"]["vehicle"]["statistics_window [s]"];
  CHECK(window[0].get<double>() == Approx(300.0));
  CHECK(window[1].get<double>() == Approx(600.0));
  auto wave = [&](const char* id) {
    return s["nodes"][id]["heave_amplitude_wave_frequency [m]"].get<double>();
  };
  auto total = [&](const char* id) { return s["nodes"][id]["heave_amplitude [m]"].get<double>(); };
  // The summary's window is the second half, up to the last step's time (600 s plus round-off).
  const std::vector<double> t = from(h, h.t, 300);
  const double t1 = h.t.back();
  INFO("vehicle heave: total " << total("vehicle") << " m, wave frequency " << wave("vehicle")
                               << " m; depressor: total " << total("depressor") << " m, wave frequency "
                               << wave("depressor") << " m");
  // The same numbers as this file's fits of the same run.
  CHECK(wave("vehicle") == Approx(fitted_amplitude(t, from(h, h.vehicle_z, 300), w, 300, t1)).epsilon(1e-6));
  CHECK(wave("depressor") ==
        Approx(fitted_amplitude(t, from(h, h.depressor_z, 300), w, 300, t1)).epsilon(1e-6));
  CHECK(total("vehicle") == Approx(amplitude(h.t, h.vehicle_z, 300, t1)).epsilon(1e-9));
  // The ship's heave is the path's exact sinusoid, eta0 rh = 0.9 m (model.md M21).
  CHECK(wave("ship") == Approx(0.9).epsilon(1e-6));
  // The vehicle's heave is mostly the slow part driven by the 150 s sway: at the wave
  // frequency alone it moves far less (issue 3, model.md section 12.6). The depressor moves mostly
  // at the wave frequency.
  CHECK(wave("vehicle") > 0.0);
  CHECK(wave("vehicle") < 0.5 * total("vehicle"));
  CHECK(wave("depressor") > 0.7 * total("depressor"));
  CHECK(wave("depressor") < total("depressor"));
  // The paper's ratio is of the total motion; the wave-frequency parts filter more.
  CHECK(wave("vehicle") / wave("depressor") < total("vehicle") / total("depressor"));
  // Mean depth and min/mean/max tension at every cable end.
  for (const char* id : {"vehicle", "depressor", "junction"}) {
    const Json& d = s["nodes"][id]["depth [m]"];
    CHECK(d["min"].get<double>() <= d["mean"].get<double>());
    CHECK(d["mean"].get<double>() <= d["max"].get<double>());
  }
  for (const char* id : {"primary", "depressor_cable", "secondary"})
    for (const char* end : {"tension_start [N]", "tension_end [N]"}) {
      const Json& c = s["cables"][id][end];
      CHECK(c["min"].get<double>() > 0.0);
      CHECK(c["min"].get<double>() <= c["mean"].get<double>());
      CHECK(c["mean"].get<double>() <= c["max"].get<double>());
    }
  CHECK(s["cables"]["primary"]["tension_start [N]"]["max"].get<double>() == Approx(max_abs(h.t_p0)));
}

TEST_CASE("two-part tow: the vehicle's integrated tow point stays on the cables", "[validation]") {
  // With the inertial-form compatibility rows (model.md M4) the gap is at solver
  // tolerance for the whole 600 s, not a slow drift.
  CHECK(head_sea().max_vehicle_gap < 1e-6);
}

TEST_CASE("two-part tow, following sea: the vehicle heaves more than in head sea", "[validation]") {
  const Figures head = figures_of(head_sea(), kHeadSeaOmega);
  const Figures f = figures_of(following_sea(), kFollowingSeaOmega);
  print_figures("following", 0.3, 1, f, kFollowingSeaClaims, std::size(kFollowingSeaClaims));
  for (const Claim& c : kFollowingSeaClaims) {
    INFO(c.name << ": " << f.*(c.field) << " against " << c.value << " +- " << c.tolerance);
    CHECK(std::abs(f.*(c.field) - c.value) <= c.tolerance);
  }
  // Paper Fig. 14: about 2.5 (the paper's heave is the total motion, model.md section 12.6).
  const double total = f.heave_vehicle / head.heave_vehicle, wave = f.wave_vehicle / head.wave_vehicle;
  INFO("following / head sea vehicle heave: total " << total << ", wave-frequency parts " << wave);
  CHECK(std::abs(total - kFollowingOverHead) <= kFollowingOverHeadTolerance);
  CHECK(std::abs(wave - kFollowingOverHeadWave) <= kFollowingOverHeadWaveTolerance);
  CHECK(following_sea().stats.retries == 0);
}

TEST_CASE("two-part tow: the convergence study bounds every documented tolerance", "[validation][slow]") {
  // Each documented figure of the shipped run moves by no more than its tolerance when dt is
  // refined to 0.1 and 0.05 s or the segments to 60/6/10 and 120/12/20 (the tolerances are
  // these changes, rounded up: docs/validation.md). Iteration counts are studied in segments only.
  const Figures head = figures_of(head_sea(), kHeadSeaOmega);
  const Figures follow = figures_of(following_sea(), kFollowingSeaOmega);
  check_study_column(-1, head, follow);
  for (int column = 0; column < static_cast<int>(std::size(kRefinements)); ++column) {
    const auto [dt, refine] = kRefinements[column];
    const History& hh = run_of("head", dt, refine);
    const History& hf = run_of("following", dt, refine);
    const Figures fh = figures_of(hh, kHeadSeaOmega), ff = figures_of(hf, kFollowingSeaOmega);
    check_study_column(column, fh, ff);
    print_figures("head", dt, refine, fh, kHeadSeaClaims, std::size(kHeadSeaClaims));
    print_figures("following", dt, refine, ff, kFollowingSeaClaims, std::size(kFollowingSeaClaims));
    CHECK(hh.stats.retries == 0);
    CHECK(hf.stats.retries == 0);
    auto study = [&](const Claim* claims, std::size_t n, const Figures& shipped_f, const Figures& refined) {
      for (std::size_t k = 0; k < n; ++k) {
        const Claim& c = claims[k];
        if (c.mesh_only && dt != 0.3) continue;
        INFO(c.name << " at dt " << dt << " s, segments x" << refine << ": " << refined.*(c.field)
                    << ", shipped run " << shipped_f.*(c.field) << ", tolerance " << c.tolerance);
        CHECK(std::abs(refined.*(c.field) - shipped_f.*(c.field)) <= c.tolerance);
      }
    };
    study(kHeadSeaClaims, std::size(kHeadSeaClaims), head, fh);
    study(kFollowingSeaClaims, std::size(kFollowingSeaClaims), follow, ff);
    for (double Figures::*mean_kn : {&Figures::p0_mean, &Figures::dn_mean}) {
      INFO("tension mean at dt " << dt << " s, segments x" << refine << ": " << fh.*mean_kn
                                 << " kN, shipped run " << head.*mean_kn << " kN");
      CHECK(std::abs(fh.*mean_kn - head.*mean_kn) < kTensionMeanStudyChange);
    }
    const double total = ff.heave_vehicle / fh.heave_vehicle, wave = ff.wave_vehicle / fh.wave_vehicle;
    INFO("following / head sea at dt " << dt << " s, segments x" << refine << ": total " << total << ", wave "
                                       << wave);
    CHECK(std::abs(total - follow.heave_vehicle / head.heave_vehicle) <= kFollowingOverHeadTolerance);
    CHECK(std::abs(wave - follow.wave_vehicle / head.wave_vehicle) <= kFollowingOverHeadWaveTolerance);
  }
  // The max |pitch| converged in dt: the peaks of the 3.6 s encounter period are resolved at
  // dt = 0.05 s (120 steps per period); the shipped dt = 0.3 s cuts them (docs/validation.md).
  const double converged = figures_of(run_of("head", 0.05, 1), kHeadSeaOmega).max_pitch;
  const double at_dt_01 = figures_of(run_of("head", 0.1, 1), kHeadSeaOmega).max_pitch;
  const double mesh_change = figures_of(run_of("head", 0.3, 4), kHeadSeaOmega).max_pitch - head.max_pitch;
  INFO("max |pitch| at dt 0.05 s " << converged << " deg (dt 0.1 s: " << at_dt_01
                                   << "); change of the shipped figure from 30 to 120 segments "
                                   << mesh_change);
  CHECK(std::abs(converged - kConvergedMaxPitch) <= kConvergedMaxPitchTolerance);
  CHECK(std::abs(converged - at_dt_01) + std::abs(mesh_change) <= kConvergedMaxPitchTolerance);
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

TEST_CASE("two-part tow: the vehicle's two added-mass forms side by side (docs/validation.md)",
          "[validation]") {
  // The table of docs/validation.md, "The vehicle's added mass": the shipped run in the
  // potential form (default) and the inertial form, figures of summary.json over 300-600 s,
  // each asserted to half a unit of the last digit the table gives.
  struct Row {
    const char* form;
    double vehicle_heave, vehicle_heave_wave, depressor_heave, ratio, max_pitch;
  };
  const Row rows[] = {{"potential", 0.080, 0.031, 0.290, 0.274, 1.06},
                      {"inertial", 0.046, 0.0009, 0.290, 0.159, 1.16}};
  std::vector<double> depressor_heaves;
  for (const Row& row : rows) {
    INFO(row.form << " form");
    Json j = shipped();
    for (auto& n : j["nodes"])
      if (n["id"] == "vehicle") n["added_mass_form"] = row.form;
    const History h = run_history(j, 600.0, 0.3, /*summary=*/true);
    const Json& nodes = h.summary["nodes"];
    const double vehicle = nodes["vehicle"]["heave_amplitude [m]"].get<double>();
    const double wave = nodes["vehicle"]["heave_amplitude_wave_frequency [m]"].get<double>();
    const double depressor = nodes["depressor"]["heave_amplitude [m]"].get<double>();
    INFO("vehicle heave " << vehicle << " m, at the wave frequency " << wave << " m, depressor " << depressor
                          << " m, max |pitch| " << max_abs(from(h, h.pitch, 300)) << " deg");
    CHECK(std::abs(vehicle - row.vehicle_heave) <= 5e-4);
    CHECK(std::abs(wave - row.vehicle_heave_wave) <= (row.vehicle_heave_wave < 0.01 ? 5e-5 : 5e-4));
    CHECK(std::abs(depressor - row.depressor_heave) <= 5e-4);
    CHECK(std::abs(vehicle / depressor - row.ratio) <= 5e-4);
    CHECK(std::abs(max_abs(from(h, h.pitch, 300)) - row.max_pitch) <= 5e-3);
    depressor_heaves.push_back(depressor);
  }
  // The depressor hardly feels the vehicle's form: the documented bound on the change of its
  // heave between the two forms, relative.
  INFO("depressor heave, potential " << depressor_heaves[0] << " m, inertial " << depressor_heaves[1]
                                     << " m");
  CHECK(std::abs(depressor_heaves[1] / depressor_heaves[0] - 1.0) < 1e-4);
}

TEST_CASE("two-part tow: single changes of the defaults the paper does not give move the max pitch",
          "[validation]") {
  // docs/validation.md, "Pitch": the shipped run with one default changed at a time, the max
  // |pitch| over 300-600 s asserted to half a unit of the last digit the table gives (a
  // regression guard at the table's precision; each figure's discretisation error is that of
  // the shipped run's max |pitch|, 0.15 deg).
  struct Variant {
    const char* change;
    std::function<void(Json&)> apply;
    double max_pitch;
  };
  auto node = [](Json& j, const char* id) -> Json& {
    for (auto& n : j["nodes"])
      if (n["id"] == id) return n;
    throw std::runtime_error(std::string("no node ") + id);
  };
  auto every_cable_ea = [](double ea) {
    return [ea](Json& j) {
      for (auto& [name, type] : j["cable_types"].items()) type["axial_stiffness"] = ea;
    };
  };
  const Variant variants[] = {
      {"EA 1.5e7 N", every_cable_ea(1.5e7), 1.13},
      {"EA 6.3e7 N", every_cable_ea(6.3e7), 0.98},
      {"depressor C_DD 0.2", [&](Json& j) { node(j, "depressor")["drag_coefficient"] = 0.2; }, 1.16},
      {"vehicle CDv 0.8", [&](Json& j) { node(j, "vehicle")["crossflow_drag_coefficient"] = 0.8; }, 1.08},
  };
  for (const Variant& v : variants) {
    Json j = shipped();
    v.apply(j);
    const History h = run_history(j, 600.0, 0.3);
    const double pitch = max_abs(from(h, h.pitch, 300));
    INFO(v.change << ": max |pitch| " << pitch << " deg");
    CHECK(std::abs(pitch - v.max_pitch) <= 5e-3);
    CHECK(h.stats.retries == 0);
  }
}
