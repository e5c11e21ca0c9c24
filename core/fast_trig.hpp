#pragma once
// sin and cos of one angle in one call, for the hot paths (the cable frame of every mesh node
// at every residual evaluation, model.md M11, and the vehicle rotation [E], model.md M12).
//
// Method (the fdlibm / musl one, re-implemented here from the published constants):
//  - argument reduction x = k pi/2 + (y0 + y1) with k the nearest integer to x 2/pi, by
//    Cody-Waite subtraction of pi/2 split into three parts of 33 bits each plus a tail
//    (fdlibm e_rem_pio2.c, "medium size" case; musl src/math/__rem_pio2.c). The first part
//    has 33 significant bits, so k * pio2_1 is exact for |k| < 2^20; a second and third part
//    are used only when the first subtraction cancelled many bits (x close to a multiple of
//    pi/2). The reduced argument is then good to far more than 53 bits;
//  - the kernel polynomials __sin(y0, y1) and __cos(y0, y1) on [-pi/4, pi/4] (fdlibm
//    k_sin.c / k_cos.c, in the form of musl src/math/__sin.c and __cos.c; Remez minimax
//    coefficients by Sun Microsystems, errors below 2^-58 relative to the function);
//  - the quadrant k mod 4 picks +-sin or +-cos of the reduced argument.
// The result is faithfully rounded (error below 1 ulp); glibc's sin/cos are correctly rounded
// in practice, so the two differ by at most 1 ulp (tests/unit/fast_trig_test.cpp).
// Outside |x| <= kFastTrigMax (where the three-part reduction is exact to well under an ulp,
// and far outside any angle of this model) and for Inf/NaN it calls std::sin and std::cos.
#include <bit>
#include <cmath>
#include <cstdint>

