#pragma once
// The "schedule" motion law: a ship manoeuvre as a list of legs (straight runs, turns,
// speed changes), each integrated in closed form so that r(t) and dr/dt agree exactly
// (docs/model.md M39). Horizontal only: the tow point keeps its depth.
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

/// r(t): the leg containing t (the first leg, extended backwards, before it starts).
/// Legs are contiguous: every gap the user left between legs is a straight leg.
class ScheduleMotion : public MotionLaw {
 public:
  /// `legs` non-empty, contiguous (each leg's start is the previous one's end), the last
  /// one straight and open-ended.
  explicit ScheduleMotion(std::vector<ScheduleLeg> legs) : legs_(std::move(legs)) {}
  Eigen::Vector3d position(double t) const override { return leg(t).position(t); }
  Eigen::Vector3d velocity(double t) const override { return leg(t).velocity(t); }
  std::string_view name() const override { return "schedule"; }
  const std::vector<ScheduleLeg>& legs() const { return legs_; }
  /// The track, one entry per leg: kind, start/end time, start position, heading, speed.
  Json describe(const Eigen::Vector3d& base) const override;

 private:
  const ScheduleLeg& leg(double t) const;
  std::vector<ScheduleLeg> legs_;
};

/// Reads a "schedule" motion object (keys: docs/topology-format.md); nullptr on problems,
/// each reported at its pointer.
std::unique_ptr<MotionLaw> parse_schedule(Params& p);
/// The keys of a "schedule" motion (and of its legs).
std::shared_ptr<const KeyTable> schedule_keys();

}  // namespace cablenet
