#include "creepdem/io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace creepdem::io {

Progress::Progress(const std::string& mode)
    : enabled_(mode == "always" || (mode == "auto" && isatty(fileno(stderr)) != 0)) {}

void Progress::start_stage(const std::string& name, double planned_duration) {
  stage_ = name;
  planned_ = planned_duration;
  started_ = last_draw_ = Clock::now();
}

void Progress::update(double time_in_stage, long steps_in_stage) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const double steps_per_second = elapsed > 0 ? static_cast<double>(steps_in_stage) / elapsed : 0.0;
  const double fraction = planned_ > 0 ? time_in_stage / planned_ : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  fmt::print(stderr, "\r[{}] t = {:.4e} s of at most {:.3g} s, {:.0f} steps/s, ETA <= {:.0f} s   ", stage_,
             time_in_stage, planned_, steps_per_second, eta);
  std::fflush(stderr);
}

void Progress::finish_stage() {
  if (enabled_) fmt::print(stderr, "\r{:80}\r", "");
}

}  // namespace creepdem::io
