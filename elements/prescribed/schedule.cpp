#include "elements/prescribed/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cablenet {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

Eigen::Vector3d direction(double heading) { return {std::cos(heading), std::sin(heading), 0.0}; }

const char* kind_name(ScheduleLeg::Kind k) {
  switch (k) {
    case ScheduleLeg::Kind::kTurn:
      return "turn";
    case ScheduleLeg::Kind::kSpeedChange:
      return "speed_change";
    default:
      return "straight";
  }
}
/// A heading [rad] in degrees from 0 to 360, as a track reports it.
double compass_degrees(double heading) {
  const double d = std::fmod(heading / kDegree, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}
}  // namespace

// model.md M39: each leg integrated in closed form from its start.
double ScheduleLeg::heading_at(double t) const { return heading + turn_rate * (t - start); }

double ScheduleLeg::speed_at(double t) const { return speed + acceleration * (t - start); }

Eigen::Vector3d ScheduleLeg::velocity(double t) const { return speed_at(t) * direction(heading_at(t)); }

Eigen::Vector3d ScheduleLeg::position(double t) const {
  const double tau = t - start;
  if (turn_rate == 0.0) return origin + (speed * tau + 0.5 * acceleration * tau * tau) * direction(heading);
  // A turn at constant speed V and rate w: the arc (V/w)(sin psi - sin psi0, cos psi0 - cos psi).
  const double psi = heading_at(t), r = speed / turn_rate;
  return origin + Eigen::Vector3d(r * (std::sin(psi) - std::sin(heading)),
                                  r * (std::cos(heading) - std::cos(psi)), 0.0);
}

// model.md M39a.
double ScheduleHeave::frequency() const { return 2.0 * kPi / period; }

double ScheduleHeave::position(double t) const {
  if (amplitude == 0.0) return 0.0;
  return smooth_ramp(t, ramp_time) * amplitude * std::cos(frequency() * t + phase);
}

double ScheduleHeave::velocity(double t) const {
  if (amplitude == 0.0) return 0.0;
  const double w = frequency(), angle = w * t + phase;
  return amplitude *
         (smooth_ramp_rate(t, ramp_time) * std::cos(angle) - smooth_ramp(t, ramp_time) * w * std::sin(angle));
}

Eigen::Vector3d ScheduleMotion::position(double t) const {
  return leg(t).position(t) + Eigen::Vector3d(0.0, 0.0, heave_.position(t));
}

Eigen::Vector3d ScheduleMotion::velocity(double t) const {
  return leg(t).velocity(t) + Eigen::Vector3d(0.0, 0.0, heave_.velocity(t));
}

std::optional<double> ScheduleMotion::excitation_frequency() const {
  if (heave_.amplitude == 0.0) return std::nullopt;
  return heave_.frequency();
}

const ScheduleLeg& ScheduleMotion::leg(double t) const {
  // The last leg starting at or before t; the first one extended backwards before that.
  const auto it = std::upper_bound(legs_.begin(), legs_.end(), t,
                                   [](double x, const ScheduleLeg& l) { return x < l.start; });
  return it == legs_.begin() ? legs_.front() : *(it - 1);
}

Json ScheduleMotion::describe(const Eigen::Vector3d& base) const {
  Json track = Json::array();
  for (const ScheduleLeg& l : legs_) {
    const Eigen::Vector3d p = base + l.origin;
    const bool open = !std::isfinite(l.end);
    track.push_back({{"leg", kind_name(l.kind)},
                     {"start [s]", l.start},
                     {"end [s]", open ? Json(nullptr) : Json(l.end)},
                     {"position [m]", Json::array({p.x(), p.y(), p.z()})},
                     {"heading [deg]", compass_degrees(l.heading)},
                     {"speed [m/s]", l.speed},
                     {"end_heading [deg]", open ? Json(nullptr) : Json(compass_degrees(l.heading_at(l.end)))},
                     {"end_speed [m/s]", open ? Json(nullptr) : Json(l.speed_at(l.end))}});
  }
  return track;
}

}  // namespace cablenet
