#pragma once
// The cube root of a positive double without libm's cbrt, whose frexp and scalbn calls were a third of
// the time of a bed of n = 4 super-quadrics (perf: the support function takes three roots a call).
// fdlibm's first guess (the exponent's high word divided by three, plus a bias) is within a few percent;
// three Halley steps, y <- y (y^3 + 2x) / (2y^3 + x), each cubing the error, bring it to rounding.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace landslide::dem {

inline double cubeRoot(double x) {
  // Zero, subnormals, negatives, Inf and NaN: libm's.
  if (!(x >= 2.2250738585072014e-308 && x <= 1.7976931348623157e308)) return std::cbrt(x);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint64_t guess = ((bits >> 32) / 3 + 715094163ull) << 32;
  double y;
  std::memcpy(&y, &guess, sizeof y);
  for (int k = 0; k < 3; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y;
}

}  // namespace landslide::dem
