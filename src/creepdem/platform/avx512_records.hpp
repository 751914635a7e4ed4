#pragma once
// AVX-512 helpers of the lane copies (lane_copy.cpp, pair_notes.cpp): eight records (a sphere's fixed-stride data) read by
// index, transposed so that each register holds one field of all eight. Only for functions
// compiled with CREEPDEM_AVX512 and called where avx512_available() says so.
#include <cstddef>
#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define CREEPDEM_HAVE_AVX512_RECORDS 1
#define CREEPDEM_AVX512 __attribute__((target("avx512f,avx512vl")))
#endif

namespace creepdem {

// Whether the AVX-512 paths run: the CPU has AVX-512 F and VL (asked once) and they are allowed.
bool avx512_available();
// Tests turn them off to run the portable paths on any CPU, and check both give the same bits.
void allow_avx512(bool allowed);

#ifdef CREEPDEM_HAVE_AVX512_RECORDS
// g++ 12 warns of the "uninitialised" pass-through operand that its own headers give the
// unmasked intrinsics (_mm512_undefined_pd); the instructions read no such value.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

// One field of eight records, x (fields 0-2) and w (field 3, if the records have it).
struct EightRecords {
  __m512d x, y, z, w;
};

// Records index[0..7] of `stride` doubles from `base`, their first `fields` (3 or 4) doubles
// transposed. Each record is a masked load of just its fields, so that nothing past a record's
// fields (past the array's end) is touched; records r and r + 4 share a register, then
// interleaving and permuting put each field of the eight in one register.
template <std::size_t stride, int fields>
CREEPDEM_AVX512 inline EightRecords load_eight_records(const double* base, const std::uint32_t* index) {
  static_assert(fields == 3 || fields == 4);
  constexpr auto mask = static_cast<__mmask8>((1u << fields) - 1u);
  const auto two_records = [base, index](int r) CREEPDEM_AVX512 {  // [record r | record r + 4]
    const __m256d low = _mm256_maskz_loadu_pd(mask, base + stride * index[r]);
    const __m256d high = _mm256_maskz_loadu_pd(mask, base + stride * index[r + 4]);
    return _mm512_insertf64x4(_mm512_castpd256_pd512(low), high, 1);
  };
  const __m512d a0 = two_records(0), a1 = two_records(1), a2 = two_records(2), a3 = two_records(3);
  const __m512d b0 = _mm512_unpacklo_pd(a0, a1);  // [x0 x1 z0 z1 | x4 x5 z4 z5]
  const __m512d b1 = _mm512_unpackhi_pd(a0, a1);  // [y0 y1 w0 w1 | y4 y5 w4 w5]
  const __m512d b2 = _mm512_unpacklo_pd(a2, a3);  // [x2 x3 z2 z3 | x6 x7 z6 z7]
  const __m512d b3 = _mm512_unpackhi_pd(a2, a3);  // [y2 y3 w2 w3 | y6 y7 w6 w7]
  // Positions 0-7 in the first operand, 8-15 in the second.
  const __m512i even = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);  // x of b0, b2; y of b1, b3
  const __m512i odd = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);  // z of b0, b2; w of b1, b3
  EightRecords records;
  records.x = _mm512_permutex2var_pd(b0, even, b2);
  records.y = _mm512_permutex2var_pd(b1, even, b3);
  records.z = _mm512_permutex2var_pd(b0, odd, b2);
  records.w = fields == 4 ? _mm512_permutex2var_pd(b1, odd, b3) : _mm512_setzero_pd();
  return records;
}

#pragma GCC diagnostic pop
#endif

}  // namespace creepdem
