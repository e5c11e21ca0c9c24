#pragma once
// Fast "%.10g" formatting of doubles for the results writer (io/results.cpp writes every
// history number through it, about 117 000 numbers for the paper's wave case).
#include <cstddef>

namespace cablenet {

/// Longest text format_g10 returns ("-1.234567891e-308" is 17; to_chars of NaN with a payload
/// is shorter still).
inline constexpr std::size_t kFormatG10MaxChars = 24;
/// Bytes the output buffer must have: format_g10 copies digits 16 at a time and may write
/// scratch bytes beyond the returned end, up to out + kFormatG10Buffer.
inline constexpr std::size_t kFormatG10Buffer = 32;

/// Writes v as printf("%.10g", v) (= std::to_chars(general, 10)) would, byte for byte, to
/// out (kFormatG10Buffer bytes) and returns one past the last character (no terminating NUL).
/// The common case (1e-35 <= |v| < 1e54, not within ~1e-15 relative of a rounding tie) is
/// done with one or two exactly rounded multiplications by exact powers of ten; everything
/// else (ties, subnormals, huge values, Inf, NaN) goes to std::to_chars, so the text is
/// always the correctly rounded %.10g. No allocation.
char* format_g10(char* out, double v);

}  // namespace cablenet
