// JSON of the "schedule" motion law (keys: elements/prescribed/README.md; validation messages
// at each leg's pointer).
#include <cmath>
#include <limits>
#include <sstream>

#include "elements/prescribed/schedule.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Where the ship is when a leg starts.
struct ShipState {
  double t = 0.0;  ///< [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double heading = 0.0;  ///< [rad]
  double speed = 0.0;    ///< [m/s]
};

ScheduleLeg leg_from(const ShipState& s, ScheduleLeg::Kind kind) {
  ScheduleLeg l;
  l.kind = kind;
  l.start = s.t;
  l.origin = s.position;
  l.heading = s.heading;
  l.speed = s.speed;
  return l;
}

ShipState state_at(const ScheduleLeg& l, double t) {
  return {t, l.position(t), l.heading_at(t), l.speed_at(t)};
}

std::string seconds(double t) {
  std::ostringstream m;
  m << t << " s";
  return m.str();
}

/// Heading change [rad] of a turn leg ("angle", or "to_heading" with "direction").
double turn_angle(Params& p, double heading) {
  if (p.has("angle") == p.has("to_heading")) {
    p.diagnostics().add(p.pointer(),
                        "a turn needs exactly one of \"angle\" (deg, + = starboard, heading "
                        "increasing) or \"to_heading\" (deg)");
    p.accept("angle"), p.accept("to_heading"), p.accept("direction");
    return 0.0;
  }
  if (p.has("angle")) {
    const double a = p.number("angle") * kDegree;
    if (a == 0.0) p.diagnostics().add(p.pointer("angle"), "expected a nonzero angle [deg]");
    return a;
  }
  const double target = p.number("to_heading") * kDegree;
  const std::string dir = p.get<std::string>("direction");
  double d = std::remainder(target - heading, 2.0 * kPi);  // (-pi, pi]
  if (dir == "starboard" && d < 0.0) d += 2.0 * kPi;
  if (dir == "port" && d > 0.0) d -= 2.0 * kPi;
  return d;
}

/// Reads one turn leg; its turn rate is signed like the angle.
ScheduleLeg read_turn(Params& p, const ShipState& s) {
  ScheduleLeg l = leg_from(s, ScheduleLeg::Kind::kTurn);
  const double angle = turn_angle(p, s.heading);
  double rate = 0.0;  // |w| [rad/s]
  if (p.has("rate") == p.has("radius")) {
    p.diagnostics().add(p.pointer(),
                        "a turn needs exactly one of \"rate\" (deg/s, > 0) or \"radius\" (m, > 0)");
    p.accept("rate"), p.accept("radius");
  } else if (p.has("rate")) {
    rate = p.positive("rate") * kDegree;
  } else {
    const double radius = p.positive("radius");
    if (!(s.speed > 0.0))
      p.diagnostics().add(p.pointer("radius"),
                          "a turn of a given radius needs the ship moving; its speed is " +
                              std::to_string(s.speed) + " m/s when this leg starts");
    else if (radius > 0.0)
      rate = s.speed / radius;
  }
  l.turn_rate = std::copysign(rate, angle);
  l.end = rate > 0.0 ? s.t + std::abs(angle) / rate : s.t;
  return l;
}

/// Reads one speed-change leg (an acceleration or a deceleration to "to_speed").
ScheduleLeg read_speed_change(Params& p, const ShipState& s) {
  ScheduleLeg l = leg_from(s, ScheduleLeg::Kind::kSpeedChange);
  const double to = p.non_negative("to_speed");
  double duration = 0.0;
  if (p.has("rate") == p.has("duration")) {
    p.diagnostics().add(p.pointer(),
                        "a speed change needs exactly one of \"rate\" (m/s^2, > 0) or \"duration\" (s, > 0)");
    p.accept("rate"), p.accept("duration");
  } else if (p.has("rate")) {
    duration = std::abs(to - s.speed) / p.positive("rate");
  } else {
    duration = p.positive("duration");
  }
  if (duration > 0.0 && std::isfinite(duration)) l.acceleration = (to - s.speed) / duration;
  l.end = s.t + duration;
  return l;
}

}  // namespace

