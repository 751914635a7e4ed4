#pragma once
// AVX2 helper of the lane copy (lane_copy.cpp) on CPUs without AVX-512: four records (a
// sphere's or a pair's fixed-stride data) read by index, transposed so that each register holds
// one field of all four. Only for functions compiled with CREEPDEM_AVX2 and called where
// avx2_available() says so.
#include <cstddef>
#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define CREEPDEM_HAVE_AVX2_RECORDS 1
#define CREEPDEM_AVX2 __attribute__((target("avx2")))
#endif

namespace creepdem {

// Whether the AVX2 paths run: the CPU has AVX2 (asked once) and they are allowed.
bool avx2_available();
// Tests turn them off to run the portable paths on any CPU, and check both give the same bits.
void allow_avx2(bool allowed);

#ifdef CREEPDEM_HAVE_AVX2_RECORDS
// One field of four records, x (fields 0-2) and w (field 3, if the records have it).
struct FourRecords {
  __m256d x, y, z, w;
};

// Records index[0..3] of `stride` doubles from `base`, their first `fields` (3 or 4) doubles
// transposed. A record of three is read as two and one, so that nothing past its fields (past
// the array's end) is touched; pairs of records are interleaved, then their halves swapped.
template <std::size_t stride, int fields>
CREEPDEM_AVX2 inline FourRecords load_four_records(const double* base, const std::uint32_t* index) {
  static_assert(fields == 3 || fields == 4);
  const auto record = [base, index](int r) CREEPDEM_AVX2 {
    const double* at = base + stride * index[r];
    if constexpr (fields == 4) return _mm256_loadu_pd(at);
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(at)), _mm_load_sd(at + 2), 1);
  };
  const __m256d a0 = record(0), a1 = record(1), a2 = record(2), a3 = record(3);
  const __m256d b0 = _mm256_unpacklo_pd(a0, a1);  // [x0 x1 z0 z1]
  const __m256d b1 = _mm256_unpackhi_pd(a0, a1);  // [y0 y1 w0 w1]
  const __m256d b2 = _mm256_unpacklo_pd(a2, a3);  // [x2 x3 z2 z3]
  const __m256d b3 = _mm256_unpackhi_pd(a2, a3);  // [y2 y3 w2 w3]
  FourRecords records;
  records.x = _mm256_permute2f128_pd(b0, b2, 0x20);  // low halves of both
  records.y = _mm256_permute2f128_pd(b1, b3, 0x20);
  records.z = _mm256_permute2f128_pd(b0, b2, 0x31);  // high halves of both
  records.w = fields == 4 ? _mm256_permute2f128_pd(b1, b3, 0x31) : _mm256_setzero_pd();
  return records;
}
#endif

}  // namespace creepdem
