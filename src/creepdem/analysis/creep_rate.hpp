#pragma once
// Axial strain rate over windows evenly spaced in log time, as creep is read (Figs 7, 12):
// raw per-step rates are noise at the strain increments of creep, and log-spaced windows
// give every decade of time the same weight. Also the creep-failure test: the rate has
// passed a minimum and risen again by a given factor.
#include <cmath>
#include <vector>

namespace creepdem::analysis {

struct RateSample {
  double time;       // s since the start of the stage, at the window's geometric centre
  double strain;     // axial strain at the end of the window
  double rate;       // 1/s, mean axial strain rate over the window
  // The same on the simulated clock, where the stage's clock is physical time (automatic
  // acceleration); equal to time and rate otherwise.
  double simulated_time;
  double simulated_rate;
};

class LogTimeRate {
 public:
  // Windows end at first_window * ratio^k after the start, or once they span
  // max_simulated_window of simulated time (where the clock is physical time and the
  // acceleration falls, a window far in log time would otherwise take long to close).
  LogTimeRate(double first_window, double windows_per_decade, double max_simulated_window = INFINITY);

  // Feed (time since start, axial strain) in increasing time; returns true when a window closed.
  bool add(double time, double strain) { return add(time, strain, time); }
  // The same where the stage's clock (`time`) is not the simulated one (`simulated_time`).
  bool add(double time, double strain, double simulated_time);
  const std::vector<RateSample>& samples() const { return samples_; }

  // Lowest positive windowed rate so far (INFINITY before any).
  double minimum_rate() const { return minimum_rate_; }
  // True once the rate, after a minimum, has risen above factor * minimum in the last two
  // windows in a row: accelerating (tertiary) creep.
  bool accelerating(double factor) const;

  // Everything it has gathered, to go on from later exactly (checkpoints).
  struct State {
    double next_end = 0.0;
    double window_start_time = 0.0, window_start_strain = 0.0, window_start_simulated_time = 0.0;
    bool started = false;
    double minimum_rate = 0.0;
    std::vector<RateSample> samples;
  };
  State state() const {
    return {next_end_, window_start_time_, window_start_strain_, window_start_simulated_time_, started_, minimum_rate_,
            samples_};
  }
  void restore(const State& s);

 private:
  double ratio_;
  double max_simulated_window_;
  double next_end_;
  double window_start_time_ = 0.0, window_start_strain_ = 0.0, window_start_simulated_time_ = 0.0;
  bool started_ = false;
  double minimum_rate_;
  std::vector<RateSample> samples_;
};

// Least-squares slope m of log10(rate) on log10(time) over the samples with positive time and
// rate (rate ~ t^m: the paper's Fig. 7 reads m from it); NaN with fewer than two.
double log_log_slope(const std::vector<RateSample>& samples);

}  // namespace creepdem::analysis
