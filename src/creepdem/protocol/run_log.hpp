#pragma once
// run.log: what a run did, line by line, on the caller's stream and kept for the file; and the
// lines that close each stage.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "creepdem/contact/force_workspace.hpp"
#include "creepdem/protocol/stage.hpp"

namespace creepdem {

// Log lines go to the caller's stream and into run.log.
class RunLog {
 public:
  explicit RunLog(std::ostream& out) : out_(out) {}
  void write(const std::string& text);
  const std::string& text() const { return kept_; }
  // Takes up a log written before a checkpoint, without printing it again.
  void continue_from(std::string text) { kept_ = std::move(text); }

 private:
  std::ostream& out_;
  std::string kept_;
};

// How stage k ended, its size and speed and its last state. `steps_timed`: the steps
// `wall_seconds` covers (fewer than the stage's where it was resumed).
std::string stage_summary(std::size_t k, const StageSettings& stage, const StageOutcome& outcome, double wall_seconds,
                          long steps_timed, std::size_t spheres);

// Where a stage's wall time went, thread by thread (each block's thread: its pair loop, the
// cross pairs within it, its finishing) and outside them all (the serial parts, measurements,
// outputs): one line, as LAMMPS closes a run with its loop time's breakdown. Empty where the
// phases were not timed (no OpenMP) or the number of threads changed within the stage.
std::string stage_time_breakdown(std::size_t k, const StageSettings& stage, const std::vector<BlockPhaseSeconds>& before,
                                 const std::vector<BlockPhaseSeconds>& after, double wall_seconds);

// An accelerated stage's physical time (its check is a second run at another scale: README).
std::string accelerated_stage_summary(std::size_t k, const StageSettings& stage, const StageOutcome& outcome);

// A stage whose strain or deviator limit already held at its start ends at its first check,
// which is seldom what was meant (a limit counted from another reference, a sign): said so
// (empty otherwise).
std::string met_at_once_warning(std::size_t k, const StageSettings& stage, const StageOutcome& outcome);

// A stage that ran its whole duration without reaching its deviator stress or strain limit
// (a sample weaker than the one qmax came from, a duration too short): a stage after it that
// holds the stress starts from where it ended, not at the level asked for. Said so (empty
// otherwise).
std::string unreached_stop_warning(std::size_t k, const StageSettings& stage, const StageOutcome& outcome);

// A stage that ended with contacts overlapping more than the springs' design overlap (both
// fractions of R*): their stiffness is beyond what the time step was chosen for, which makes
// `time_step_ratio` of the stiffest one's sqrt(m_min/k). Said so (empty otherwise).
std::string overlap_warning(std::size_t k, const StageSettings& stage, double largest_overlap_ratio,
                            double design_overlap_ratio, double time_step_ratio);

}  // namespace creepdem
