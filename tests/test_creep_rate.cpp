// The log-time strain rate against closed forms: a power-law creep curve e = c t^(1+m) must
// give windowed rates on the line of slope m, and an accelerating curve must read as failure.
#include <gtest/gtest.h>

#include <cmath>

#include "creepdem/analysis/creep_rate.hpp"

namespace creepdem::analysis {
namespace {

TEST(LogTimeRate, PowerLawCreepGivesItsSlope) {
  const double m = -0.8, c = 1e-3;
  LogTimeRate rate(1e-3, 10.0);
  for (double t = 0.0; t <= 10.0; t += 1e-5) rate.add(t, c * std::pow(t, 1.0 + m));
  const auto& s = rate.samples();
  ASSERT_GT(s.size(), 35u);  // four decades at ten windows a decade
  // Slope of log rate against log time between later windows (the first spans from t = 0).
  for (std::size_t k = 5; k + 1 < s.size(); ++k) {
    const double slope = std::log(s[k + 1].rate / s[k].rate) / std::log(s[k + 1].time / s[k].time);
    // Sampling at 1e-5 s against windows >= 1e-3 s wide: the window ends fall within 1%
    // of their nominal times, which moves a window's rate by ~1%: 2% on the slope.
    EXPECT_NEAR(slope, m, 0.02) << k;
  }
  // The mean rate over a window [a, b] equals the true rate at the geometric mean for m = -1
  // and lies within 1% of it for m = -0.8 over a tenth of a decade.
  const auto& w = s[20];
  EXPECT_NEAR(w.rate / (c * (1.0 + m) * std::pow(w.time, m)), 1.0, 0.01);
  EXPECT_FALSE(rate.accelerating(10.0));
}

TEST(LogTimeRate, AcceleratingCreepReadsAsFailure) {
  // Decelerating, then (after t = 1) accelerating: e = t^0.2 + (t - 1)^3 for t > 1.
  LogTimeRate rate(1e-3, 10.0);
  bool failed = false;
  double failure_time = 0.0;
  for (double t = 0.0; t <= 5.0 && !failed; t += 1e-5) {
    const double e = std::pow(t, 0.2) + (t > 1.0 ? std::pow(t - 1.0, 3.0) : 0.0);
    if (rate.add(t, e) && rate.accelerating(10.0)) {
      failed = true;
      failure_time = t;
    }
  }
  ASSERT_TRUE(failed);
  // The rate (0.2 t^-0.8 + 3 (t-1)^2) first exceeds 10 times its minimum (~0.17 near t = 1.1)
  // at t ~ 1.75; two windows (each ~26% of t) later it is read as failure.
  EXPECT_GT(failure_time, 1.5);
  EXPECT_LT(failure_time, 3.5);
}

}  // namespace
}  // namespace creepdem::analysis

namespace creepdem::analysis {
namespace {

TEST(LogTimeRate, LongWindowsCloseAtTheirSimulatedLimit) {
  // Windows a decade apart in log time would be 0.26 s long at 1 s; capped at 20 ms of
  // simulated time, each closes within 20 ms + one feed interval (1 ms) of its start.
  LogTimeRate rate(1e-3, 10.0, 0.02);
  for (double t = 0.0; t <= 2.0 + 1e-9; t += 1e-3) rate.add(t, 1e-3 * t);
  double start = 0.0;
  for (const RateSample& s : rate.samples()) {
    EXPECT_NEAR(s.rate, 1e-3, 1e-9);  // a steady rate reads as itself in every window
    start = s.time;
  }
  EXPECT_GT(rate.samples().size(), 90u);  // 2 s / 20 ms = 100 windows, with the short ones first
  EXPECT_GT(start, 1.9);
}

}  // namespace
}  // namespace creepdem::analysis
