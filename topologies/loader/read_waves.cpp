#include "topologies/loader/read_waves.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/wave_spectrum.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

/// A number as a reader wants it in a message: four significant digits.
std::string format_short(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::shared_ptr<const KeyTable> wave_component_keys() {
  return make_table(
      "wave_component",
      "One regular deep-water (Airy) wave: surface elevation "
      "a cos(k (x cos beta + y sin beta) - 2 pi t / T + phase), k = (2 pi / T)^2 / g (docs/model.md M44); "
      "no steeper than breaking, k a <= pi / 7",
      {non_negative_key("amplitude", "m", "a, the surface elevation's amplitude (half the wave height)")
           .required(),
       positive_key("period", "s", "T, the period at a fixed point (not the encounter period)").required(),
       number_key("direction", "deg",
                  "beta, the direction the waves travel towards: 0 = +x, 90 = +y (as the schedule's heading)")
           .defaults_to(0.0),
       number_key("phase", "deg", "the elevation's phase at x = y = 0, t = 0").defaults_to(0.0)});
}

std::shared_ptr<const KeyTable> spectrum_keys() {
  const WaveSpectrum d;
  return make_table(
      "wave_spectrum",
      "A long-crested irregular sea from a JONSWAP spectrum, cut into components of equal frequency width, "
      "each at a random frequency within its band and a random phase, scaled to Hs (docs/model.md M46)",
      {choice_key("type", {"jonswap"}, "The spectrum's shape").required(),
       positive_key("significant_height", "m", "Hs = 4 sqrt(m0)").required(),
       positive_key("peak_period", "s", "Tp, the period of the spectrum's peak").required(),
       positive_key("gamma", "-", "peak enhancement factor (1: Pierson-Moskowitz)").defaults_to(d.gamma),
       number_key("direction", "deg", "the direction the sea travels towards: 0 = +x, 90 = +y")
           .defaults_to(0.0),
       integer_key("components", 1, 2000, "the number of frequency bands").defaults_to(d.components),
       integer_key("seed", 0, 4294967295L, "of the frequencies within the bands and of the phases")
           .defaults_to(static_cast<long>(d.seed)),
       positive_key("lowest_frequency", "omega_p", "the lowest band's start, in units of 2 pi / Tp")
           .defaults_to(d.lowest),
       positive_key("highest_frequency", "omega_p", "the highest band's end, in units of 2 pi / Tp")
           .defaults_to(d.highest)});
}

WaveSpectrum read_spectrum(Params& waves) {
  Params p = waves.sub("spectrum");
  WaveSpectrum s;
  p.get<std::string>("type");
  s.significant_height = p.get<double>("significant_height");
  s.peak_period = p.get<double>("peak_period");
  s.gamma = p.get<double>("gamma");
  s.direction = p.get<double>("direction") * kDegree;
  s.components = static_cast<int>(p.get<long>("components"));
  s.seed = static_cast<unsigned>(p.get<long>("seed"));
  s.lowest = p.get<double>("lowest_frequency");
  s.highest = p.get<double>("highest_frequency");
  if (!(s.highest > s.lowest))
    p.diagnostics().add(p.pointer("highest_frequency"),
                        "must be above lowest_frequency (" + std::to_string(s.lowest) + ")");
  p.finish();
  return s;
}

}  // namespace

std::shared_ptr<const KeyTable> waves_keys() {
  static const std::shared_ptr<const KeyTable> table = make_table(
      "",
      "The water's wave motion: a sum of regular deep-water waves (docs/model.md M44), listed, from a "
      "spectrum, or both (a swell on a wind sea)",
      {array_key("components", object_key("", wave_component_keys(), ""),
                 "The regular waves, superposed (one for a swell)"),
       object_key("spectrum", spectrum_keys(), "An irregular sea (M46), added to the components"),
       non_negative_key(
           "ramp_time", "s",
           "The sea starts smoothly over this time from calm water at t = 0, where the steady start "
           "is (0: at once)")
           .defaults_from("the longest period")},
      {{"anyOf", {{{"required", {"components"}}}, {{"required", {"spectrum"}}}}}});
  return table;
}

Waves read_waves(Params& env, double gravity) {
  Params p = env.sub("waves");
  Diagnostics& diag = p.diagnostics();
  const std::size_t before = diag.problems().size();
  Waves out;
  out.gravity = gravity;
  if (!p.has("components") && !p.has("spectrum"))
    diag.add(p.pointer(), "expected \"components\" (regular waves), \"spectrum\" (an irregular sea) or both");
  const Json* raw = p.raw("components");
  const std::string where = p.pointer("components");
  if (raw && (!raw->is_array() || raw->empty())) {
    diag.add(where, "expected a non-empty array of wave components ({\"amplitude\": m, \"period\": s, ...})");
  } else if (raw) {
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
      // A wave of height H = 2a breaks beyond H / L = 1/7 (Michell's limit, k a = pi / 7):
      // linear kinematics of a steeper one describe no sea.
      const double k = std::pow(2.0 * kPi / w.period, 2) / gravity;
      if (w.period > 0.0 && k * w.amplitude > kPi / 7.0)
        diag.add(c.pointer("amplitude"),
                 "a wave of period " + format_short(w.period) + " s is " + format_short(2.0 * kPi / k) +
                     " m long and breaks above an amplitude of " + format_short(kPi / 7.0 / k) +
                     " m (height / length 1/7); got " + format_short(w.amplitude) + " m");
      c.finish();
      out.components.push_back(w);
    }
  }
  if (p.has("spectrum")) {
    const std::size_t at = diag.problems().size();
    const WaveSpectrum spectrum = read_spectrum(p);
    if (diag.problems().size() == at)
      for (const WaveComponent& c : discretise(spectrum, gravity)) out.components.push_back(c);
  }
  double longest = 0.0;
  for (const WaveComponent& w : out.components) longest = std::max(longest, w.period);
  out.ramp_time = p.get<double>("ramp_time", longest);
  p.finish();
  if (diag.problems().size() != before) return {};
  return out;
}

}  // namespace cablenet
