#include "creepdem/analysis/creep_rate.hpp"

#include <cmath>

namespace creepdem::analysis {

LogTimeRate::LogTimeRate(double first_window, double windows_per_decade, double max_simulated_window)
    : ratio_(std::pow(10.0, 1.0 / windows_per_decade)),
      max_simulated_window_(max_simulated_window),
      next_end_(first_window),
      minimum_rate_(INFINITY) {}

namespace {
// Geometric centre: where a power-law rate equals its window mean most nearly.
double window_centre(double start, double end) { return start > 0.0 ? std::sqrt(start * end) : 0.5 * end; }
}  // namespace

bool LogTimeRate::add(double time, double strain, double simulated_time) {
  if (!started_) {
    started_ = true;
    window_start_time_ = time;
    window_start_strain_ = strain;
    window_start_simulated_time_ = simulated_time;
    return false;
  }
  if (time < next_end_ && simulated_time - window_start_simulated_time_ < max_simulated_window_) return false;
  const double rate = (strain - window_start_strain_) / (time - window_start_time_);
  const double simulated_rate = (strain - window_start_strain_) / (simulated_time - window_start_simulated_time_);
  samples_.push_back({window_centre(window_start_time_, time), strain, rate,
                      window_centre(window_start_simulated_time_, simulated_time), simulated_rate});
  if (rate > 0.0 && rate < minimum_rate_) minimum_rate_ = rate;
  window_start_time_ = time;
  window_start_strain_ = strain;
  window_start_simulated_time_ = simulated_time;
  while (next_end_ <= time) next_end_ *= ratio_;
  return true;
}

void LogTimeRate::restore(const State& s) {
  next_end_ = s.next_end;
  window_start_time_ = s.window_start_time;
  window_start_strain_ = s.window_start_strain;
  window_start_simulated_time_ = s.window_start_simulated_time;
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
