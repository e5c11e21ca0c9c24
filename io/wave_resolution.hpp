#pragma once
// The waves the time step resolves poorly (docs/reliability.md, "Waves shorter than the time
// step resolves"): a component with fewer than kStepsPerWavePeriod steps a period is damped and
// delayed by the box scheme (docs/model.md section 8: its frequency error (omega dt)^2 / 12 is
// 4% at 10 steps a period and 13% at 5). The run goes on; the log and summary.json say which
// share of the sea that is.
#include <string>

#include "core/params.hpp"
#include "core/waves.hpp"

namespace cablenet {

inline constexpr double kStepsPerWavePeriod = 8.0;

/// Null when every component has at least kStepsPerWavePeriod steps of dt a period; else the
/// summary's warning: pointer, the count of such components of all, the shortest period, their
/// share of the sea's variance, dt and the bound.
Json wave_resolution_warning(const Waves& waves, double dt);
/// That warning as one line of the log.
std::string describe_wave_resolution(const Json& warning);

}  // namespace cablenet
