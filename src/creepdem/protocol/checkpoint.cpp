#include "creepdem/protocol/checkpoint.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstddef>
#include <fstream>
#include <stdexcept>

#include "creepdem/io/atomic_file.hpp"
#include "creepdem/io/binary_stream.hpp"
#include "creepdem/io/system_state.hpp"

namespace creepdem {
namespace {

constexpr std::string_view magic = "creepdem checkpoint\n";
// Raise it whenever a saved record or their order changes: an older file is then refused.
// Format 8 added the shear strain's rate windows (a stage's progress and outcome), format 7 a
// periodic cell's tilt (and the shear fields appended to the measurements and the strain
// reference), format 6 the rolling moments, format 5 the checksums; formats 7 to 4 are still
// read. Files that say format 7 come in two layouts, with and without the shear windows (both
// were written as 7): the reader tries the one with them first.
constexpr std::uint32_t format_version = 8;
constexpr std::uint32_t unchecked_format_version = 4;
constexpr std::uint32_t first_checked_format_version = 5;
constexpr std::uint32_t first_tilted_format_version = 7;
constexpr std::uint32_t first_shear_window_format_version = 8;
// Before format 7 the two records ended where their shear fields begin.
constexpr std::size_t untilted_measurement_bytes = offsetof(Measurement, shear_strain);
constexpr std::size_t untilted_reference_bytes = offsetof(StrainReference, tilt);

// The layout the raw records assume: a file from a machine or build that differs here is refused.
struct Layout {
  std::uint32_t version = format_version;
  std::uint32_t little_endian = std::endian::native == std::endian::little;
  std::uint32_t sizes[6] = {sizeof(double), sizeof(long), sizeof(Vec3), sizeof(ContactState), sizeof(Measurement),
                            sizeof(Walls)};
  bool operator==(const Layout&) const = default;
  bool readable() const {
    Layout same_machine = *this;
    same_machine.version = format_version;
    if (version < first_tilted_format_version) same_machine.sizes[4] = sizeof(Measurement);
    const bool measurements_fit =
        version >= first_tilted_format_version || sizes[4] == untilted_measurement_bytes;
    return same_machine == Layout{} && measurements_fit && version >= unchecked_format_version &&
           version <= format_version;
  }
};

// The records whose size the format decides, read as that format wrote them.
struct FormatReader {
  io::BinaryReader& in;
  std::uint32_t version;
  bool shear_windows = version >= first_shear_window_format_version;

