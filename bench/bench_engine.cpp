// Engine speed on the paper's problem: a dense Table 1 packing (3421 spheres) at 1 MPa under
// slow platen compression (1 mm/s) with servo lateral walls, single thread.
// Reports particle-steps per second (spheres x steps / wall seconds).
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "creepdem/integrate/integrator.hpp"
#include "creepdem/measure/measurements.hpp"
#include "creepdem/protocol/sample_generation.hpp"
#include "creepdem/protocol/stage.hpp"

namespace {

using namespace creepdem;

constexpr std::size_t paper_sphere_count = 3421;

// The Table 1 box and grading, with the porosity that yields the paper's 3421 spheres.
GenerationSettings paper_generation() {
  GenerationSettings g;
  g.box = {{0, 0, 0}, {0.02, 0.02, 0.04}};
  const double a = g.diameter_min, b = g.diameter_max;
  const double mean_volume = std::numbers::pi / 6.0 * (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
  g.porosity = 1.0 - static_cast<double>(paper_sphere_count) * mean_volume / g.box.volume();
  return g;
}

// Built once per process and springs: generation and isotropic compression to 1 MPa are not
// timed. Table 1's linear springs, or Hertz-Mindlin's at their defaults (quartz).
enum class Springs { linear, hertz_mindlin };

System packed_at_1_mpa(Springs springs, bool periodic = false) {
  System s;
  s.periodic = periodic;
  s.walls.enabled = !periodic;
  s.model.friction_values.set("contact.friction_coefficient", 0.5);
  if (springs == Springs::hertz_mindlin) {
    s.model.normal = laws::NormalLaws::index_of<laws::HertzNormal>();
    s.model.tangential = laws::TangentialLaws::index_of<laws::MindlinTangential>();
  }
  GenerationSettings g = paper_generation();
  g.periodic = periodic;
  const auto radii = place_spheres(s, g);
  s.time_step = 0.2 * critical_time_step(s.particles, laws::largest_stiffness(s.model, 0.5 * g.diameter_max));
  s.neighbours.set_skin(0.1 * g.diameter_min);
  grow_to_full_size(s, g, radii);
  StageSettings iso;
  for (auto& c : iso.controls) c = {WallControl::stress, 1e6, 0.0, 0.0};
  iso.max_duration = 0.05;
  iso.stop_at_target_stress = true;
  StrainReference reference = StrainReference::of(s.walls.box);
  io::Progress quiet("never");
  run_stage(s, iso, ServoSettings{}, reference, Recorder{}, quiet);
  return s;
}

// The same spheres in a periodic cell of the Table 1 box (BM_PeriodicCell).
const System& periodic_packing() {
  static const System periodic = packed_at_1_mpa(Springs::linear, true);
  return periodic;
}

const System& dense_packing(Springs springs = Springs::linear) {
  static const System linear = packed_at_1_mpa(Springs::linear);
  if (springs == Springs::linear) return linear;
  static const System hertz_mindlin = packed_at_1_mpa(Springs::hertz_mindlin);
  return hertz_mindlin;
}

// With CREEPDEM_PERF_CONTROL naming perf's control fifo (bench/profile), perf records only
// while the platens compress: the setup (generation, growth, isotropic compression), several
// times longer than the timed steps, would otherwise dominate the profile.
class PerfWindow {
 public:
  PerfWindow() {
    if (const char* fifo = std::getenv("CREEPDEM_PERF_CONTROL")) control_ = std::fopen(fifo, "w");
  }
  ~PerfWindow() {
    if (control_ != nullptr) std::fclose(control_);
  }
  PerfWindow(const PerfWindow&) = delete;
  PerfWindow& operator=(const PerfWindow&) = delete;
  void send(const char* command) {
    if (control_ == nullptr) return;
    std::fputs(command, control_);
    std::fflush(control_);
  }

 private:
  std::FILE* control_ = nullptr;
};

PerfWindow& perf_window() {
  static PerfWindow window;
  return window;
}

// `steps` of platen compression at 1 mm/s, the lateral walls servo-held at 1 MPa.
void compress_by_platens(System& s, long steps) {
  const std::array<AxisControl, 3> controls = {AxisControl{WallControl::stress, 1e6, 0, 0},
                                               AxisControl{WallControl::stress, 1e6, 0, 0},
                                               AxisControl{WallControl::velocity, 0, 0.001, 0}};
  perf_window().send("enable\n");
  run_controlled_steps(s, controls, ServoSettings{}, steps, 0.0);
  perf_window().send("disable\n");
}

// Runs the timed compression with the given friction law on a copy of the packing.
void platen_compression(benchmark::State& state, int friction, Springs springs = Springs::linear,
                        int rolling = laws::RollingLaws::index_of<laws::NoRolling>(), bool periodic = false) {
  System s = periodic ? periodic_packing() : dense_packing(springs);
  s.model.friction = friction;
  s.model.rolling = rolling;
  const long steps = state.range(0);
  const long builds_before = s.neighbours.build_count();
  long steps_run = 0;
  for (auto _ : state) {
    compress_by_platens(s, steps);
    steps_run += steps;
  }
  const double particle_steps = static_cast<double>(s.particles.size()) * static_cast<double>(steps);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["spheres"] = static_cast<double>(s.particles.size());
  state.counters["pairs_listed"] = static_cast<double>(s.neighbours.pair_count());
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(s.neighbours.build_count() - builds_before) / static_cast<double>(steps_run);
  // Pairs joining two threads' blocks of rows, solved by the later block's thread.
  state.counters["cross_pairs"] = static_cast<double>(s.pair_scratch.cross_pair.size());
}

// The packing tiled n x n x n inside one box of walls: the same local structure at 8 and 64
// times the size, for the cost per particle-step as the system grows. The tiles' seams (where
// spheres had touched walls) are not in equilibrium: the tiled sample is first held at 1 MPa
// on all sides for `settling_steps` (untimed), until its list rebuilds per 1000 steps fall
// from ~15 to a few, as near the single packing's rate. Built once per size per process.
constexpr long settling_steps = 4000;

System tiled_packing(int tiles) {
  static std::map<int, System> settled;
  if (const auto found = settled.find(tiles); found != settled.end()) return found->second;
  // Numbered along one Morton curve over the whole box, as a sample read from a file is.
  System s = tiled_sample(dense_packing(), tiles, 2650.0, paper_generation().diameter_max);
  if (tiles > 1) {
    const std::array<AxisControl, 3> hold = {AxisControl{WallControl::stress, 1e6, 0, 0},
                                             AxisControl{WallControl::stress, 1e6, 0, 0},
                                             AxisControl{WallControl::stress, 1e6, 0, 0}};
    run_controlled_steps(s, hold, ServoSettings{}, settling_steps, 0.0);
  }
  return settled.emplace(tiles, std::move(s)).first->second;
}

void BM_Growth(benchmark::State& state) {
  System s = tiled_packing(static_cast<int>(state.range(0)));
  const long steps = state.range(1);
  const long builds_before = s.neighbours.build_count();
  long steps_run = 0;
  for (auto _ : state) {
    compress_by_platens(s, steps);
    steps_run += steps;
  }
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(s.particles.size()) * static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["spheres"] = static_cast<double>(s.particles.size());
  state.counters["bytes_per_sphere"] = static_cast<double>(s.memory_bytes()) / static_cast<double>(s.particles.size());
  // List rebuilds per 1000 steps: the tiles' seams are not in equilibrium at first.
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(s.neighbours.build_count() - builds_before) / static_cast<double>(steps_run);
}
BENCHMARK(BM_Growth)
    ->Args({1, 1000})
    ->Args({2, 200})
    ->Args({4, 50})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// The machine's side of growth: one read-modify-write pass over as many bytes as the engine
// holds for the packing tiled n x n x n (`System::memory_bytes`, lists built, not settled),
// once a "step". It is the least memory traffic a step can cause when every sphere and contact
// changes every step; the pass's cost a sphere at each size, beside BM_Growth's, shows which
// part of the growth the memory hierarchy alone would cause (docs/performance.md).
void BM_StateStream(benchmark::State& state) {
  const System s = tiled_sample(dense_packing(), static_cast<int>(state.range(0)), 2650.0,
                                paper_generation().diameter_max);
  const std::size_t spheres = s.particles.size();
  std::vector<double> bytes_held(s.memory_bytes() / sizeof(double), 1.0);
  for (auto _ : state) {
    for (double& x : bytes_held) x = x * 0.999999 + 1e-9;
    benchmark::DoNotOptimize(bytes_held.data());
    benchmark::ClobberMemory();
  }
  const double bytes = static_cast<double>(bytes_held.size() * sizeof(double));
  state.counters["spheres"] = static_cast<double>(spheres);
  state.counters["bytes_per_sphere"] = bytes / static_cast<double>(spheres);
  // Read and written once each: twice the bytes held move a pass.
  state.counters["bytes_moved_per_s"] = benchmark::Counter(2.0 * bytes, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["sphere_passes_per_s"] =
      benchmark::Counter(static_cast<double>(spheres), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_StateStream)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

// The slider's friction step alone, over the contacts of the platen-compression packing
// (their normal forces and mobilised friction after 200 steps), in lanes of
// laws::contact_lanes as the force loop calls it. Reports nanoseconds per contact.
void BM_SliderLanes(benchmark::State& state) {
  System s = dense_packing();
  s.model.friction = laws::friction_law_index<laws::EyringSlider>;
  for (int k = 0; k < 200; ++k) s.step();
  std::vector<laws::FrictionLanes> lane_sets;
  std::size_t contacts = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (std::uint32_t k = s.neighbours.row_start()[i]; k < s.neighbours.row_start()[i + 1]; ++k) {
      const std::uint32_t j = s.neighbours.partner()[k];
      const double overlap = s.particles.radius[i] + s.particles.radius[j] - norm(s.particles.position[j] - s.particles.position[i]);
      if (overlap <= 0.0) continue;
      if (lane_sets.empty() || lane_sets.back().count == laws::contact_lanes) lane_sets.emplace_back().count = 0;
      laws::FrictionLanes& lanes = lane_sets.back();
      lanes.load(lanes.count, s.neighbours.state()[k]);
      lanes.normal_force[lanes.count] = s.model.spring_values.real("contact.normal_stiffness") * overlap;
      lanes.tangential_stiffness[lanes.count] = s.model.spring_values.real("contact.tangential_stiffness");
      ++lanes.count;
      ++contacts;
    }
  if (!lane_sets.empty() && lane_sets.back().count < laws::contact_lanes) {  // full lanes only, as in a run
    contacts -= static_cast<std::size_t>(lane_sets.back().count);
    lane_sets.pop_back();
  }
  const laws::EyringSlider slider = laws::EyringSlider::from(s.model.friction_values, 1.0);
  for (auto _ : state) {  // the contacts creep on from iteration to iteration, as in a run
    for (laws::FrictionLanes& lanes : lane_sets)
      laws::apply_friction_lanes(slider, lanes, s.time_step);
    benchmark::DoNotOptimize(lane_sets.data());
  }
  // An inverted rate of 1e-9 x contacts per second reads as nanoseconds per contact.
  state.counters["ns_per_contact"] = benchmark::Counter(
      static_cast<double>(contacts) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["contacts"] = static_cast<double>(contacts);
}
BENCHMARK(BM_SliderLanes)->Repetitions(5)->ReportAggregatesOnly(true);

// Runs the calling thread on one CPU while it lives, then restores where it was allowed to run.
class PinnedTo {
 public:
  explicit PinnedTo(int cpu) {
    pthread_getaffinity_np(pthread_self(), sizeof(allowed_), &allowed_);
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    pthread_setaffinity_np(pthread_self(), sizeof(one), &one);
  }
  ~PinnedTo() { pthread_setaffinity_np(pthread_self(), sizeof(allowed_), &allowed_); }
  PinnedTo(const PinnedTo&) = delete;
  PinnedTo& operator=(const PinnedTo&) = delete;

 private:
  cpu_set_t allowed_{};
};

// The first two CPUs this process may run on (none where it may run on fewer).
std::vector<int> two_cpus() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  pthread_getaffinity_np(pthread_self(), sizeof(allowed), &allowed);
  std::vector<int> cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE && cpus.size() < 2; ++cpu)
    if (CPU_ISSET(cpu, &allowed)) cpus.push_back(cpu);
  return cpus.size() == 2 ? cpus : std::vector<int>{};
}

// How long a cache line takes to go from cpus[0] to cpus[1] and back (ns): a counter handed
// back and forth between two threads pinned there, `exchanges` times after 100 to start. The
// two threads' speed follows it, as the VM places its two vCPUs nearer or farther apart from
// minute to minute (round trips of 186-192 ns while two threads read 1.84-1.86 of one, 436-498
// ns in phases where they read 1.3-1.5).
double line_round_trip_ns(const std::vector<int>& cpus, long exchanges) {
  constexpr long warm_up = 100;
  alignas(64) std::atomic<long> turn{0};
  const auto wait_for = [&turn](long value) {
    while (turn.load(std::memory_order_acquire) != value) {
    }
  };
  std::thread other([&] {
    const PinnedTo pinned(cpus[1]);
    for (long t = 1; t < 2 * (warm_up + exchanges); t += 2) {
      wait_for(t);
      turn.store(t + 1, std::memory_order_release);
    }
  });
  const PinnedTo pinned(cpus[0]);
  std::chrono::steady_clock::time_point start;
  for (long t = 0; t < 2 * (warm_up + exchanges); t += 2) {
    wait_for(t);
    if (t == 2 * warm_up) start = std::chrono::steady_clock::now();
    turn.store(t + 1, std::memory_order_release);
  }
  wait_for(2 * (warm_up + exchanges));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  other.join();
  return 1e9 * seconds / static_cast<double>(exchanges);
}

// Longer than libgomp's default spin after a parallel region (300,000 turns of a pause loop):
// after 20 ms the copy on the first CPU ran as fast as one thread alone there (182 and 223 us a
// step, against 176 and 223).
constexpr std::chrono::milliseconds team_falls_asleep{20};

// Two threads against one on the Coulomb platen compression, in one process: each round steps
// `burst` steps on one thread pinned to the first CPU, then on one pinned to the second, then
// on two threads, so that the VM's drift (20-30% from minute to minute here) falls on all
// alike. Its two vCPUs also run at different speeds, by up to 30%: the single-thread figure is
// the mean of the two pinned times. Each count steps a system of its own, so that the two
// threads' blocks keep the shares their balancing found (every 200 steps, from their measured
// times); the systems go through the same states, bit for bit. Reports medians over rounds:
// - two_over_one: the single-thread time a step over the two-thread time;
// - two_copies_balanced: the ceiling. Two more copies step at once, one pinned to each CPU,
//   with nothing in common but the machine (its caches, memory, host). The sum of their speeds
//   over the single-thread speed is what two threads could reach with the work split in
//   proportion to the cores' speeds, as the balancing does; two_over_copies is the ratio over it;
// - where the steps' time goes: medians of the phases each block's thread times
//   (BlockPhaseSeconds), in microseconds a step, one thread on the first CPU. "rest" is the
//   step outside the slowest pair loop and the slowest finishing: the serial parts, and the
//   team's start, barrier and end;
// - line_round_trip_ns: a cache line's trip between the two CPUs and back (line_round_trip_ns).
void BM_TwoThreadsOverOne(benchmark::State& state) {
#ifdef _OPENMP
  const std::vector<int> cpus = two_cpus();
  if (cpus.empty()) {
    state.SkipWithError("needs two CPUs to run on (OMP_PROC_BIND would pin this thread to one)");
    return;
  }
  const System packing = dense_packing();
  std::array<System, 2> alone{packing, packing}, copies{packing, packing};
  System on_two = packing;
  const long burst = state.range(0);
  const int threads_before = omp_get_max_threads();
  // The burst's time a step, and each block's phases a step.
  const auto burst_on = [](System& s, int threads, long steps) {
    omp_set_num_threads(threads);
    const std::vector<BlockPhaseSeconds> before = s.pair_scratch.phase_seconds;
    const auto start = std::chrono::steady_clock::now();
    compress_by_platens(s, steps);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<BlockPhaseSeconds> phases = phase_seconds_since(before, s.pair_scratch.phase_seconds);
    const double per_step = 1e6 / static_cast<double>(steps);
    for (BlockPhaseSeconds& t : phases) t = {t.pair_loop * per_step, t.cross_pairs * per_step, t.finishing * per_step};
    return std::pair{seconds * per_step, phases};
  };
  // One thread on CPU k stepping s: its burst_on.
  const auto on_cpu = [&](System& s, int k, long steps) {
    const PinnedTo pinned(cpus[k]);
    return burst_on(s, 1, steps);
  };
  const auto alone_on = [&](int k, long steps) { return on_cpu(alone[k], k, steps); };
  // Both copies at once, copy k on CPU k: each one's time a step. First the team's idle thread
  // is let fall asleep: after a parallel region it spins for a while (libgomp's GOMP_SPINCOUNT,
  // by default milliseconds), and spinning beside the copies it slowed the one on the first CPU
  // by 30-40% (233-279 us a step against 168-212 alone; with GOMP_SPINCOUNT=10000, 170-223
  // against 165-221), which made the ceiling read 1.7 where it was 2.0.
  const auto copies_at_once = [&](long steps) {
    std::this_thread::sleep_for(team_falls_asleep);
    std::array<double, 2> step{};
    std::thread second([&] { step[1] = on_cpu(copies[1], 1, steps).first; });
    step[0] = on_cpu(copies[0], 0, steps).first;
    second.join();
    return step;
  };
  alone_on(0, 400);  // untimed: two balancings of the two threads' blocks, warm caches
  alone_on(1, 400);
  burst_on(on_two, 2, 400);
  copies_at_once(400);
  std::map<std::string, std::vector<double>> rounds;
  for (auto _ : state) {
    const auto [one_step_0, one] = alone_on(0, burst);
    const double one_step_1 = alone_on(1, burst).first;
    const auto [two_step, two] = burst_on(on_two, 2, burst);
    const std::array<double, 2> copy_step = copies_at_once(burst);
    rounds["line_round_trip_ns"].push_back(line_round_trip_ns(cpus, 2000));
    if (one.size() != 1 || two.size() != 2) {
      state.SkipWithError("expected one block on one thread and two on two");
      return;
    }
    const double one_step = 0.5 * (one_step_0 + one_step_1);
    const double ceiling = one_step / copy_step[0] + one_step / copy_step[1];
    rounds["two_over_one"].push_back(one_step / two_step);
    rounds["two_copies_balanced"].push_back(ceiling);
    rounds["two_over_copies"].push_back(one_step / two_step / ceiling);
    rounds["one_step_us"].push_back(one_step);
    rounds["one_step_cpu_0_us"].push_back(one_step_0);
    rounds["one_step_cpu_1_us"].push_back(one_step_1);
    rounds["copy_step_cpu_0_us"].push_back(copy_step[0]);
    rounds["copy_step_cpu_1_us"].push_back(copy_step[1]);
    rounds["one_pair_loop_us"].push_back(one[0].pair_loop);
    rounds["one_finishing_us"].push_back(one[0].finishing);
    rounds["one_rest_us"].push_back(one_step_0 - one[0].pair_loop - one[0].finishing);
    rounds["two_step_us"].push_back(two_step);
    rounds["two_pair_loop_0_us"].push_back(two[0].pair_loop);
    rounds["two_pair_loop_1_us"].push_back(two[1].pair_loop);
    rounds["two_cross_pairs_1_us"].push_back(two[1].cross_pairs);
    rounds["two_finishing_0_us"].push_back(two[0].finishing);
    rounds["two_finishing_1_us"].push_back(two[1].finishing);
    rounds["two_rest_us"].push_back(two_step - std::max(two[0].pair_loop, two[1].pair_loop) -
                                    std::max(two[0].finishing, two[1].finishing));
  }
  omp_set_num_threads(threads_before);
  for (auto& [name, values] : rounds) {
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    state.counters[name] = values[values.size() / 2];
  }
  state.counters["cross_pairs"] = static_cast<double>(on_two.pair_scratch.cross_pair.size());
  state.counters["same_positions"] = alone[0].particles.position == on_two.particles.position &&
                                             alone[1].particles.position == on_two.particles.position
                                         ? 1.0
                                         : 0.0;
#else
  state.SkipWithError("built without OpenMP");
#endif
}
BENCHMARK(BM_TwoThreadsOverOne)->Arg(100)->Iterations(200)->Unit(benchmark::kMillisecond);

void BM_Coulomb(benchmark::State& state) { platen_compression(state, laws::friction_law_index<laws::Coulomb>); }
void BM_RateProcessSlider(benchmark::State& state) { platen_compression(state, laws::friction_law_index<laws::EyringSlider>); }
void BM_RateProcessPaper(benchmark::State& state) {
  platen_compression(state, laws::friction_law_index<laws::RateProcessPaper>);
}
void BM_RateAndState(benchmark::State& state) { platen_compression(state, laws::friction_law_index<laws::RateAndState>); }
// Hertz-Mindlin springs against BM_Coulomb's linear ones: the same law of friction, each on a
// packing compressed with its own springs.
void BM_HertzMindlin(benchmark::State& state) {
  platen_compression(state, laws::friction_law_index<laws::Coulomb>, Springs::hertz_mindlin);
}
// Rolling resistance (mu_r 0.1 at pairs, free at the walls) on BM_Coulomb's packing and law.
void BM_RollingResistance(benchmark::State& state) {
  platen_compression(state, laws::friction_law_index<laws::Coulomb>, Springs::linear,
                     laws::RollingLaws::index_of<laws::ElasticPlasticRolling>());
}
// The same with twisting resistance (mu_t 0.5) beside the rolling spring.
void BM_TwistingResistance(benchmark::State& state) {
  platen_compression(state, laws::friction_law_index<laws::Coulomb>, Springs::linear,
                     laws::RollingLaws::index_of<laws::ElasticPlasticTwisting>());
}
// BM_Coulomb's problem in a periodic cell: the same number of spheres and law, the cell's
// faces driven as the walls are (the branches to images, the affine drift, the cell's stress).
void BM_PeriodicCell(benchmark::State& state) {
  platen_compression(state, laws::friction_law_index<laws::Coulomb>, Springs::linear,
                     laws::RollingLaws::index_of<laws::NoRolling>(), true);
}
BENCHMARK(BM_Coulomb)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RateProcessSlider)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RateProcessPaper)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RateAndState)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_HertzMindlin)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RollingResistance)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_TwistingResistance)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PeriodicCell)->Arg(2000)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