std::shared_ptr<const KeyTable> schedule_leg_keys() {
  const Json by_type = Json::parse(R"({"allOf": [
    {"if": {"properties": {"type": {"const": "turn"}}, "required": ["type"]},
     "then": {"oneOf": [{"required": ["rate"]}, {"required": ["radius"]}],
              "allOf": [{"oneOf": [{"required": ["angle"]}, {"required": ["to_heading"]}]}]}},
    {"if": {"properties": {"type": {"const": "speed_change"}}, "required": ["type"]},
     "then": {"required": ["to_speed"], "oneOf": [{"required": ["rate"]}, {"required": ["duration"]}]}}]})");
  return make_table(
      "schedule_leg",
      "One leg: straight (keeps speed and heading), turn (keeps speed) or speed_change (keeps heading)",
      {choice_key("type", {"straight", "turn", "speed_change"}, "What the leg does").required(),
       non_negative_key(
           "start", "s",
           "when the leg starts (default: when the previous leg ends; a gap is run straight); legs may "
           "not overlap"),
       non_negative_key("duration", "s",
                        "straight: >= 0 (absent: until the next leg's start, or for ever on the last leg); "
                        "speed_change: > 0 (or rate)"),
       positive_key("rate", "deg/s or m/s^2",
                    "turn: the turn rate (or radius); speed_change: the acceleration (or duration)"),
       positive_key("radius", "m", "turn: the radius (or rate); needs the ship moving"),
       number_key("angle", "deg",
                  "turn: nonzero, + = starboard (heading increasing), - = port (or to_heading)"),
       number_key("to_heading", "deg", "turn: the heading to turn to (or angle)"),
       choice_key("direction", {"shortest", "starboard", "port"}, "turn with to_heading: which way round")
           .defaults_to("shortest"),
       non_negative_key("to_speed", "m/s", "speed_change: the speed to reach")},
      by_type);
}

std::shared_ptr<const KeyTable> schedule_heave_keys() {
  return make_table(
      "schedule_heave",
      "The tow point's heave in a regular swell, zeta = rho(t) a cos(2 pi t / period + phase), down "
      "positive (model.md M39a)",
      {non_negative_key("amplitude", "m", "a, the heave amplitude").required(),
       positive_key("period", "s", "the encounter period of the swell").required(),
       number_key("phase", "deg", "the phase at t = 0").defaults_to(0.0),
       non_negative_key("ramp_time", "s", "the heave starts smoothly over this time (0: no ramp)")
           .defaults_to(0.0)});
}

std::shared_ptr<const KeyTable> schedule_keys() {
  // Built once (motion_keys keeps it); Params of the legs keep a pointer into it.
  static const std::shared_ptr<const KeyTable> table =
      make_table("motion_schedule",
                 "A manoeuvre as a list of legs, each integrated in closed form (model.md M39; "
                 "elements/prescribed/README.md)",
                 {non_negative_key("speed", "m/s", "the speed at t = 0").required(),
                  number_key("heading", "deg",
                             "the heading at t = 0; 0 = +x, 90 = +y (clockwise seen from above, z down)")
                      .defaults_to(0.0),
                  array_key("legs", object_key("", schedule_leg_keys(), ""),
                            "The legs in order; after the last one the ship runs straight on")
                      .required(),
                  object_key("heave", schedule_heave_keys(),
                             "A regular heave of the tow point along the track (none by default)")});
  return table;
}

