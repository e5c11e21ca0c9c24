#include "elements/prescribed/motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/fast_trig.hpp"
#include "elements/prescribed/schedule.hpp"

namespace cablenet {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double encounter_frequency(double speed, double wave_period, Sea sea, double gravity) {
  const double omega = 2.0 * kPi / wave_period;  // wave frequency [rad/s]
  const double k = omega * omega / gravity;      // deep-water dispersion [1/m]
  return sea == Sea::kHead ? k * speed + omega : std::abs(omega - k * speed);
}

// ---------------------------------------------------------------- wave path (eq. 37)

std::optional<double> WavePathMotion::excitation_frequency() const {
  const bool waves = p_.wave_amplitude != 0.0 && (p_.surge_ratio != 0.0 || p_.heave_ratio != 0.0);
  if (!waves || !(p_.encounter_frequency > 0.0)) return std::nullopt;
  return p_.encounter_frequency;
}

Eigen::Vector3d WavePathMotion::position(double t) const {
  const double a = ramp(t) * p_.wave_amplitude;
  const double we = p_.encounter_frequency;
  return {-p_.speed * t + a * p_.surge_ratio * std::cos(we * t + p_.surge_phase),
          p_.sway_amplitude * std::cos(2.0 * kPi * t / p_.sway_period),
          a * p_.heave_ratio * std::cos(we * t + p_.heave_phase)};
}

Eigen::Vector3d WavePathMotion::velocity(double t) const {
  const double a = ramp(t) * p_.wave_amplitude;
  const double da = ramp_rate(t) * p_.wave_amplitude;
  const double we = p_.encounter_frequency;
  // One sin/cos pair per angle (the ship is evaluated at every Newton iteration).
  double cs, ss, ch, sh, sy, cy;
  sincos_fast(we * t + p_.surge_phase, ss, cs);
  sincos_fast(we * t + p_.heave_phase, sh, ch);
  const double wy = 2.0 * kPi / p_.sway_period;
  sincos_fast(wy * t, sy, cy);
  return {-p_.speed + p_.surge_ratio * (da * cs - a * we * ss), -p_.sway_amplitude * wy * sy,
          p_.heave_ratio * (da * ch - a * we * sh)};
}

// ---------------------------------------------------------------- time series

TimeSeriesMotion::TimeSeriesMotion(SeriesQuantity quantity, std::vector<double> times,
                                   std::vector<Eigen::Vector3d> values)
    : quantity_(quantity), t_(std::move(times)), v_(std::move(values)) {
  assert(!t_.empty() && t_.size() == v_.size());
  if (quantity_ == SeriesQuantity::kVelocity) {
    // Exact integral of the piecewise-linear velocity at the knots (trapezoid per segment).
    integral_.assign(t_.size(), Eigen::Vector3d::Zero());
    for (std::size_t k = 1; k < t_.size(); ++k)
      integral_[k] = integral_[k - 1] + 0.5 * (t_[k] - t_[k - 1]) * (v_[k - 1] + v_[k]);
  }
}

std::size_t TimeSeriesMotion::segment(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  return static_cast<std::size_t>(it - t_.begin()) - 1;
}

Eigen::Vector3d TimeSeriesMotion::position(double t) const {
  const std::size_t n = t_.size() - 1;
  if (quantity_ == SeriesQuantity::kPosition) {
    if (t <= t_[0]) return v_[0];
    if (t >= t_[n]) return v_[n];
    const std::size_t k = segment(t);
    const double s = (t - t_[k]) / (t_[k + 1] - t_[k]);
    return (1.0 - s) * v_[k] + s * v_[k + 1];
  }
  if (t <= t_[0]) return (t - t_[0]) * v_[0];
  if (t >= t_[n]) return integral_[n] + (t - t_[n]) * v_[n];
  const std::size_t k = segment(t);
  const double h = t - t_[k];
  const Eigen::Vector3d slope = (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
  return integral_[k] + h * v_[k] + 0.5 * h * h * slope;
}

Eigen::Vector3d TimeSeriesMotion::velocity(double t) const {
  const std::size_t n = t_.size() - 1;
  if (quantity_ == SeriesQuantity::kPosition) {
    if (t < t_[0] || t >= t_[n]) return Eigen::Vector3d::Zero();
    const std::size_t k = segment(t);
    return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
  }
  if (t <= t_[0]) return v_[0];
  if (t >= t_[n]) return v_[n];
  const std::size_t k = segment(t);
  const double s = (t - t_[k]) / (t_[k + 1] - t_[k]);
  return (1.0 - s) * v_[k] + s * v_[k + 1];
}

std::optional<MotionLaw::Horizon> TimeSeriesMotion::horizon() const {
  if (beyond_end_ == BeyondEnd::kHold) return std::nullopt;
  return Horizon{t_.back(), pointer_, "the time series " + file_};
}

namespace {

/// Splits a CSV line into finite numbers; false when a field is not a number.
bool parse_row(const std::string& line, std::vector<double>& out, std::string& bad) {
  out.clear();
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    const std::string f = b == std::string::npos ? "" : field.substr(b, e - b + 1);
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    if (f.empty() || *end != '\0' || !std::isfinite(v)) {
      bad = f;
      return false;
    }
    out.push_back(v);
  }
  return true;
}

}  // namespace

std::unique_ptr<TimeSeriesMotion> TimeSeriesMotion::parse(std::istream& in, const std::string& name,
                                                          SeriesQuantity quantity, const std::string& pointer,
                                                          Diagnostics& diag) {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> values;
  std::vector<double> row;
  std::string line, bad;
  bool header_seen = false, ok = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    const bool numeric = parse_row(line, row, bad);
    if (!header_seen) {
      header_seen = true;
      if (!numeric) continue;  // the header row
    }
    if (!numeric) {
      diag.add(pointer, where + "expected a number, got \"" + bad + "\"");
      ok = false;
      continue;
    }
    if (row.size() != 4) {
      diag.add(pointer, where + "expected 4 columns (t, x, y, z), got " + std::to_string(row.size()));
      ok = false;
      continue;
    }
    if (!times.empty() && !(row[0] > times.back())) {
      std::ostringstream m;
      m << where << "time " << row[0] << " s does not increase (previous row: " << times.back()
        << " s); times must be strictly increasing";
      diag.add(pointer, m.str());
      ok = false;
      continue;
    }
    times.push_back(row[0]);
    values.emplace_back(row[1], row[2], row[3]);
  }
  if (ok && times.empty()) {
    diag.add(pointer, name + ": no data rows (expected a header, then rows t,x,y,z)");
    ok = false;
  }
  if (!ok) return nullptr;
  return std::make_unique<TimeSeriesMotion>(quantity, std::move(times), std::move(values));
}

