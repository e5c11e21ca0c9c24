#pragma once
// Least-squares harmonic fit of a sampled signal (docs/outputs.md,
// `heave_amplitude_wave_frequency [m]`):
//
//     v(t) ~ a0 + a1 t + A cos(omega t) + B sin(omega t),    amplitude = sqrt(A^2 + B^2),
//
// the amplitude of the part of a body's motion at the wave encounter frequency, with a
// linear trend removed. Unlike a half peak-to-peak it leaves out the slow motion (the 150 s
// sway of the paper's path) and the harmonics, and it is not biased by where the samples fall
// on the peaks.
#include <optional>
#include <vector>

namespace cablenet {

class Model;

/// The fitted coefficients; t in [s] from the signal's own time origin (t = 0 of the run).
struct HarmonicFit {
  double offset = 0.0;           ///< a0 [unit of v]
  double slope = 0.0;            ///< a1 [unit of v / s]
  double cos_coefficient = 0.0;  ///< A [unit of v]
  double sin_coefficient = 0.0;  ///< B [unit of v]
  /// sqrt(A^2 + B^2) [unit of v].
  double amplitude() const;
  /// phase [rad] with A cos(omega t) + B sin(omega t) = amplitude cos(omega t + phase).
  double phase() const;
};

/// Fits a0 + a1 t + A cos(omega t) + B sin(omega t) to (t[i], v[i]) by least squares
/// (column-pivoted QR, time centred and scaled for conditioning). omega [rad/s] > 0.
/// Nothing when t and v differ in length, hold fewer than 5 samples or a non-finite value,
/// span less than one period 2 pi/omega, or the four columns are not independent on these
/// samples (e.g. every sample falls on a zero of the sine: omega dt = pi).
std::optional<HarmonicFit> fit_harmonic(const std::vector<double>& t, const std::vector<double>& v,
                                        double omega);

/// The frequency the summary's wave-frequency fits use [rad/s]: the excitation frequency of
/// the model's prescribed nodes (MotionLaw::excitation_frequency, the encounter frequency of
/// a wave path). Nothing when no prescribed node has one, or when they have different ones
/// (no single wave frequency to fit at).
std::optional<double> wave_excitation_frequency(const Model& model);

}  // namespace cablenet
