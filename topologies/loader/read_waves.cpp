#include "topologies/loader/read_waves.hpp"

#include <algorithm>
#include <string>

namespace cablenet {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::shared_ptr<const KeyTable> wave_component_keys() {
  return make_table(
      "wave_component",
      "One regular deep-water (Airy) wave: surface elevation a cos(k (x cos beta + y sin beta) - 2 pi t / T "
      "+ "
      "phase), k = (2 pi / T)^2 / g (docs/model.md M44)",
      {non_negative_key("amplitude", "m", "a, the surface elevation's amplitude (half the wave height)")
           .required(),
       positive_key("period", "s", "T, the period at a fixed point (not the encounter period)").required(),
       number_key("direction", "deg",
                  "beta, the direction the waves travel towards: 0 = +x, 90 = +y (as the schedule's heading)")
           .defaults_to(0.0),
       number_key("phase", "deg", "the elevation's phase at x = y = 0, t = 0").defaults_to(0.0)});
}

}  // namespace

std::shared_ptr<const KeyTable> waves_keys() {
  static const std::shared_ptr<const KeyTable> table = make_table(
      "", "The water's wave motion: a sum of regular deep-water waves (docs/model.md M44)",
      {array_key("components", object_key("", wave_component_keys(), ""),
                 "The regular waves, superposed (one for a swell; several for a sea)")
           .required(),
       non_negative_key(
           "ramp_time", "s",
           "The sea starts smoothly over this time from calm water at t = 0, where the steady start "
           "is (0: at once)")
           .defaults_from("the longest period")});
  return table;
}

Waves read_waves(Params& env, double gravity) {
  Params p = env.sub("waves");
  Diagnostics& diag = p.diagnostics();
  const std::size_t before = diag.problems().size();
  Waves out;
  out.gravity = gravity;
  const Json* raw = p.raw("components");
  const std::string where = p.pointer("components");
  if (!raw || !raw->is_array() || raw->empty()) {
    diag.add(where, "expected a non-empty array of wave components ({\"amplitude\": m, \"period\": s, ...})");
  } else {
    for (std::size_t i = 0; i < raw->size(); ++i) {
      const std::string at = where + "/" + std::to_string(i);
      if (!(*raw)[i].is_object()) {
        diag.add(at, "expected a wave component object ({\"amplitude\": m, \"period\": s, ...})");
        continue;
      }
      Params c((*raw)[i], at, diag, p.declared()->find("components")->item->table.get());
      WaveComponent w;
      w.amplitude = c.get<double>("amplitude");
      w.period = c.get<double>("period");
      w.direction = c.get<double>("direction") * kDegree;
      w.phase = c.get<double>("phase") * kDegree;
      c.finish();
      out.components.push_back(w);
    }
  }
  double longest = 0.0;
  for (const WaveComponent& w : out.components) longest = std::max(longest, w.period);
  out.ramp_time = p.get<double>("ramp_time", longest);
  p.finish();
  if (diag.problems().size() != before) return {};
  return out;
}

}  // namespace cablenet
