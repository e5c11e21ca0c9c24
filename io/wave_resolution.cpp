#include "io/wave_resolution.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace cablenet {

Json wave_resolution_warning(const Waves& waves, double dt) {
  int poor = 0, all = 0;
  double shortest = std::numeric_limits<double>::infinity(), poor_variance = 0.0, variance = 0.0;
  for (const WaveComponent& c : waves.components) {
    if (c.amplitude == 0.0) continue;
    ++all;
    variance += 0.5 * c.amplitude * c.amplitude;
    shortest = std::min(shortest, c.period);
    if (c.period < kStepsPerWavePeriod * dt) {
      ++poor;
      poor_variance += 0.5 * c.amplitude * c.amplitude;
    }
  }
  if (poor == 0) return nullptr;
  return {
      {"waves", "fewer than " + std::to_string(static_cast<int>(kStepsPerWavePeriod)) + " steps a period"},
      {"pointer", "/environment/waves"},
      {"components_under_bound", poor},
      {"components", all},
      {"shortest_period [s]", shortest},
      {"variance_share", poor_variance / variance},
      {"dt [s]", dt},
      {"bound [steps a period]", kStepsPerWavePeriod}};
}

std::string describe_wave_resolution(const Json& w) {
  std::ostringstream m;
  m.precision(3);
  m << "/environment/waves: " << w["components_under_bound"].get<int>() << " of the "
    << w["components"].get<int>() << " wave components have fewer than " << kStepsPerWavePeriod
    << " steps a period at dt = " << w["dt [s]"].get<double>() << " s (the shortest period "
    << w["shortest_period [s]"].get<double>() << " s; " << 100.0 * w["variance_share"].get<double>()
    << "% of the sea's variance): the time scheme damps and delays them (docs/model.md section 8); a "
       "dt of "
    << w["shortest_period [s]"].get<double>() / kStepsPerWavePeriod << " s resolves them all";
  return m.str();
}

}  // namespace cablenet
