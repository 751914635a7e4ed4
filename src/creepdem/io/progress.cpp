#include "creepdem/io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace creepdem::io {

Progress::Progress(const std::string& mode)
    : enabled_(mode == "always" || (mode == "auto" && isatty(fileno(stderr)) != 0)) {}

void Progress::start_stage(const std::string& name, double planned_duration,
                           std::optional<double> planned_physical_duration) {
  stage_ = name;
  planned_ = planned_duration;
  planned_physical_ = planned_physical_duration;
  started_ = last_draw_ = Clock::now();
}

void Progress::update(double time_in_stage, long steps_in_stage, double physical_time, double scale) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const double steps_per_second = elapsed > 0 ? static_cast<double>(steps_in_stage) / elapsed : 0.0;
  // The nearer of the two ends; accelerated creep gains physical time ever faster, so the
  // physical ETA is an upper bound.
  double fraction = planned_ > 0 ? time_in_stage / planned_ : 0.0;
  if (planned_physical_ && *planned_physical_ > 0) fraction = std::max(fraction, physical_time / *planned_physical_);
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (scale == 1.0 && !planned_physical_)
    fmt::print(stderr, "\r[{}] t = {:.4e} s of at most {:.3g} s, {:.0f} steps/s, ETA <= {:.0f} s   ", stage_,
               time_in_stage, planned_, steps_per_second, eta);
  else
    fmt::print(stderr, "\r[{}] t = {:.4e} s simulated, {:.4e} s physical{}, x{:.3g}, {:.0f} steps/s, ETA <= {:.0f} s   ",
               stage_, time_in_stage, physical_time,
               planned_physical_ ? fmt::format(" of {:.3g} s", *planned_physical_) : std::string{}, scale,
               steps_per_second, eta);
  std::fflush(stderr);
}

void Progress::finish_stage() {
  if (enabled_) fmt::print(stderr, "\r{:80}\r", "");
}

}  // namespace creepdem::io
