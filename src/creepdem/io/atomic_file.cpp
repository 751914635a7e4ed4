#include "creepdem/io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <sstream>
#include <stdexcept>

#include "creepdem/io/checksum.hpp"

namespace creepdem::io {

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), partial_(target_.string() + ".part"), stream_(partial_, std::ios::binary) {
  if (!stream_) throw std::runtime_error(fmt::format("cannot write '{}'", partial_.string()));
}

AtomicFile::AtomicFile(std::filesystem::path target, std::uint64_t bytes_kept, std::optional<std::uint32_t> kept_crc32)
    : target_(std::move(target)), partial_(target_.string() + ".part") {
  // A run that ended between renaming this file into place and removing its checkpoint: the
  // file goes back to being partial (its checksum below says whether it is the same).
  if (!std::filesystem::exists(partial_) && std::filesystem::exists(target_)) std::filesystem::rename(target_, partial_);
  std::error_code missing;
  const std::uintmax_t size = std::filesystem::file_size(partial_, missing);
  if (missing || size < bytes_kept)
    throw std::runtime_error(fmt::format("cannot go on with '{}': it holds {} bytes, the checkpoint counted {}",
                                         partial_.string(), missing ? 0 : size, bytes_kept));
  std::filesystem::resize_file(partial_, bytes_kept);
  {
    std::ifstream kept(partial_, std::ios::binary);
    std::string piece(std::size_t{1} << 20, '\0');
    while (kept.read(piece.data(), static_cast<std::streamsize>(piece.size())) || kept.gcount() > 0)
      crc_ = extend_crc32(crc_, piece.data(), static_cast<std::size_t>(kept.gcount()));
  }
  if (kept_crc32 && *kept_crc32 != crc_)
    throw std::runtime_error(fmt::format("cannot go on with '{}': its first {} bytes are not those the checkpoint "
                                         "counted (checksum {:08x}, expected {:08x}); the file was changed since",
                                         partial_.string(), bytes_kept, crc_, *kept_crc32));
  stream_.open(partial_, std::ios::binary | std::ios::app);
  if (!stream_) throw std::runtime_error(fmt::format("cannot write '{}'", partial_.string()));
}

void AtomicFile::write(std::string_view text) {
  stream_ << text;
  crc_ = extend_crc32(crc_, text);
}

std::uint64_t AtomicFile::flushed_size() {
  stream_.flush();
  if (!stream_) throw std::runtime_error(fmt::format("writing '{}' failed", partial_.string()));
  return static_cast<std::uint64_t>(stream_.tellp());
}

AtomicFile::~AtomicFile() {
  if (committed_ || keep_partial_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
}

namespace {

// Data and name on the disk itself, not only in the kernel's cache: a power loss after the
// rename then finds the whole file or the earlier one.
bool sync_path(const std::filesystem::path& path) {
  const int fd = open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool synced = fsync(fd) == 0;
  close(fd);
  return synced;
}

}  // namespace

void AtomicFile::commit() {
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || !sync_path(partial_)) throw std::runtime_error(fmt::format("writing '{}' failed", partial_.string()));
  std::filesystem::rename(partial_, target_);
  sync_path(target_.parent_path().empty() ? std::filesystem::path(".") : target_.parent_path());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile file(target);
  file.write(content);
  file.commit();
}

std::optional<std::string> read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

}  // namespace creepdem::io
