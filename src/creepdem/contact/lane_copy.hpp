#pragma once
// Data read by index, copied side by side into lanes: lane c of out[f] is field f of record
// index[c], where a record is `stride` doubles (a sphere's Vec3, a pair's ContactState). The
// contact kinematics then read contiguous lanes instead of gathering each quantity by index:
// 25 gather instructions a set of 8 contacts, on which the lanes waited.
//
// With AVX-512 the copy loads each record's first 3 or 4 doubles whole and transposes 8 records into
// lanes in registers (12 shuffles for 32 values), with AVX2 4 records (8 shuffles for 16);
// elsewhere it is a plain loop. All copy values, so the results are the same bits whichever runs.
#include <cstddef>
#include <cstdint>

#include "creepdem/geometry/vec3.hpp"

namespace creepdem {

// Lanes of one Vec3 quantity: x, y and z of `size` contacts.
template <int size>
struct Vec3Lanes {
  double x[size], y[size], z[size];

  [[gnu::always_inline]] Vec3 at(int c) const { return {x[c], y[c], z[c]}; }
};

// out[f][c] = base[stride * index[c] + f] for c < count and f < fields (3 or 4). Picks the
// AVX-512 copy where the CPU has it, else the AVX2 one (decided once).
void copy_records_into_lanes(const double* base, std::size_t stride, const std::uint32_t* index, int count, int fields,
                          double* const out[4]);

// The three forms, named for the test that checks that they agree.
void copy_records_into_lanes_portable(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                   int fields, double* const out[4]);
void copy_records_into_lanes_avx512(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                 int fields, double* const out[4]);
void copy_records_into_lanes_avx2(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                  int fields, double* const out[4]);

// lanes[c] = array[index[c]].
template <int size>
void copy_into_lanes(const Vec3* array, const std::uint32_t* index, int count, Vec3Lanes<size>& lanes) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  double* const out[4] = {lanes.x, lanes.y, lanes.z, nullptr};
  copy_records_into_lanes(&array[0].x, 3, index, count, 3, out);
}

}  // namespace creepdem