namespace cablenet {

/// Largest |x| (rad) handled by the inline reduction; beyond it std::sin/std::cos are used.
inline constexpr double kFastTrigMax = 1.0e5;

namespace trig_detail {

// pi/2 in Cody-Waite parts (fdlibm e_rem_pio2.c): pio2_1 = first 33 bits of pi/2,
// pio2_1t = pi/2 - pio2_1; pio2_2 = next 33 bits, pio2_2t = pi/2 - pio2_1 - pio2_2; and so on.
inline constexpr double kInvPio2 = 6.36619772367581382433e-01;  // 0x3FE45F30 6DC9C883
inline constexpr double kPio2_1 = 1.57079632673412561417e+00;   // 0x3FF921FB 54400000
inline constexpr double kPio2_1t = 6.07710050650619224932e-11;  // 0x3DD0B461 1A626331
inline constexpr double kPio2_2 = 6.07710050630396597660e-11;   // 0x3DD0B461 1A600000
inline constexpr double kPio2_2t = 2.02226624879595063154e-21;  // 0x3BA3198A 2E037073
inline constexpr double kPio2_3 = 2.02226624871116645580e-21;   // 0x3BA3198A 2E000000
inline constexpr double kPio2_3t = 8.47842766036889956997e-32;  // 0x397B839A 252049C1
inline constexpr double kPio4 = 7.85398163397448278999e-01;     // 0x3FE921FB 54442D18
// 1.5 * 2^52: adding and subtracting it rounds a double of magnitude < 2^51 to an integer.
inline constexpr double kToInt = 6755399441055744.0;

// sin kernel coefficients (fdlibm k_sin.c): sin(x) ~ x + S1 x^3 + ... + S6 x^13 on [-pi/4, pi/4].
inline constexpr double kS1 = -1.66666666666666324348e-01;  // 0xBFC55555 55555549
inline constexpr double kS2 = 8.33333333332248946124e-03;   // 0x3F811111 1110F8A6
inline constexpr double kS3 = -1.98412698298579493134e-04;  // 0xBF2A01A0 19C161D5
inline constexpr double kS4 = 2.75573137070700676789e-06;   // 0x3EC71DE3 57B1FE7D
inline constexpr double kS5 = -2.50507602534068634195e-08;  // 0xBE5AE5E6 8A2B9CEB
inline constexpr double kS6 = 1.58969099521155010221e-10;   // 0x3DE5D93A 5ACFD57C

// cos kernel coefficients (fdlibm k_cos.c): cos(x) ~ 1 - x^2/2 + C1 x^4 + ... + C6 x^14.
inline constexpr double kC1 = 4.16666666666666019037e-02;   // 0x3FA55555 5555554C
inline constexpr double kC2 = -1.38888888888741095749e-03;  // 0xBF56C16C 16C15177
inline constexpr double kC3 = 2.48015872894767294178e-05;   // 0x3EFA01A0 19CB1590
inline constexpr double kC4 = -2.75573143513906633035e-07;  // 0xBE927E4F 809C52AD
inline constexpr double kC5 = 2.08757232129817482790e-09;   // 0x3E21EE9E BDB4B1C4
inline constexpr double kC6 = -1.13596475577881948265e-11;  // 0xBDA8FAE9 BE8838D4

/// sin(x + y) for |x + y| <= ~pi/4, y a tiny correction (|y| < ulp(x)/2) (musl __sin.c, iy = 1).
inline double kernel_sin(double x, double y) {
  const double z = x * x;
  const double w = z * z;
  const double r = kS2 + z * (kS3 + z * kS4) + z * w * (kS5 + z * kS6);
  const double v = z * x;
  return x - ((z * (0.5 * y - v * r) - y) - v * kS1);
}

/// cos(x + y) for |x + y| <= ~pi/4 (musl __cos.c: 1 - z/2 split so that its rounding error is
/// carried into the small terms).
inline double kernel_cos(double x, double y) {
  const double z = x * x;
  const double w = z * z;
  const double r = z * (kC1 + z * (kC2 + z * kC3)) + w * w * (kC4 + z * (kC5 + z * kC6));
  const double hz = 0.5 * z;
  const double one_minus_hz = 1.0 - hz;
  return one_minus_hz + (((1.0 - one_minus_hz) - hz) + (z * r - x * y));
}

/// Biased binary exponent of a double.
inline int biased_exponent(double x) {
  return static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
}

}  // namespace trig_detail

/// s = sin(x), c = cos(x) (x in rad), each within 1 ulp of the correctly rounded value.
/// No allocation, no errno; Inf/NaN give NaN as std::sin does.
inline void sincos_fast(double x, double& s, double& c) {
  using namespace trig_detail;
  const double ax = std::fabs(x);
  if (!(ax <= kFastTrigMax)) {  // also NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double y0 = x, y1 = 0.0;
  int quadrant = 0;
  if (ax > kPio4) {
    // x = fn pi/2 + (y0 + y1), fdlibm e_rem_pio2.c medium case.
    const double fn = (x * kInvPio2 + kToInt) - kToInt;
    quadrant = static_cast<int>(static_cast<long long>(fn) & 3);
    double r = x - fn * kPio2_1;  // exact: fn has < 18 bits, kPio2_1 33
    double w = fn * kPio2_1t;
    y0 = r - w;
    const int ex = biased_exponent(x);
    if (ex - biased_exponent(y0) > 16) {  // cancellation: second part, good to 118 bits
      double t = r;
      w = fn * kPio2_2;
      r = t - w;
      w = fn * kPio2_2t - ((t - r) - w);
      y0 = r - w;
      if (ex - biased_exponent(y0) > 49) {  // third part, good to 151 bits
        t = r;
        w = fn * kPio2_3;
        r = t - w;
        w = fn * kPio2_3t - ((t - r) - w);
        y0 = r - w;
      }
    }
    y1 = (r - y0) - w;
  }
  const double ks = kernel_sin(y0, y1);
  const double kc = kernel_cos(y0, y1);
  switch (quadrant) {
    case 0:
      s = ks;
      c = kc;
      break;
    case 1:
      s = kc;
      c = -ks;
      break;
    case 2:
      s = -ks;
      c = -kc;
      break;
    default:
      s = -kc;
      c = ks;
      break;
  }
}

/// Overload for generic scalar code: `sincos(a, s, c)` picks this for double and the Dual
/// overload of core/dual.hpp for dual numbers.
inline void sincos(const double& x, double& s, double& c) { sincos_fast(x, s, c); }

}  // namespace cablenet
