// format_g10 (io/format_number.hpp) must give exactly the text of std::to_chars(general, 10)
// (= printf "%.10g") for every double: random bit patterns, decimals, integers, values around
// powers of ten and around rounding ties, subnormals and the extremes.
#include "io/format_number.hpp"

#include <bit>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <string_view>

namespace {

using cablenet::format_g10;

std::string_view reference(char* buf, double v) {
  const auto end = std::to_chars(buf, buf + 64, v, std::chars_format::general, 10).ptr;
  return {buf, static_cast<std::size_t>(end - buf)};
}

/// Counts mismatches against std::to_chars, keeping the first for the message.
struct Compare {
  long count = 0, mismatches = 0;
  double first_bad = 0.0;
  std::string got, want;
  void operator()(double v) {
    char a[64], b[64];
    // Guard bytes: format_g10 must stay within kFormatG10Buffer.
    for (char& c : a) c = '#';
    const char* end = format_g10(a, v);
    const std::string_view mine(a, static_cast<std::size_t>(end - a));
    const std::string_view ref = reference(b, v);
    ++count;
    if (mine != ref || mine.size() > cablenet::kFormatG10MaxChars || a[cablenet::kFormatG10Buffer] != '#') {
      if (mismatches++ == 0) {
        first_bad = v;
        got = mine;
        want = ref;
      }
    }
  }
  void check() const {
    INFO("first mismatch at " << std::hexfloat << first_bad << std::defaultfloat << ": got '" << got
                              << "', want '" << want << "'");
    CHECK(mismatches == 0);
  }
};

}  // namespace

TEST_CASE("format_g10 matches %.10g on hand-picked values", "[unit]") {
  char buf[64];
  const auto f = [&](double v) { return std::string(buf, format_g10(buf, v)); };
  CHECK(f(0.0) == "0");
  CHECK(f(-0.0) == "-0");
  CHECK(f(1.0) == "1");
  CHECK(f(-2.5) == "-2.5");
  CHECK(f(0.3) == "0.3");
  CHECK(f(600.0) == "600");
  CHECK(f(1e-5) == "1e-05");
  CHECK(f(1e-4) == "0.0001");
  CHECK(f(0.00012345678912) == "0.0001234567891");
  CHECK(f(1234567891234.0) == "1.234567891e+12");
  CHECK(f(9999999999.0) == "9999999999");
  CHECK(f(99999999995.0) == "1e+11");      // rounds up into the next decade (tie, to even = up)
  CHECK(f(9999999999.6) == "1e+10");       // rounds up into the next decade
  CHECK(f(1234567890.5) == "1234567890");  // exact tie: to even
  CHECK(f(1234567891.5) == "1234567892");
  CHECK(f(1e100) == "1e+100");
  CHECK(f(-1.5e-300) == "-1.5e-300");
  // The reference itself is printf's %.10g.
  char p[64];
  for (double v : {0.1, 123.456, 1e-7, 6.02214076e23, -0.0, 5e-324}) {
    std::snprintf(p, sizeof p, "%.10g", v);
    CHECK(f(v) == p);
  }
}

TEST_CASE("format_g10 matches to_chars(general, 10) on millions of doubles", "[unit]") {
  std::mt19937_64 rng(424242);
  Compare cmp;
  SECTION("random bit patterns, all exponents and over the fast range") {
    for (int i = 0; i < 1000000; ++i) cmp(std::bit_cast<double>(rng()));
    std::uniform_real_distribution<double> expo(-36.0, 55.0);
    std::uniform_real_distribution<double> unit(1.0, 10.0);
    for (int i = 0; i < 1000000; ++i) {
      const double v = unit(rng) * std::pow(10.0, std::floor(expo(rng)));
      cmp(i % 2 ? v : -v);
    }
  }
  SECTION("decimals k*0.001, k*1e-j, integers") {
    std::uniform_int_distribution<long long> k(-100000000000LL, 100000000000LL);
    for (int i = 0; i < 500000; ++i) cmp(static_cast<double>(k(rng)) * 0.001);
    for (int j = 0; j <= 20; ++j)
      for (int i = 0; i < 20000; ++i) cmp(static_cast<double>(k(rng) % 100000) / std::pow(10.0, j));
    for (long long i = -100000; i <= 100000; ++i) cmp(static_cast<double>(i));
    // Every 5-digit group in both halves of the 10 digits (the fixed-point digit generator).
    for (long long g = 0; g < 100000; ++g) {
      cmp(static_cast<double>(1000000000LL + g));
      if (g >= 10000) cmp(static_cast<double>(g * 100000 + 54321));
    }
    for (int i = 0; i < 200000; ++i) cmp(static_cast<double>(k(rng) * 1000));
    // Times of the shipped runs: n * dt.
    for (int n = 0; n < 20000; ++n) cmp(n * 0.3);
  }
  SECTION("around every power of ten and around 10-digit rounding ties") {
    for (int j = -330; j <= 310; ++j) {
      double p = std::pow(10.0, j);
      if (!std::isfinite(p)) continue;
      for (int s = 0; s < 40; ++s) {
        cmp(p);
        cmp(-p);
        p = std::nextafter(p, s < 20 ? 0.0 : 1e308);
      }
      // 10-digit boundaries: 9.9999999995 10^j and neighbours.
      double q = 9.9999999995 * std::pow(10.0, j);
      for (int s = 0; s < 8; ++s) {
        cmp(q);
        q = std::nextafter(q, 1e308);
      }
    }
    // Half-integers at the 10th digit, exactly representable: (2m+1)/2 for 10-digit m, and
    // the same scaled by powers of two (exact), plus decimal-looking near-ties d.ddddddddd5 10^j.
    std::uniform_int_distribution<long long> m(1000000000LL, 9999999999LL);
    for (int i = 0; i < 200000; ++i) {
      const double tie = static_cast<double>(m(rng)) + 0.5;
      cmp(tie);
      cmp(std::ldexp(tie, static_cast<int>(i % 200) - 100));
      cmp(std::nextafter(tie, 0.0));
      cmp(std::nextafter(tie, 1e300));
      const double near =
          (static_cast<double>(m(rng)) * 10 + 5) * std::pow(10.0, static_cast<int>(i % 60) - 40);
      cmp(near);
    }
    // 0.5 10^-k and 5 10^k patterns.
    for (int j = -30; j <= 30; ++j) {
      cmp(0.5 * std::pow(10.0, j));
      cmp(5.0 * std::pow(10.0, j));
      cmp(0.05 * std::pow(10.0, j));
    }
  }
  SECTION("subnormals, extremes, epsilons") {
    const double special[] = {
        std::numeric_limits<double>::denorm_min(),    std::numeric_limits<double>::min(),
        std::numeric_limits<double>::max(),           std::numeric_limits<double>::lowest(),
        std::numeric_limits<double>::epsilon(),       1.0 - std::numeric_limits<double>::epsilon(),
        1.0 + std::numeric_limits<double>::epsilon(), std::nextafter(1.0, 0.0),
        std::numeric_limits<double>::infinity(),      -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN()};
    for (double v : special) {
      cmp(v);
      cmp(-v);
    }
    for (int i = 0; i < 200000; ++i) cmp(std::bit_cast<double>(rng() & 0x000fffffffffffffULL));  // subnormals
  }
  cmp.check();
  CHECK(cmp.count > 100000);
}
