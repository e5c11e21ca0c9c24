#pragma once
// Motion laws of prescribed nodes (ship tow points, anchors): a path offset r(t) and its
// analytic time derivative. The node's position is base + r(t) (elements/prescribed/README.md).
#include <Eigen/Core>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/params.hpp"
#include "core/registry.hpp"
#include "core/smooth_ramp.hpp"

namespace cablenet {

/// A prescribed path. Both functions are pure and allocation-free (they are called
/// from NodeElement::evaluate).
class MotionLaw {
 public:
  virtual ~MotionLaw() = default;
  /// Path offset r(t) [m, inertial, k down].
  virtual Eigen::Vector3d position(double t) const = 0;
  /// dr/dt [m/s, inertial]: the analytic derivative of position().
  virtual Eigen::Vector3d velocity(double t) const = 0;
  /// JSON name of the law ("fixed", "constant_velocity", ...).
  virtual std::string_view name() const = 0;
  /// True when the user gave the velocity itself (a velocity series): it is then imposed
  /// pointwise at the new level. A path (analytic or a position series) is imposed so that
  /// the trapezoidal track follows it exactly (model.md M6); for a velocity with kinks
  /// inside a step that recursion would ring at the Nyquist frequency instead.
  virtual bool imposes_velocity() const { return false; }
  /// Angular frequency [rad/s] of the path's wave-frequency motion, when it has one: the
  /// encounter frequency of a wave path with waves (model.md M21). The results summary fits
  /// every body's heave at it (docs/outputs.md). None for paths without waves.
  virtual std::optional<double> excitation_frequency() const { return std::nullopt; }
  /// The path as the results summary reports it (a schedule's track, docs/outputs.md), with
  /// positions offset by the ship's `base` [m]; null for laws with nothing to add.
  virtual Json describe(const Eigen::Vector3d& /*base*/) const { return nullptr; }
  /// Where the law's data end, for laws that must not be run past them (a time series
  /// without "beyond_end": "hold").
  struct Horizon {
    double end = 0.0;     ///< last time of the data [s]
    std::string pointer;  ///< JSON pointer of the data's key (the series' "file")
    std::string source;   ///< what ends there ("the time series FILE")
  };
  virtual std::optional<Horizon> horizon() const { return std::nullopt; }
};

/// r(t) = 0 (anchors).
class FixedMotion : public MotionLaw {
 public:
  Eigen::Vector3d position(double) const override { return Eigen::Vector3d::Zero(); }
  Eigen::Vector3d velocity(double) const override { return Eigen::Vector3d::Zero(); }
  std::string_view name() const override { return "fixed"; }
};

/// r(t) = U t.
class ConstantVelocityMotion : public MotionLaw {
 public:
  explicit ConstantVelocityMotion(const Eigen::Vector3d& velocity) : velocity_(velocity) {}
  Eigen::Vector3d position(double t) const override { return velocity_ * t; }
  Eigen::Vector3d velocity(double) const override { return velocity_; }
  std::string_view name() const override { return "constant_velocity"; }