// ---------------------------------------------------------------- JSON

namespace {

constexpr double kDegree = kPi / 180.0;

std::shared_ptr<const KeyTable> constant_velocity_keys() {
  return make_table("motion_constant_velocity",
                    "Constant velocity: r(t) = U t (elements/prescribed/README.md)",
                    {vec3_key("velocity", "m/s", "U, inertial (x, y horizontal, z down)").required()});
}

std::shared_ptr<const KeyTable> wave_path_keys() {
  return make_table(
      "motion_wave_path", "Wave-and-sway path of model.md M21, eq. 37; the ship moves towards -x",
      {non_negative_key("speed", "m/s", "V0, ship speed (towards -x)").required(),
       non_negative_key("wave_amplitude", "m", "eta0, wave amplitude").defaults_to(0.0),
       positive_key("wave_period", "s", "T0, wave period").defaults_to(6.0),
       choice_key("sea", {"head", "following"},
                  "'head': we = k V0 + 2 pi/T0; 'following': we = |2 pi/T0 - k V0|, k = (2 pi/T0)^2/g")
           .defaults_to("head"),
       non_negative_key("encounter_frequency", "rad/s", "we; overrides sea and wave_period")
           .defaults_from("from sea, wave_period, speed and gravity"),
       non_negative_key("sway_amplitude", "m", "eta_y, sway amplitude").defaults_to(0.0),
       positive_key("sway_period", "s", "T_y, sway period").defaults_to(150.0),
       number_key("surge_ratio", "-", "rs, surge amplitude / wave amplitude").defaults_to(0.1),
       number_key("heave_ratio", "-", "rh, heave amplitude / wave amplitude").defaults_to(0.9),
       number_key("surge_phase", "deg", "phi_s, surge phase").defaults_to(0.0),
       number_key("heave_phase", "deg", "phi_h, heave phase").defaults_to(0.0),
       non_negative_key("ramp_time", "s", "the wave part starts smoothly over this time (0: no ramp)")
           .defaults_to(0.0)});
}

std::shared_ptr<const KeyTable> time_series_keys() {
  KeySpec file = string_key("file", "CSV path, relative to the topology file's folder").required();
  file.non_empty = true;
  return make_table(
      "motion_time_series",
      "Piecewise-linear time series from a CSV file (header row, then rows t,x,y,z with strictly increasing "
      "t)",
      {file,
       choice_key("quantity", {"velocity", "position"},
                  "What the CSV columns x, y, z are: velocity [m/s] or position [m] (inertial)")
           .required(),
       choice_key(
           "beyond_end", {"error", "hold"},
           "A run longer than the series: 'error' (refused when the file is loaded) or 'hold' (the last "
           "value is held: the velocity, or the position)")
           .defaults_to("error")});
}

std::unique_ptr<MotionLaw> parse_wave_path(Params& p, const BuildContext& ctx) {
  const double gravity = ctx.env ? ctx.env->gravity : Environment{}.gravity;
  WavePathParams w;
  w.speed = p.get<double>("speed");
  w.wave_amplitude = p.get<double>("wave_amplitude");
  const double period = p.get<double>("wave_period");
  const Sea sea = p.get<std::string>("sea") == "head" ? Sea::kHead : Sea::kFollowing;
  w.encounter_frequency =
      p.get<double>("encounter_frequency",
                    p.has("encounter_frequency") ? 0.0 : encounter_frequency(w.speed, period, sea, gravity));
  w.sway_amplitude = p.get<double>("sway_amplitude");
  w.sway_period = p.get<double>("sway_period");
  w.surge_ratio = p.get<double>("surge_ratio");
  w.heave_ratio = p.get<double>("heave_ratio");
  w.surge_phase = p.get<double>("surge_phase") * kDegree;
  w.heave_phase = p.get<double>("heave_phase") * kDegree;
  w.ramp_time = p.get<double>("ramp_time");
  return std::make_unique<WavePathMotion>(w);
}

std::unique_ptr<MotionLaw> parse_time_series(Params& p, const BuildContext& ctx) {
  const bool has_file = p.has("file");
  const std::string file = p.get<std::string>("file");
  const SeriesQuantity quantity =
      p.get<std::string>("quantity") == "position" ? SeriesQuantity::kPosition : SeriesQuantity::kVelocity;
  const bool hold = p.get<std::string>("beyond_end") == "hold";
  if (!has_file || file.empty()) {
    if (has_file) p.diagnostics().add(p.pointer("file"), "expected a file name, got an empty string");
    return nullptr;
  }
  std::filesystem::path path(file);
  if (path.is_relative() && !ctx.base_dir.empty()) path = std::filesystem::path(ctx.base_dir) / path;
  // Read (and hashed) once: the run records the hash of the very bytes parsed here.
  const std::optional<std::string> bytes =
      read_data_file(path.string(), "time series", p.pointer("file"), ctx, p.diagnostics());
  if (!bytes) return nullptr;
  std::istringstream in(*bytes);
  auto series = TimeSeriesMotion::parse(in, path.string(), quantity, p.pointer("file"), p.diagnostics());
  if (series)
    series->set_beyond_end(hold ? TimeSeriesMotion::BeyondEnd::kHold : TimeSeriesMotion::BeyondEnd::kError,
                           p.pointer("file"), file);
  return series;
}

}  // namespace

