#pragma once
// Output files that are either complete or absent: written to NAME.part, renamed on commit;
// and whole files read back.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

namespace creepdem::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  // Goes on with the NAME.part a stopped run left, cut back to its first `bytes_kept` bytes
  // (what a checkpoint counted); throws std::runtime_error if it is missing or shorter, or if
  // those bytes do not have the checksum `kept_crc32` (where the checkpoint recorded one).
  AtomicFile(std::filesystem::path target, std::uint64_t bytes_kept, std::optional<std::uint32_t> kept_crc32);
  ~AtomicFile();  // without commit() or keep_partial() the partial file is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  void write(std::string_view text);
  void flush() { stream_.flush(); }
  // Flushes and returns the bytes written so far (for a checkpoint).
  std::uint64_t flushed_size();
  // CRC-32 of the file's bytes so far (those kept on going on included) written with write().
  std::uint32_t checksum() const { return crc_; }
  // Leaves NAME.part in place when destroyed uncommitted, for a resumed run to go on with.
  void keep_partial() { keep_partial_ = true; }
  // Closes and renames into place; throws std::runtime_error if anything failed.
  void commit();

 private:
  std::filesystem::path target_, partial_;
  std::ofstream stream_;
  bool committed_ = false;
  bool keep_partial_ = false;
  std::uint32_t crc_ = 0;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// A whole file's bytes; nothing if it cannot be opened.
std::optional<std::string> read_whole_file(const std::filesystem::path& file);

}  // namespace creepdem::io
