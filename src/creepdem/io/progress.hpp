#pragma once
// A one-line progress display on a terminal: simulated and physical time, steps/s, ETA.
// Silent in logs.
#include <chrono>
#include <optional>
#include <string>

namespace creepdem::io {

class Progress {
 public:
  // enabled: "always", "never", or "auto" (only when stderr is a terminal).
  explicit Progress(const std::string& mode);
  bool enabled() const { return enabled_; }

  // planned_duration: simulated s at most; planned_physical_duration: physical s, if the stage
  // ends there.
  void start_stage(const std::string& name, double planned_duration,
                   std::optional<double> planned_physical_duration = std::nullopt);
  // Redraws at most a few times a second. `physical_time`: simulated time x the creep
  // acceleration `scale`, summed.
  void update(double time_in_stage, long steps_in_stage, double physical_time, double scale);
  void finish_stage();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  std::string stage_;
  double planned_ = 0.0;
  std::optional<double> planned_physical_;
  Clock::time_point started_, last_draw_;
};

}  // namespace creepdem::io