std::shared_ptr<const TaggedTables> motion_keys() {
  // Built once: the ship's table (the schema) and parse_motion (the reading) share it, and
  // Params keep pointers into it.
  static const std::shared_ptr<const TaggedTables> laws = [] {
    auto t = std::make_shared<TaggedTables>();
    t->name = "motion";
    t->description =
        "Motion law: constant_velocity, wave_path (model.md M21, eq. 37), time_series (CSV) or schedule "
        "(legs, "
        "model.md M39)";
    t->variants = {{"constant_velocity", constant_velocity_keys()},
                   {"wave_path", wave_path_keys()},
                   {"time_series", time_series_keys()},
                   {"schedule", schedule_keys()}};
    return t;
  }();
  return laws;
}

std::unique_ptr<MotionLaw> parse_motion(Params& p, const BuildContext& ctx) {
  const std::shared_ptr<const TaggedTables> laws = motion_keys();
  const std::size_t before = p.diagnostics().problems().size();
  const std::string type = p.choice("type", laws->names());
  // With a missing or unknown type, the other keys are not reported: the type problem says enough.
  const bool type_ok = p.diagnostics().problems().size() == before;
  std::unique_ptr<MotionLaw> law;
  if (type_ok) {
    p.declare(laws->find(type));
    if (type == "constant_velocity")
      law = std::make_unique<ConstantVelocityMotion>(p.get<Eigen::Vector3d>("velocity"));
    else if (type == "wave_path")
      law = parse_wave_path(p, ctx);
    else if (type == "schedule")
      law = parse_schedule(p);
    else
      law = parse_time_series(p, ctx);
    p.finish();
  }
  if (!law) law = std::make_unique<FixedMotion>();
  return law;
}

}  // namespace cablenet