// model.md M39. Builds contiguous legs: every gap before an explicit "start" is a straight
// leg, and the ship runs straight on after the last leg.
std::unique_ptr<MotionLaw> parse_schedule(Params& p) {
  Diagnostics& diag = p.diagnostics();
  const std::size_t before = diag.problems().size();
  ShipState s;
  s.speed = p.get<double>("speed");
  s.heading = p.get<double>("heading") * kDegree;
  const Json* raw = p.raw("legs");
  const std::string where = p.pointer("legs");
  std::vector<ScheduleLeg> legs{leg_from(s, ScheduleLeg::Kind::kStraight)};
  if (!raw || !raw->is_array() || raw->empty())
    diag.add(
        where,
        "expected a non-empty array of legs ({\"type\": \"straight\" | \"turn\" | \"speed_change\", ...})");
  const std::size_t n = raw && raw->is_array() ? raw->size() : 0;
  bool open_straight = false;  // the last leg read is straight without a duration: it ends at the next start
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = where + "/" + std::to_string(i);
    if (!(*raw)[i].is_object()) {
      diag.add(at, "expected a leg object ({\"type\": \"straight\" | \"turn\" | \"speed_change\", ...})");
      continue;
    }
    Params leg((*raw)[i], at, diag, p.declared()->find("legs")->item->table.get());
    const std::string type = leg.choice("type", {"straight", "turn", "speed_change"});
    if (leg.has("start")) {
      const double start = leg.non_negative("start");
      const double earliest = open_straight ? legs.back().start : s.t;
      if (start < earliest) {
        diag.add(leg.pointer("start"), "the leg starts at " + seconds(start) + ", before the previous leg " +
                                           (open_straight ? "starts" : "ends") + " at " + seconds(earliest) +
                                           "; legs may not overlap");
      } else if (open_straight) {
        s = state_at(legs.back(), start);  // the open straight leg ends here
      } else if (start > s.t) {
        legs.push_back(leg_from(s, ScheduleLeg::Kind::kStraight));  // straight on up to the start
        s = state_at(legs.back(), start);
      }
    } else {
      leg.accept("start");  // every leg may have one: the unknown-key message lists it
      if (open_straight)
        diag.add(
            at,
            "this leg has no \"start\" and the straight leg before it no \"duration\": say when one ends");
    }
    open_straight = false;
    ScheduleLeg l;
    if (type == "turn") {
      l = read_turn(leg, s);
    } else if (type == "speed_change") {
      l = read_speed_change(leg, s);
    } else {
      if (leg.has("speed")) {
        leg.accept("speed");
        diag.add(leg.pointer("speed"),
                 "a straight leg keeps the speed the ship has when it starts; change the "
                 "speed with a leg {\"type\": \"speed_change\", \"to_speed\": V, "
                 "\"rate\": A} (or \"duration\": S)");
      }
      l = leg_from(s, ScheduleLeg::Kind::kStraight);
      open_straight = !leg.has("duration");
      l.end = open_straight ? kInfinity : s.t + leg.non_negative("duration");
    }
    leg.finish();
    legs.push_back(l);
    if (!open_straight) s = state_at(l, l.end);
  }
  ScheduleHeave heave;
  if (p.has("heave")) {
    Params h = p.sub("heave");
    heave.amplitude = h.get<double>("amplitude");
    heave.period = h.get<double>("period");
    heave.phase = h.get<double>("phase") * kDegree;
    heave.ramp_time = h.get<double>("ramp_time");
    h.finish();
  }
  p.finish();
  if (diag.problems().size() != before) return nullptr;
  // The ship runs straight on after the last leg.
  if (!open_straight) legs.push_back(leg_from(s, ScheduleLeg::Kind::kStraight));
  for (std::size_t k = 0; k + 1 < legs.size(); ++k) legs[k].end = legs[k + 1].start;
  legs.back().end = kInfinity;
  // Zero-length legs (a turn by 0 deg, the initial straight of a schedule that turns at once)
  // change nothing and would only clutter the track.
  std::vector<ScheduleLeg> kept;
  for (const ScheduleLeg& l : legs)
    if (l.end > l.start) kept.push_back(l);
  return std::make_unique<ScheduleMotion>(std::move(kept), heave);
}

}  // namespace cablenet
