#include "creepdem/protocol/acceleration.hpp"

#include <algorithm>

namespace creepdem {
namespace {

// A check's own rate is noise at creep's strain increments; past this many times the bound it
// is a burst, taken at once rather than after the smoothing's lag.
constexpr double burst_ratio = 4.0;

}  // namespace

AutoAcceleration::AutoAcceleration(const AccelerationSettings& settings, double inertial_length, double initial_scale)
    : settings_(settings), inertial_length_(inertial_length) {
  state_.scale = initial_scale;
}

void AutoAcceleration::check(double simulated_elapsed, double strain, double mean_stress, double physical_time) {
  if (!(simulated_elapsed > 0.0)) return;
  const double per_rate = inertial_length_ / std::sqrt(std::max(mean_stress, 1.0));  // I per (1/s)
  if (!state_.started) {
    state_.started = true;
    state_.last_strain = strain;
    return;
  }
  const double physical_elapsed = state_.scale * simulated_elapsed;
  const double rate_now = (strain - state_.last_strain) / physical_elapsed;
  state_.last_strain = strain;
  // Smoothed over growth_time of simulated time: the span the scale needs to rise e-fold.
  const double weight = std::min(1.0, simulated_elapsed / settings_.growth_time);
  state_.physical_rate += weight * (rate_now - state_.physical_rate);
  const double burst = std::abs(rate_now) * state_.scale * per_rate;
  const double smoothed = std::abs(state_.physical_rate) * state_.scale * per_rate;
  const bool bursting = burst > burst_ratio * settings_.max_inertial_number;
  const double guarded_rate = bursting ? std::abs(rate_now) : std::abs(state_.physical_rate);
  state_.inertial_number = bursting ? std::max(smoothed, burst) : smoothed;
  if (!settings_.automatic) return;
  const double allowed = guarded_rate > 0.0 ? settings_.max_inertial_number / (guarded_rate * per_rate)
                                            : settings_.max_scale;
  const double grown =
      physical_time < settings_.start_time ? state_.scale : state_.scale * std::exp(simulated_elapsed / settings_.growth_time);
  state_.scale = std::clamp(std::min(allowed, grown), 1.0, settings_.max_scale);
}

void AutoAcceleration::cap_for(double physical_left, double simulated_span) {
  if (!settings_.automatic || !(simulated_span > 0.0)) return;
  state_.scale = std::max(1.0, std::min(state_.scale, physical_left / simulated_span));
}

}  // namespace creepdem
