#pragma once
// Exact binary records for checkpoints: values as their bytes (doubles round-trip bit for bit,
// which text would need 17 digits and care for), vectors and strings with their lengths.
// Read back on the machine that wrote them (same byte order and type sizes; the file's header
// says so and is checked).
#include <fmt/format.h>

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "creepdem/io/checksum.hpp"

namespace creepdem::io {

template <typename T>
concept BinaryRecord = std::is_trivially_copyable_v<T>;

// Writes straight into a stream (a checkpoint of 200,000 spheres is ~60 MB: no copy in memory).
class BinaryWriter {
 public:
  explicit BinaryWriter(std::ostream& out) : out_(out) {}
  template <BinaryRecord T>
  void value(const T& v) {
    bytes(&v, sizeof(T));
  }
  template <BinaryRecord T>
  void vector(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(T));
  }
  void text(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  // CRC-32 of everything written so far.
  std::uint32_t checksum() const { return crc_; }

 private:
  void bytes(const void* data, std::size_t n) {
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
    crc_ = extend_crc32(crc_, data, n);
  }
  std::ostream& out_;
  std::uint32_t crc_ = 0;
};

// Reads what a BinaryWriter wrote, in the same order, from a stream of `size` bytes; throws
// std::runtime_error naming the source and the record when the bytes run out or a length
// cannot be right.
class BinaryReader {
 public:
  BinaryReader(std::istream& in, std::uint64_t size, std::string source)
      : in_(in), size_(size), source_(std::move(source)) {}

  template <BinaryRecord T>
  T value(std::string_view what) {
    T v;
    take(&v, sizeof(T), what);
    return v;
  }
  // A record an older format wrote shorter: its first `bytes` bytes, the rest as T{} has them.
  template <BinaryRecord T>
  T prefix(std::size_t bytes, std::string_view what) {
    T v{};
    if (bytes > sizeof(T)) fail(what);
    take(&v, bytes, what);
    return v;
  }
  template <BinaryRecord T>
  std::vector<T> vector(std::string_view what) {
    const auto count = value<std::uint64_t>(what);
    if (count > (size_ - at_) / sizeof(T)) fail(what);
    std::vector<T> v(static_cast<std::size_t>(count));
    take(v.data(), v.size() * sizeof(T), what);
    return v;
  }
  std::string text(std::string_view what) {
    const auto count = value<std::uint64_t>(what);
    if (count > size_ - at_) fail(what);
    std::string s(static_cast<std::size_t>(count), '\0');
    take(s.data(), s.size(), what);
    return s;
  }
  bool at_end() const { return at_ == size_; }
  // CRC-32 of everything read so far.
  std::uint32_t checksum() const { return crc_; }
  const std::string& source() const { return source_; }

 private:
  void take(void* data, std::size_t n, std::string_view what) {
    if (n > size_ - at_ || !in_.read(static_cast<char*>(data), static_cast<std::streamsize>(n))) fail(what);
    at_ += n;
    crc_ = extend_crc32(crc_, data, n);
  }
  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(
        fmt::format("checkpoint '{}': ends or is damaged at byte {} (reading {})", source_, at_, what));
  }

  std::istream& in_;
  std::uint64_t size_;
  std::string source_;
  std::uint64_t at_ = 0;
  std::uint32_t crc_ = 0;
};

}  // namespace creepdem::io
