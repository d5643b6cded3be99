#pragma once
// printf's "%.10g" of a double, written into a buffer: the number format of the time series CSV
// (10 significant digits, trailing zeros dropped, fixed notation for exponents -4 to 9).
//
// std::to_chars at a precision is exact but slow (49 ns a number on the AVX-512 machine of
// results/scaling), and the 430,000 numbers of the paper run's time series were a quarter of what
// `ismc simulate` spent outside its run. For values from 1e-5 to 1e15 a scaling by an exact power
// of ten and one rounding give the ten digits in 23 ns (benchmarks/bench_outputs.cpp).
// The scaled value (below 2^34) carries at most half an ulp of error, below 1e-6 in units of the
// last digit, so the rounding is certain unless the fraction is within 1e-4 of one half; there,
// and outside the fast range, std::to_chars writes the number.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace ismc {

namespace g10_detail {

// 10^k for k = 0..15, every one exact in a double.
inline constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// a * 10^k for k in -15..15 with a single rounding (the power is exact).
inline double scaled(double a, int k) { return k >= 0 ? a * kPow10[k] : a / kPow10[-k]; }

// The five decimal digits of x < 100000 at out.
inline void put5(char* out, std::uint32_t x) {
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  out[0] = static_cast<char>('0' + x / 10000);
  const std::uint32_t r = x % 10000;
  std::memcpy(out + 1, kPairs + 2 * (r / 100), 2);
  std::memcpy(out + 3, kPairs + 2 * (r % 100), 2);
}

inline char* exact(char* out, char* end, double v) {
  return std::to_chars(out, end, v, std::chars_format::general, 10).ptr;
}

}  // namespace g10_detail

// Writes "%.10g" of v at out and returns the end. out must have room for 32 characters: the
// number is at most 32 long, and the bytes between its end and out + 32 may be overwritten.
inline char* write_g10(char* out, double v) {
  using namespace g10_detail;
  char* const end = out + 32;
  const double a = std::fabs(v);
  if (a == 0.0) {  // "0" and "-0", as printf writes them
    if (std::signbit(v)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  if (!(a >= 1e-5 && a < 1e15)) return exact(out, end, v);  // also NaN and infinities
  // the decimal exponent X (10^X <= a < 10^(X+1)), estimated, then made exact on the scaled value
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof a);
  const int e2 = static_cast<int>(bits >> 52) - 1023;  // 2^e2 <= a < 2^(e2+1): a is normal here
  // floor(e2 log10 2) (exact for |e2| < 1650): X itself or one less, so y >= 1e9 (rounding is
  // monotonic) and at most one step up; e2 is -17 to 49 here, so the powers are 10^-6 to 10^15
  int X = (e2 * 78913) >> 18;
  double y = scaled(a, 9 - X);
  if (y >= 1e10) y = scaled(a, 9 - ++X);
  const auto whole = static_cast<std::uint64_t>(y);        // floor: y > 0
  const double fraction = y - static_cast<double>(whole);  // exact: y < 2^34
  if (std::fabs(fraction - 0.5) < 1e-4) return exact(out, end, v);
  std::uint64_t d = whole + (fraction > 0.5 ? 1 : 0);
  if (d == 10000000000ULL) {  // 9.9999999996 rounds up to the next decade
    d = 1000000000ULL;
    ++X;
  }
  // the ten digits, as two halves of five, by pairs from a table
  char digits[32] = {};
  put5(digits, static_cast<std::uint32_t>(d / 100000));
  put5(digits + 5, static_cast<std::uint32_t>(d % 100000));
  int n = 10;  // then the trailing zeros dropped
  while (n > 1 && digits[n - 1] == '0') --n;
  if (v < 0) *out++ = '-';
  // Below, a copy of digits is a store of 16 bytes and the end is moved by the true count: out has
  // room for 32 characters, and nothing writes past out + 28.
  if (X >= 0 && X < 10) {  // fixed notation, d...d[.d...d]
    std::memcpy(out, digits, 16);
    if (n <= X + 1) return out + X + 1;
    out[X + 1] = '.';
    std::memcpy(out + X + 2, digits + X + 1, 16);
    return out + n + 1;
  }
  if (X >= -4 && X < 0) {  // fixed notation, 0.0...0d...d
    std::memcpy(out, "0.000", 5);
    out += 1 - X;
    std::memcpy(out, digits, 16);
    return out + n;
  }
  *out++ = digits[0];  // scientific: d.ddde+XX, at least two exponent digits
  if (n > 1) {
    *out++ = '.';
    std::memcpy(out, digits + 1, 16);
    out += n - 1;
  }
  *out++ = 'e';
  *out++ = X < 0 ? '-' : '+';
  const int x = X < 0 ? -X : X;
  if (x >= 100) *out++ = static_cast<char>('0' + x / 100);
  *out++ = static_cast<char>('0' + x / 10 % 10);
  *out++ = static_cast<char>('0' + x % 10);
  return out;
}

}  // namespace ismc
