#pragma once
// Exact binary records for checkpoints: values as their bytes (doubles round-trip bit for bit,
// which text would need 17 digits and care for), vectors and strings with their lengths.
// Read back on the machine that wrote them (same byte order and type sizes; the file's header
// says so and is checked).
#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace creepdem::io {

template <typename T>
concept BinaryRecord = std::is_trivially_copyable_v<T>;

class BinaryWriter {
 public:
  template <BinaryRecord T>
  void value(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <BinaryRecord T>
  void vector(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what a BinaryWriter wrote, in the same order; throws std::runtime_error naming the
// source and the record when the bytes run out or a length cannot be right.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}

  template <BinaryRecord T>
  T value(std::string_view what) {
    T v;
    std::memcpy(&v, take(sizeof(T), what), sizeof(T));
    return v;
  }
  template <BinaryRecord T>
  std::vector<T> vector(std::string_view what) {
    const auto count = value<std::uint64_t>(what);
    if (count > (bytes_.size() - at_) / sizeof(T)) fail(what);
    std::vector<T> v(static_cast<std::size_t>(count));
    std::memcpy(v.data(), take(v.size() * sizeof(T), what), v.size() * sizeof(T));
    return v;
  }
  std::string text(std::string_view what) {
    const auto count = value<std::uint64_t>(what);
    if (count > bytes_.size() - at_) fail(what);
    return std::string(take(static_cast<std::size_t>(count), what), static_cast<std::size_t>(count));
  }
  bool at_end() const { return at_ == bytes_.size(); }
  const std::string& source() const { return source_; }

 private:
  const char* take(std::size_t n, std::string_view what) {
    if (n > bytes_.size() - at_) fail(what);
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(
        fmt::format("checkpoint '{}': ends or is damaged at byte {} (reading {})", source_, at_, what));
  }

  std::string_view bytes_;
  std::string source_;
  std::size_t at_ = 0;
};

}  // namespace creepdem::io
