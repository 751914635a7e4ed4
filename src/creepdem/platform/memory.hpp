#pragma once
// Bytes an array holds (its capacity), for reporting memory per sphere.
#include <cstddef>
#include <vector>

namespace creepdem {

template <typename T>
std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace creepdem
