#pragma once
// CRC-32 (zlib's) of bytes, to be extended piece by piece: checkpoints and the partial files
// they count carry one, so that a damaged or altered file is refused instead of resumed.
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <string_view>

namespace creepdem::io {

inline std::uint32_t extend_crc32(std::uint32_t crc, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const Bytef*>(data);
  while (size > 0) {  // zlib takes a uInt length: pieces of at most 1 GiB
    const std::size_t piece = std::min<std::size_t>(size, std::size_t{1} << 30);
    crc = static_cast<std::uint32_t>(crc32(crc, bytes, static_cast<uInt>(piece)));
    bytes += piece;
    size -= piece;
  }
  return crc;
}

inline std::uint32_t extend_crc32(std::uint32_t crc, std::string_view text) {
  return extend_crc32(crc, text.data(), text.size());
}

}  // namespace creepdem::io
