#pragma once
// An irregular sea from a JONSWAP spectrum (docs/model.md M46): the spectrum is cut into
// components of equal frequency width, each at a frequency drawn within its band (so that the
// sea does not repeat after 2 pi / d omega) with a random phase, its amplitude from the band's
// share of the variance, scaled so that the components' variance is Hs^2 / 16 exactly.
#include <vector>

#include "core/waves.hpp"

namespace cablenet {

struct WaveSpectrum {
  double significant_height = 0.0;     ///< Hs [m]
  double peak_period = 0.0;            ///< Tp [s]
  double gamma = 3.3;                  ///< peak enhancement (1: Pierson-Moskowitz)
  double direction = 0.0;              ///< beta, where the long-crested sea travels towards [rad]
  int components = 100;                ///< bands over [lowest, highest] omega_p
  unsigned seed = 1;                   ///< of the frequencies within the bands and the phases
  double lowest = 0.5, highest = 3.0;  ///< the band's ends, in units of omega_p = 2 pi / Tp
};

/// The JONSWAP spectral shape g^2 omega^-5 exp(-5/4 (omega_p/omega)^4) gamma^r,
/// r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)), sigma 0.07 below omega_p and 0.09 above;
/// not normalised (discretise() scales the components to Hs) [m^2 s, up to a constant].
double jonswap_shape(double omega, double omega_p, double gamma, double g);

/// The spectrum's components (M46). Deterministic: the same spectrum and seed give the same
/// components on every machine (the seed drives std::mt19937, whose sequence the standard fixes).
std::vector<WaveComponent> discretise(const WaveSpectrum& spectrum, double g);

}  // namespace cablenet
