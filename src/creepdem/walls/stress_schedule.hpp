#pragma once
// A stress target given as a table of times and stresses: linear between rows, a step where
// two rows share a time (the later row holds from then on), the first stress before the first
// time and the last after the last. Stepped and multi-stage loading histories of the laboratory.
#include <algorithm>
#include <vector>

namespace creepdem {

struct StressSchedule {
  std::vector<double> time;    // s in the stage's simulated time, non-decreasing
  std::vector<double> stress;  // Pa, as many

  // The target at `t` (s); the schedule must have at least one row.
  double at(double t) const {
    // The first row later than t: rows at t itself lie before it, so a step holds from its time.
    const auto after = std::upper_bound(time.begin(), time.end(), t);
    if (after == time.begin()) return stress.front();
    if (after == time.end()) return stress.back();
    const auto k = static_cast<std::size_t>(after - time.begin());
    const double fraction = (t - time[k - 1]) / (time[k] - time[k - 1]);
    return stress[k - 1] + fraction * (stress[k] - stress[k - 1]);
  }
};

}  // namespace creepdem
