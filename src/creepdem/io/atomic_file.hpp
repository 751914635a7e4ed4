#pragma once
// Output files that are either complete or absent: written to NAME.part, renamed on commit.
#include <filesystem>
#include <fstream>
#include <string_view>

namespace creepdem::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // without commit() the partial file is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  void write(std::string_view text) { stream_ << text; }
  void flush() { stream_.flush(); }
  // Closes and renames into place; throws std::runtime_error if anything failed.
  void commit();

 private:
  std::filesystem::path target_, partial_;
  std::ofstream stream_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace creepdem::io