  Measurement measurement(std::string_view what) const {
    return version >= first_tilted_format_version ? in.value<Measurement>(what)
                                                  : in.prefix<Measurement>(untilted_measurement_bytes, what);
  }
  StrainReference reference(std::string_view what) const {
    return version >= first_tilted_format_version ? in.value<StrainReference>(what)
                                                  : in.prefix<StrainReference>(untilted_reference_bytes, what);
  }
};

static_assert(io::BinaryRecord<Measurement> && io::BinaryRecord<StrainReference> &&
              io::BinaryRecord<analysis::RateSample> && io::BinaryRecord<AutoAcceleration::State>);

void write_outcome(io::BinaryWriter& out, const StageReport& report) {
  out.text(report.name);
  out.value(report.outcome.end);
  out.value(report.outcome.first);
  out.value(report.outcome.last);
  out.value(report.outcome.steps);
  out.value(report.outcome.duration);
  out.value(report.outcome.physical_duration);
  out.value(report.outcome.final_rate_time_scale);
  out.vector(report.outcome.rates);
  out.vector(report.outcome.shear_rates);
  out.value(report.outcome.creep_in_shear);
}

StageReport read_outcome(io::BinaryReader& in, FormatReader records) {
  StageReport r;
  r.name = in.text("stage name");
  r.outcome.end = in.value<StageEnd>("stage end");
  r.outcome.first = records.measurement("stage's first measurement");
  r.outcome.last = records.measurement("stage's last measurement");
  r.outcome.steps = in.value<long>("stage steps");
  r.outcome.duration = in.value<double>("stage duration");
  r.outcome.physical_duration = in.value<double>("stage physical duration");
  r.outcome.final_rate_time_scale = in.value<double>("stage final rate time scale");
  r.outcome.rates = in.vector<analysis::RateSample>("stage creep rates");
  if (records.shear_windows) {
    r.outcome.shear_rates = in.vector<analysis::RateSample>("stage shear creep rates");
    r.outcome.creep_in_shear = in.value<bool>("stage creep strain");
  }
  return r;
}

void write_rate_state(io::BinaryWriter& out, const analysis::LogTimeRate::State& rate) {
  out.value(rate.next_end);
  out.value(rate.window_start_time);
  out.value(rate.window_start_strain);
  out.value(rate.window_start_simulated_time);
  out.value(rate.started);
  out.value(rate.minimum_rate);
  out.vector(rate.samples);
}

analysis::LogTimeRate::State read_rate_state(io::BinaryReader& in) {
  analysis::LogTimeRate::State rate;
  rate.next_end = in.value<double>("creep rate window end");
  rate.window_start_time = in.value<double>("creep rate window start");
  rate.window_start_strain = in.value<double>("creep rate window strain");
  rate.window_start_simulated_time = in.value<double>("creep rate window simulated start");
  rate.started = in.value<bool>("creep rate started");
  rate.minimum_rate = in.value<double>("creep rate minimum");
  rate.samples = in.vector<analysis::RateSample>("creep rate samples");
  return rate;
}

void write_stage_progress(io::BinaryWriter& out, const StageProgress& p) {
  out.value(p.step);
  out.value(p.start_time);
  out.value(p.target_stress);
  out.value(p.first);
  write_rate_state(out, p.rate);
  out.value(p.physical_time);
  out.value(p.acceleration);
  write_rate_state(out, p.shear_rate);
}

StageProgress read_stage_progress(io::BinaryReader& in, FormatReader records) {
  StageProgress p;
  p.step = in.value<long>("stage step");
  p.start_time = in.value<double>("stage start time");
  p.target_stress = in.value<std::array<double, 3>>("stage targets");
  p.first = records.measurement("stage's first measurement");
  p.rate = read_rate_state(in);
  p.physical_time = in.value<double>("stage physical time");
  p.acceleration = in.value<AutoAcceleration::State>("stage acceleration");
  if (records.shear_windows) p.shear_rate = read_rate_state(in);
  return p;
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& output_directory) {
  return output_directory / "checkpoint.bin";
}

void write_checkpoint(const std::filesystem::path& file, const RunProgress& run, const System& system) {
  io::AtomicFile written(file);
  io::BinaryWriter out(written.stream());
  out.text(magic);
  out.value(Layout{});
  out.text(run.scenario_toml);
  out.value(static_cast<std::uint64_t>(run.stage));
  write_stage_progress(out, run.within_stage);
  out.value(run.reference);
  out.value(run.previous_row.has_value());
  out.value(run.previous_row.value_or(Measurement{}));
  out.value(static_cast<std::uint64_t>(run.finished.size()));
  for (const StageReport& r : run.finished) write_outcome(out, r);
  out.value(run.timeseries_bytes);
  out.value(run.creep_rates_bytes);
  out.value(run.timeseries_crc32.value_or(0));
  out.value(run.creep_rates_crc32.value_or(0));
  out.text(run.log);
  out.vector(run.snapshot_times);
  write_system_state(out, system);
  const std::uint32_t content = out.checksum();
  out.value(content);
  written.commit();
}

namespace {

// The content after the header, in `layout`'s format (with or without the shear windows).
void read_content(io::BinaryReader& in, const std::filesystem::path& file, const Layout& found, bool shear_windows,
                  RunProgress& run, System& system) {
  run.scenario_toml = in.text("scenario");
  run.stage = static_cast<std::size_t>(in.value<std::uint64_t>("stage"));
  const FormatReader records{in, found.version, shear_windows};
  run.within_stage = read_stage_progress(in, records);
  run.reference = records.reference("strain reference");
  const bool has_previous = in.value<bool>("previous row flag");
  const auto previous = records.measurement("previous row");
  run.previous_row = has_previous ? std::optional<Measurement>(previous) : std::nullopt;
  const auto finished = in.value<std::uint64_t>("finished stages");
  if (finished != run.stage)
    throw std::runtime_error(
        fmt::format("checkpoint '{}': {} stages finished before stage {}", file.string(), finished, run.stage));
  run.finished.clear();
  for (std::uint64_t k = 0; k < finished; ++k) run.finished.push_back(read_outcome(in, records));
  run.timeseries_bytes = in.value<std::uint64_t>("timeseries length");
  run.creep_rates_bytes = in.value<std::uint64_t>("creep rates length");
  const bool checked = found.version >= first_checked_format_version;
  run.timeseries_crc32 = run.creep_rates_crc32 = std::nullopt;
  if (checked) {
    run.timeseries_crc32 = in.value<std::uint32_t>("timeseries checksum");
    run.creep_rates_crc32 = in.value<std::uint32_t>("creep rates checksum");
  }
  run.log = in.text("run log");
  run.snapshot_times = in.vector<double>("snapshot times");
  read_system_state(in, system, {.rolling = found.version >= 6, .tilt = found.version >= first_tilted_format_version});
  if (checked) {
    const std::uint32_t content = in.checksum();
    if (in.value<std::uint32_t>("checksum") != content)
      throw std::runtime_error(fmt::format("checkpoint '{}' is damaged: its CRC-32 does not match its content; "
                                           "start the run afresh (without --resume) or restore the file",
                                           file.string()));
  }
  if (!in.at_end()) throw std::runtime_error(fmt::format("checkpoint '{}': bytes past its end", file.string()));
}

// The file opened at its start (its size for the reader), or why there is none.
std::ifstream opened(const std::filesystem::path& file, std::uintmax_t& size) {
  std::ifstream stream(file, std::ios::binary);
  std::error_code no_size;
  size = std::filesystem::file_size(file, no_size);
  if (!stream || no_size)
    throw std::runtime_error(fmt::format("no checkpoint '{}' to resume from (a run writes one every "
                                         "output.checkpoint_every_steps steps, and removes it when it ends)",
                                         file.string()));
  return stream;
}

Layout layout_of(io::BinaryReader& in, const std::filesystem::path& file) {
  if (in.text("its header") != magic) throw std::runtime_error(fmt::format("'{}' is not a creepdem checkpoint", file.string()));
  return in.value<Layout>("its layout");
}

// The file read from its start in one layout: its format's, or format 7 without the shear windows.
void read_file(const std::filesystem::path& file, bool shear_windows_if_seven, RunProgress& run, System& system) {
  std::uintmax_t size = 0;
  std::ifstream stream = opened(file, size);
  io::BinaryReader in(stream, size, file.string());
  const Layout found = layout_of(in, file);
  if (!found.readable())
    throw std::runtime_error(fmt::format("checkpoint '{}' was written by another version of creepdem or another "
                                         "kind of machine (format {}, this build reads {})",
                                         file.string(), found.version, format_version));
  if (system.periodic && found.version < first_tilted_format_version)
    throw std::runtime_error(fmt::format("checkpoint '{}' of a periodic cell was written in format {}, before the "
                                         "cell's shear columns of timeseries.csv: start the run afresh (without "
                                         "--resume)",
                                         file.string(), found.version));
  const bool shear_windows =
      found.version >= first_shear_window_format_version || (found.version == 7 && shear_windows_if_seven);
  read_content(in, file, found, shear_windows, run, system);
}

bool says_format_seven(const std::filesystem::path& file) {
  try {
    std::uintmax_t size = 0;
    std::ifstream stream = opened(file, size);
    io::BinaryReader in(stream, size, file.string());
    return layout_of(in, file).version == 7;
  } catch (const std::runtime_error&) {
    return false;  // read_file says what is wrong
  }
}

}  // namespace

void read_checkpoint(const std::filesystem::path& file, RunProgress& run, System& system) {
  if (!says_format_seven(file)) return read_file(file, true, run, system);
  // Into copies, so that a layout that does not fit leaves nothing half-read.
  RunProgress with_windows = run;
  System with_windows_system = system;
  try {
    read_file(file, true, with_windows, with_windows_system);
  } catch (const std::runtime_error&) {
    read_file(file, false, run, system);
    return;
  }
  run = std::move(with_windows);
  system = std::move(with_windows_system);
}

}  // namespace creepdem