 private:
  Eigen::Vector3d velocity_;  ///< U [m/s, inertial]
};

enum class Sea { kHead, kFollowing };

/// Encounter frequency omega_e [rad/s] of a ship at speed V0 [m/s] in deep-water waves of
/// period T0 [s] (model.md M21): k = (2 pi/T0)^2/g; head sea k V0 + 2 pi/T0, following
/// sea |2 pi/T0 - k V0|.
double encounter_frequency(double speed, double wave_period, Sea sea, double gravity);

/// Parameters of the wave path of model.md M21, eq. 37. Angles in radians here.
struct WavePathParams {
  double speed = 0.0;                ///< V0 [m/s]; the ship moves towards -i
  double wave_amplitude = 0.0;       ///< eta0 [m]
  double encounter_frequency = 0.0;  ///< omega_e [rad/s]
  double sway_amplitude = 0.0;       ///< eta_y [m]
  double sway_period = 150.0;        ///< T_y [s]
  double surge_ratio = 0.1;          ///< rs [-]
  double heave_ratio = 0.9;          ///< rh [-]
  double surge_phase = 0.0;          ///< phi_s [rad]
  double heave_phase = 0.0;          ///< phi_h [rad]
  double ramp_time = 0.0;            ///< [s]; 0 = no ramp
};

/// model.md M21 (the paper's eq. 37):
///   r(t) = [-V0 t + rho(t) eta0 rs cos(we t + phi_s)] i + eta_y cos(2 pi t/T_y) j
///          + rho(t) eta0 rh cos(we t + phi_h) k,
/// where the ramp rho(t) = 0.5 (1 - cos(pi t/ramp_time)) for 0 <= t < ramp_time, 0 before,
/// 1 after (rho = 1 when ramp_time = 0). rho is C1, so the wave part and its velocity
/// start from zero and a nonzero phase does not jolt the steady start (model.md M21).
/// The sway is not ramped: its velocity is zero at t = 0 anyway.
class WavePathMotion : public MotionLaw {
 public:
  explicit WavePathMotion(const WavePathParams& p) : p_(p) {}
  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;
  std::string_view name() const override { return "wave_path"; }
  /// omega_e when the path has a wave part (eta0 != 0, rs or rh != 0, omega_e > 0); the
  /// sway of period T_y is a manoeuvre, not a wave, and does not count.
  std::optional<double> excitation_frequency() const override;
  const WavePathParams& params() const { return p_; }
  /// The ramp rho(t) and its derivative [1/s].
  double ramp(double t) const { return smooth_ramp(t, p_.ramp_time); }
  double ramp_rate(double t) const { return smooth_ramp_rate(t, p_.ramp_time); }

 private:
  WavePathParams p_;
};

enum class SeriesQuantity { kVelocity, kPosition };

/// A tabulated path. Velocity series: v(t) piecewise linear, held at its end values outside
/// [t_0, t_n]; r(t) is its exact (piecewise quadratic) integral from t_0, so r(t_0) = 0.
/// Position series: r(t) piecewise linear, held at its end values outside [t_0, t_n];
/// v(t) is its derivative: the slope of the segment [t_k, t_k+1) containing t (right-sided
/// at the knots), zero outside [t_0, t_n).
class TimeSeriesMotion : public MotionLaw {
 public:
  /// What a run beyond the last row does (the series' "beyond_end" key).
  enum class BeyondEnd { kError, kHold };
  /// `times` strictly increasing, non-empty; `values` the same length.
  TimeSeriesMotion(SeriesQuantity quantity, std::vector<double> times, std::vector<Eigen::Vector3d> values);
  /// Parses a CSV read from `name`: a header row (skipped unless it is numeric), then rows
  /// t,x,y,z with strictly increasing t. Blank lines and lines starting with '#' are skipped.
  /// Problems go to `diag` at `pointer`, each naming the file and line; nullptr on failure.
  static std::unique_ptr<TimeSeriesMotion> parse(std::istream& in, const std::string& name,
                                                 SeriesQuantity quantity, const std::string& pointer,
                                                 Diagnostics& diag);

  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;
  std::string_view name() const override { return "time_series"; }
  bool imposes_velocity() const override { return quantity_ == SeriesQuantity::kVelocity; }
  SeriesQuantity quantity() const { return quantity_; }
  /// With BeyondEnd::kError the loader refuses a run longer than the series; `pointer`
  /// and `file` name it in that message.
  void set_beyond_end(BeyondEnd b, std::string pointer, std::string file) {
    beyond_end_ = b;
    pointer_ = std::move(pointer);
    file_ = std::move(file);
  }
  std::optional<Horizon> horizon() const override;

 private:
  /// Index k of the segment with t_k <= t < t_k+1 (requires t_0 <= t < t_n).
  std::size_t segment(double t) const;

  SeriesQuantity quantity_;
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> v_;         ///< tabulated values (velocity or position)
  std::vector<Eigen::Vector3d> integral_;  ///< velocity series: r(t_k)
  BeyondEnd beyond_end_ = BeyondEnd::kHold;
  std::string pointer_, file_;
};

/// Builds a motion law from a "motion" object ({"type": ..., ...}); reads every key of
/// the object and calls p.finish(). Returns a FixedMotion (and records a problem) when
/// the object is unusable, so construction can continue and report everything at once.
std::unique_ptr<MotionLaw> parse_motion(Params& p, const BuildContext& ctx);
/// The motion laws' keys, by "type" (the ship's "motion").
std::shared_ptr<const TaggedTables> motion_keys();

}  // namespace cablenet
