#include "creepdem/analysis/creep_rate.hpp"

#include <cmath>

namespace creepdem::analysis {

LogTimeRate::LogTimeRate(double first_window, double windows_per_decade)
    : ratio_(std::pow(10.0, 1.0 / windows_per_decade)), next_end_(first_window), minimum_rate_(INFINITY) {}

bool LogTimeRate::add(double time, double strain) {
  if (!started_) {
    started_ = true;
    window_start_time_ = time;
    window_start_strain_ = strain;
    return false;
  }
  if (time < next_end_) return false;
  const double duration = time - window_start_time_;
  const double rate = (strain - window_start_strain_) / duration;
  // Geometric centre: where a power-law rate equals its window mean most nearly.
  const double centre = window_start_time_ > 0.0 ? std::sqrt(window_start_time_ * time) : 0.5 * time;
  samples_.push_back({centre, strain, rate});
  if (rate > 0.0 && rate < minimum_rate_) minimum_rate_ = rate;
  window_start_time_ = time;
  window_start_strain_ = strain;
  while (next_end_ <= time) next_end_ *= ratio_;
  return true;
}

void LogTimeRate::restore(const State& s) {
  next_end_ = s.next_end;
  window_start_time_ = s.window_start_time;
  window_start_strain_ = s.window_start_strain;
  started_ = s.started;
  minimum_rate_ = s.minimum_rate;
  samples_ = s.samples;
}

bool LogTimeRate::accelerating(double factor) const {
  const std::size_t n = samples_.size();
  if (n < 3 || !(minimum_rate_ > 0.0)) return false;
  return samples_[n - 1].rate > factor * minimum_rate_ && samples_[n - 2].rate > factor * minimum_rate_ &&
         samples_[n - 1].rate >= samples_[n - 2].rate;
}

double log_log_slope(const std::vector<RateSample>& samples) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const RateSample& r : samples) {
    if (!(r.time > 0.0) || !(r.rate > 0.0)) continue;
    const double x = std::log10(r.time), y = std::log10(r.rate);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double spread = n * sxx - sx * sx;
  return n >= 2 && spread > 0.0 ? (n * sxy - sx * sy) / spread : NAN;
}

}  // namespace creepdem::analysis
