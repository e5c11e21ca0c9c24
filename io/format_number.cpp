#include "io/format_number.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace cablenet {

namespace {

/// 10^0 .. 10^22: every one exactly representable as a double.
constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                               1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// How far (absolute, in units of the 10th digit) the scaled value must be from a
/// half-integer for its rounding to be the rounding of the exact product. The scaled value is
/// below 1e10 and carries at most two roundings (relative 2 * 2^-53 + 2^-106), so its absolute
/// error is below 2.3e-6; 1e-5 leaves a factor four.
constexpr double kTieMargin = 1e-5;

/// The digit buffer: 10 digits and room for lay_out's 16-byte copies from d + e + 1 (e <= 9).
constexpr int kDigitBuffer = 32;
static_assert(std::endian::native == std::endian::little,
              "the trailing-zero count reads a little-endian word");

char* fallback(char* out, double v) {
  return std::to_chars(out, out + kFormatG10MaxChars, v, std::chars_format::general, 10).ptr;
}

/// a * 10^k for |k| <= 44 with at most two roundings; false when k is outside that range.
bool scale_pow10(double a, int k, double& s) {
  if (k >= 0) {
    if (k <= 22) {
      s = a * kPow10[k];
    } else if (k <= 44) {
      s = (a * kPow10[22]) * kPow10[k - 22];
    } else {
      return false;
    }
  } else {
    if (k >= -22) {
      s = a / kPow10[-k];
    } else if (k >= -44) {
      s = (a / kPow10[22]) / kPow10[-k - 22];
    } else {
      return false;
    }
  }
  return true;
}

/// "00" .. "99".
constexpr char kDigitPairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// The 5 decimal digits of g < 100000 (leading zeros kept), by 32.32 fixed point: t = g 2^32 /
/// 10^4 rounded up gives the first digit in its high word, and each multiplication of the low
/// word by 100 the next pair (the jeaiii method; exact for every g < 10^5, as the unit test's
/// exhaustive check of this path shows).
void write_5_digits(char* d, std::uint32_t g) {
  std::uint64_t t = static_cast<std::uint64_t>(g) * 429497u;
  d[0] = static_cast<char>('0' + (t >> 32));
  t = (t & 0xffffffffu) * 100u;
  std::memcpy(d + 1, kDigitPairs + 2 * (t >> 32), 2);
  t = (t & 0xffffffffu) * 100u;
  std::memcpy(d + 3, kDigitPairs + 2 * (t >> 32), 2);
}

/// Appends the decimal exponent of %e form: 'e', sign, at least two digits.
char* put_exponent(char* p, int e) {
  *p++ = 'e';
  *p++ = e < 0 ? '-' : '+';
  unsigned u = static_cast<unsigned>(e < 0 ? -e : e);
  if (u >= 100) {
    *p++ = static_cast<char>('0' + u / 100);
    u %= 100;
  }
  std::memcpy(p, kDigitPairs + 2 * u, 2);
  return p + 2;
}

/// Lays out the 10 significant digits d[0..10) (d[0] != '0', of which the first nd are kept:
/// the rest are trailing zeros; d has kDigitBuffer bytes) with decimal exponent e by %g's rules
/// for precision 10: fixed notation when -4 <= e < 10, otherwise d.ddde+XX. Copies 16 bytes at a
/// time and then returns the true end, so it writes scratch bytes up to out + kFormatG10Buffer.
char* lay_out(char* p, const char* d, int nd, int e) {
  if (e < -4 || e >= 10) {
    p[0] = d[0];
    p[1] = '.';
    std::memcpy(p + 2, d + 1, 16);
    return put_exponent(nd > 1 ? p + nd + 1 : p + 1, e);
  }
  if (e < 0) {  // "0.", -e-1 zeros, the digits
    std::memcpy(p, "0.000000", 8);
    char* q = p + 1 - e;
    std::memcpy(q, d, 16);
    return q + nd;
  }
  // e + 1 integer digits (zeros kept), then the remaining significant ones after a point.
  std::memcpy(p, d, 16);
  if (nd <= e + 1) return p + e + 1;
  p[e + 1] = '.';
  std::memcpy(p + e + 2, d + e + 1, 16);
  return p + nd + 1;
}

}  // namespace

char* format_g10(char* out, double v) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0) {
    if (v == 0.0) {  // %g of +-0: "0" / "-0"
      char* p = out;
      if (bits >> 63) *p++ = '-';
      *p++ = '0';
      return p;
    }
    return fallback(out, v);  // subnormal
  }
  if (biased == 0x7ff) return fallback(out, v);  // Inf, NaN

  const double a = std::fabs(v);
  // floor(log10 a) is floor(e2 log10 2) or one more, for a in [2^e2, 2^(e2+1));
  // floor(e2 log10 2) = (e2 * 315653) >> 20 exactly for |e2| < 2^11 (315653 / 2^20 ~ log10 2).
  int e = ((biased - 1023) * 315653) >> 20;
  double s;
  if (!scale_pow10(a, 9 - e, s)) return fallback(out, v);
  if (s >= 1e10) {
    ++e;
    if (!scale_pow10(a, 9 - e, s)) return fallback(out, v);
  }
  // Now s ~ a 10^(9-e) in [1e9, 1e10) up to its rounding error; the digits are s rounded to an
  // integer, which is the exact product's rounding unless s is near a half-integer.
  if (s < 1e9 || s >= 1e10) return fallback(out, v);  // not expected; stay exact regardless
  auto n = static_cast<std::uint64_t>(s);             // floor: s > 0
  const double frac = s - static_cast<double>(n);     // exact: s < 2^34
  if (std::fabs(frac - 0.5) < kTieMargin) return fallback(out, v);
  if (frac > 0.5) ++n;
  if (n == 10000000000ull) {  // rounded up to the next power of ten
    n = 1000000000ull;
    ++e;
  }

  char d[kDigitBuffer] = {};
  write_5_digits(d, static_cast<std::uint32_t>(n / 100000));
  write_5_digits(d + 5, static_cast<std::uint32_t>(n % 100000));
  // Significant digits: 10 minus the trailing '0's (d[0] is not '0'). The 8 bytes d[2..10) as a
  // little-endian word: its zero high bytes after xor with "00000000" are trailing zeros.
  std::uint64_t tail;
  std::memcpy(&tail, d + 2, 8);
  tail ^= 0x3030303030303030ull;
  const int nd = tail != 0 ? 10 - (std::countl_zero(tail) >> 3) : (d[1] != '0' ? 2 : 1);

  char* p = out;
  if (bits >> 63) *p++ = '-';
  return lay_out(p, d, nd, e);
}

}  // namespace cablenet
