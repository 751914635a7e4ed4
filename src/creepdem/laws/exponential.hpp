#pragma once
// e^x and e^-x written out, so that they inline into the contact loop. A call to libm's exp
// is opaque to the compiler, and the x86-64 calling convention makes every vector register
// caller-saved: each call would push the pair loop's positions and force accumulators to the
// stack.
// Accuracy: within 2 ulp of the correctly rounded value for |x| <= 708 (tested against std::exp).
// Beyond that range the result is wrong: callers clip x.
#include <bit>
#include <cstdint>

namespace creepdem::laws {

namespace detail {

// x = k ln2 + r with |r| <= ln2/2; ln2 split so that k * ln2_high is exact for |k| < 2^11.
struct ReducedArgument {
  double shifted;  // k + 1.5 * 2^52: k sits in the low mantissa bits
  double r;
};

inline ReducedArgument reduce(double x) {
  constexpr double log2_e = 1.4426950408889634;
  constexpr double ln2_high = 6.93147180369123816490e-01;
  constexpr double ln2_low = 1.90821492927058770002e-10;
  // Adding 1.5 * 2^52 rounds to an integer k, which then sits in the low mantissa bits.
  constexpr double round_shift = 0x1.8p52;
  const double shifted = x * log2_e + round_shift;
  const double k = shifted - round_shift;
  return {shifted, (x - k * ln2_high) - k * ln2_low};
}

// 2^k and 2^-k through the exponent bits: the low 12 bits of shifted's bits are k mod 2^12
// (the 2^51 of the shift vanishes mod 2^12), so adding to or subtracting from the bias 1023
// and shifting left by 52 builds the double. Integer add and shift only, so a loop of these
// vectorises even without AVX-512's double-to-int64 conversion.
inline double power_of_two(double shifted) {
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(shifted) + 1023) << 52);
}
inline double inverse_power_of_two(double shifted) {
  return std::bit_cast<double>((1023 - std::bit_cast<std::uint64_t>(shifted)) << 52);
}

}  // namespace detail

// e^x and e^-x for the price of one: the same series split into even and odd parts,
// e^r = E(r^2) + r O(r^2) and e^-r = E - r O, each part half as long. e^-r >= 0.7, so the
// difference loses nothing.
struct ExponentialPair {
  double plus, minus;  // e^x, e^-x
};

inline ExponentialPair inline_exp_pair(double x) {
  const detail::ReducedArgument a = detail::reduce(x);
  const double r = a.r, r2 = r * r;
  double even = 1.0 / 479001600.0;  // 1/12!, then down to 1/0!
  even = even * r2 + 1.0 / 3628800.0;
  even = even * r2 + 1.0 / 40320.0;
  even = even * r2 + 1.0 / 720.0;
  even = even * r2 + 1.0 / 24.0;
  even = even * r2 + 0.5;
  even = even * r2 + 1.0;
  double odd = 1.0 / 6227020800.0;  // 1/13!, then down to 1/1!
  odd = odd * r2 + 1.0 / 39916800.0;
  odd = odd * r2 + 1.0 / 362880.0;
  odd = odd * r2 + 1.0 / 5040.0;
  odd = odd * r2 + 1.0 / 120.0;
  odd = odd * r2 + 1.0 / 6.0;
  odd = odd * r2 + 1.0;
  const double odd_part = r * odd;
  return {(even + odd_part) * detail::power_of_two(a.shifted),
          (even - odd_part) * detail::inverse_power_of_two(a.shifted)};
}

}  // namespace creepdem::laws
