#pragma once
// e^x written out, so that it inlines into the contact loop. A call to libm's exp is opaque to
// the compiler, and the x86-64 calling convention makes every vector register caller-saved:
// each call would push the pair loop's positions and force accumulators to the stack.
// Accuracy: within 2 ulp of the correctly rounded value for |x| <= 708 (tested against std::exp).
// Beyond that range the result is wrong: callers clip x.
#include <bit>
#include <cstdint>

namespace creepdem::laws {

inline double inline_exp(double x) {
  // x = k ln2 + r with |r| <= ln2/2; ln2 split so that k * ln2_high is exact for |k| < 2^11.
  constexpr double log2_e = 1.4426950408889634;
  constexpr double ln2_high = 6.93147180369123816490e-01;
  constexpr double ln2_low = 1.90821492927058770002e-10;
  // Adding 1.5 * 2^52 rounds to an integer k, which then sits in the low mantissa bits.
  constexpr double round_shift = 0x1.8p52;
  const double shifted = x * log2_e + round_shift;
  const double k = shifted - round_shift;
  const double r = (x - k * ln2_high) - k * ln2_low;
  // Taylor series of e^r to r^13: the first term left out, r^14/14!, is below 5e-18.
  double p = 1.0 / 6227020800.0;
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // Multiply by 2^k through the exponent bits: the low 12 bits of (shifted's bits + 1023) are
  // k + 1023 (the 2^51 of the shift vanishes mod 2^12). Integer add and shift only, so a loop
  // of these vectorises even without AVX-512's double-to-int64 conversion.
  const std::uint64_t biased = std::bit_cast<std::uint64_t>(shifted) + 1023;
  return p * std::bit_cast<double>(biased << 52);
}

}  // namespace creepdem::laws
