#pragma once
// What a run checks of its physics at every stop check, so that a blow-up ends the run with a
// reason instead of finishing over garbage: the state is finite, no sphere moves a large part
// of its radius in a step (an unstable integration), none has left the box, the walls still
// enclose a volume larger than the spheres', and the neighbour list holds no more pairs than
// the spheres' sizes allow.
#include <optional>
#include <string>

#include "creepdem/measure/measurements.hpp"
#include "creepdem/simulation/system.hpp"

namespace creepdem {

// A sphere moving more than this fraction of the smallest radius in one step is no longer
// integrated faithfully: contacts form and break within a step.
inline constexpr double max_step_travel = 0.1;

// The first fault found in the system's state (`m`: the walls' measurement of this check),
// described with its numbers and what to change; nothing if the state is sound.
std::optional<std::string> physics_fault(const System& system, const Measurement& m);

}  // namespace creepdem
