#pragma once
// A one-line progress display on a terminal: simulated time, steps/s, ETA. Silent in logs.
#include <chrono>
#include <string>

namespace creepdem::io {

class Progress {
 public:
  // enabled: "always", "never", or "auto" (only when stderr is a terminal).
  explicit Progress(const std::string& mode);
  bool enabled() const { return enabled_; }

  void start_stage(const std::string& name, double planned_duration);
  // Redraws at most a few times a second.
  void update(double time_in_stage, long steps_in_stage);
  void finish_stage();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  std::string stage_;
  double planned_ = 0.0;
  Clock::time_point started_, last_draw_;
};

}  // namespace creepdem::io
