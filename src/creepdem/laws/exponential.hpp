#pragma once
// e^x, e^-x and ln x written out, so that they inline into the contact loop. A call to libm's exp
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

// sinh x and cosh x from the pair, with no division (the slider's Newton steps).
struct HyperbolicPair {
  double sinh, cosh;
};

inline HyperbolicPair inline_sinh_cosh(double x) {
  const ExponentialPair e = inline_exp_pair(x);
  return {0.5 * (e.plus - e.minus), 0.5 * (e.plus + e.minus)};
}

// ln x for a finite, normal x > 0, written out for the same reason as the exponentials:
// x = 2^k m with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s), s = (m - 1)/(m + 1), |s| < 0.172,
// by its odd series to s^23 (the next term below 1e-18 of it). Integer and floating adds,
// shifts and selects, one division: a loop of these vectorises.
// Accuracy: within 2 ulp of the correctly rounded value (tested against std::log). Zero,
// subnormals, infinities and NaN give wrong results: callers keep x normal and positive.
inline double inline_log(double x) {
  constexpr double ln2_high = 6.93147180369123816490e-01;
  constexpr double ln2_low = 1.90821492927058770002e-10;
  constexpr double sqrt2 = 1.4142135623730951;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  // m in [1, 2) from the mantissa; the biased exponent as a double, exactly: 2^52 + e - 2^52.
  const double m1 = std::bit_cast<double>((bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  const double biased = std::bit_cast<double>((bits >> 52) | 0x4330000000000000ull) - 0x1p52;
  const bool high = m1 >= sqrt2;
  const double m = high ? 0.5 * m1 : m1;
  const double k = biased - (high ? 1022.0 : 1023.0);
  const double s = (m - 1.0) / (m + 1.0), s2 = s * s;
  double series = 1.0 / 23.0;  // 1/23, then down to 1/3
  series = series * s2 + 1.0 / 21.0;
  series = series * s2 + 1.0 / 19.0;
  series = series * s2 + 1.0 / 17.0;
  series = series * s2 + 1.0 / 15.0;
  series = series * s2 + 1.0 / 13.0;
  series = series * s2 + 1.0 / 11.0;
  series = series * s2 + 1.0 / 9.0;
  series = series * s2 + 1.0 / 7.0;
  series = series * s2 + 1.0 / 5.0;
  series = series * s2 + 1.0 / 3.0;
  // 2 s (1 + s2 series): the leading 2s kept apart from the small rest, for accuracy.
  const double rest = 2.0 * s * s2 * series;
  return k * ln2_high + (2.0 * s + (rest + k * ln2_low));
}

}  // namespace creepdem::laws
