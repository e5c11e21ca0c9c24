#pragma once
// The "schedule" motion law: a ship manoeuvre as a list of legs (straight runs, turns,
// speed changes), each integrated in closed form so that r(t) and dr/dt agree exactly
// (docs/model.md M39), with an optional regular heave of the tow point in a swell (M39a).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/params.hpp"
#include "core/registry.hpp"
#include "elements/prescribed/motion.hpp"

namespace cablenet {

/// One leg of a schedule, as integrated: it starts at `start` [s] at offset `origin` [m]
/// with heading `heading` [rad] (0 = +x, pi/2 = +y: clockwise seen from above, z down) and
/// speed `speed` [m/s], turns at `turn_rate` [rad/s] and changes speed at `acceleration`
/// [m/s^2] (one of the two is zero) until the next leg starts.
struct ScheduleLeg {
  enum class Kind { kStraight, kTurn, kSpeedChange };
  Kind kind = Kind::kStraight;
  double start = 0.0;
  double end = 0.0;  ///< [s]; the next leg's start (infinity for the last)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double heading = 0.0;
  double speed = 0.0;
  double turn_rate = 0.0;
  double acceleration = 0.0;
  /// Offset, velocity and heading at time t within (or beyond) the leg.
  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  double heading_at(double t) const;
  double speed_at(double t) const;
};

/// The tow point's heave in a regular swell met at the encounter period `period` (model.md
/// M39a): zeta(t) = rho(t) a cos(2 pi t / period + phase) along k, rho the C1 ramp of M21.
struct ScheduleHeave {
  double amplitude = 0.0;  ///< a [m]; 0 = no heave
  double period = 0.0;     ///< [s], > 0 when amplitude != 0
  double phase = 0.0;      ///< [rad]
  double ramp_time = 0.0;  ///< [s]; 0 = no ramp
  double frequency() const;
  double position(double t) const;
  double velocity(double t) const;
};

/// r(t): the leg containing t (the first leg, extended backwards, before it starts), plus the
/// heave. Legs are contiguous: every gap the user left between legs is a straight leg.
class ScheduleMotion : public MotionLaw {
 public:
  /// `legs` non-empty, contiguous (each leg's start is the previous one's end), the last
  /// one straight and open-ended.
  explicit ScheduleMotion(std::vector<ScheduleLeg> legs, ScheduleHeave heave = {})
      : legs_(std::move(legs)), heave_(heave) {}
  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;
  std::string_view name() const override { return "schedule"; }
  /// The heave's angular frequency, when the schedule has one (the summary fits every body's
  /// heave at it, docs/outputs.md).
  std::optional<double> excitation_frequency() const override;
  const std::vector<ScheduleLeg>& legs() const { return legs_; }
  /// The track, one entry per leg: kind, start/end time, start position, heading, speed.
  Json describe(const Eigen::Vector3d& base) const override;

 private:
  const ScheduleLeg& leg(double t) const;
  std::vector<ScheduleLeg> legs_;
  ScheduleHeave heave_;
};

/// Reads a "schedule" motion object (keys: docs/topology-format.md); nullptr on problems,
/// each reported at its pointer.
std::unique_ptr<MotionLaw> parse_schedule(Params& p);
/// The keys of a "schedule" motion (and of its legs).
std::shared_ptr<const KeyTable> schedule_keys();

}  // namespace cablenet
