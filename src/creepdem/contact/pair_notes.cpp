#include "creepdem/contact/pair_notes.hpp"

#include "creepdem/platform/avx2_records.hpp"
#include "creepdem/platform/avx512_records.hpp"

namespace creepdem {

#ifdef CREEPDEM_HAVE_AVX512_RECORDS
// g++ 12's "uninitialised" pass-through operand of the unmasked intrinsics: see avx512_records.hpp.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace {

// The eight lanes of `values` where `keep` is set, packed from its start, stored at `out`
// (whole: eight values, the lists have room). A compress into a register and a plain store:
// the compressing store is microcoded and slow on AMD's cores.
CREEPDEM_AVX512 inline void store_kept(std::uint32_t* out, __mmask8 keep, __m256i values) {
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(keep, values));
}
CREEPDEM_AVX512 inline void store_kept(double* out, __mmask8 keep, __m512d values) {
  _mm512_storeu_pd(out, _mm512_maskz_compress_pd(keep, values));
}

// round_to_integer(d / L) of eight branch components, as d (1/L) (geometry/periodic_cell.hpp).
CREEPDEM_AVX512 inline __m512d image_turns(__m512d d, double inverse_period) {
  const __m512d shifter = _mm512_set1_pd(6755399441055744.0);
  return _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(d, _mm512_set1_pd(inverse_period)), shifter), shifter);
}

// nearest_image of eight branch components, with the same operations.
CREEPDEM_AVX512 inline __m512d nearest_images(__m512d d, double period, double inverse_period) {
  return _mm512_sub_pd(d, _mm512_mul_pd(_mm512_set1_pd(period), image_turns(d, inverse_period)));
}

}  // namespace

CREEPDEM_AVX512 std::uint32_t note_pairs_by_eight_avx512(const Vec3* position, const double* radius,
                                                          const std::uint32_t* first, const std::uint32_t* partner,
                                                          std::uint32_t begin, std::uint32_t end,
                                                          std::uint32_t partner_end, int full, PairNotes& notes,
                                                          const FetchAhead* ahead, const PeriodicCell& cell) {
  const double* coordinates = &position[0].x;
  // The counts and the list's address in registers: stores through them could alias the struct.
  PairLanes& lanes = notes.lanes;
  std::uint32_t* const separated = notes.separated;
  int contacts = notes.contacts, separations = notes.separations;
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i partners_end = _mm256_set1_epi32(static_cast<int>(partner_end));
  const bool periodic = cell.periodic();
  std::uint32_t k = begin;
  for (; k + 8 <= end && contacts < full && separations < full; k += 8) {
    if (ahead != nullptr) {
#pragma GCC unroll 8
      for (std::uint32_t p = k; p < k + 8; ++p) fetch_pair_ahead(*ahead, partner, p);
    }
    const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(first + k));
    const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(partner + k));
    const __mmask8 own = _mm256_cmplt_epu32_mask(j, partners_end);  // not a cross pair
    // sphere_read_for, eight at a time: a cross pair's lane reads its row's sphere. Cross pairs
    // are rare (the rows that end a block), hence a branch, and the partners read in place otherwise.
    alignas(32) std::uint32_t read_at[8];
    const __m256i j_read = _mm256_mask_blend_epi32(own, i, j);
    const std::uint32_t* rows_j = partner + k;
    if (own != 0xFF) [[unlikely]] {
      _mm256_store_si256(reinterpret_cast<__m256i*>(read_at), j_read);
      rows_j = read_at;
    }
    const EightRecords at_i = load_eight_records<3, 3>(coordinates, first + k);
    const EightRecords at_j = load_eight_records<3, 3>(coordinates, rows_j);
    // branch = x_j - x_i; |branch|^2 summed x, y, z in order, as dot() does
    __m512d bx = _mm512_sub_pd(at_j.x, at_i.x), by = _mm512_sub_pd(at_j.y, at_i.y), bz = _mm512_sub_pd(at_j.z, at_i.z);
    if (periodic) {
      if (cell.tilt == 0.0) {  // as the tilted form at zero tilt (to the sign of a zero), sooner
        bx = nearest_images(bx, cell.period.x, cell.inverse_period.x);
        bz = nearest_images(bz, cell.period.z, cell.inverse_period.z);
      } else {  // PeriodicCell::nearest: the z turns first, which carry the tilt
        const __m512d turns_z = image_turns(bz, cell.inverse_period.z);
        bz = _mm512_sub_pd(bz, _mm512_mul_pd(_mm512_set1_pd(cell.period.z), turns_z));
        bx = nearest_images(_mm512_sub_pd(bx, _mm512_mul_pd(_mm512_set1_pd(cell.tilt), turns_z)), cell.period.x,
                            cell.inverse_period.x);
      }
      by = nearest_images(by, cell.period.y, cell.inverse_period.y);
    }
    const __m512d distance_squared =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(bx, bx), _mm512_mul_pd(by, by)), _mm512_mul_pd(bz, bz));
    const __m512d radius_i = _mm512_i32gather_pd(i, radius, 8), radius_j = _mm512_i32gather_pd(j_read, radius, 8);
    const __m512d touch = _mm512_add_pd(radius_i, radius_j);
    // in contact = !(|branch|^2 >= touch^2): not greater or equal, true if unordered (NaN)
    const __mmask8 touching = _mm512_cmp_pd_mask(distance_squared, _mm512_mul_pd(touch, touch), _CMP_NGE_UQ);
    const __mmask8 in_contact = touching & own;
    const __mmask8 apart = static_cast<__mmask8>(~touching & own);
    const __m256i pair = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane);
    store_kept(lanes.pair + contacts, in_contact, pair);
    store_kept(lanes.first + contacts, in_contact, i);
    store_kept(lanes.second + contacts, in_contact, j);
    store_kept(lanes.branch_x + contacts, in_contact, bx);
    store_kept(lanes.branch_y + contacts, in_contact, by);
    store_kept(lanes.branch_z + contacts, in_contact, bz);
    store_kept(lanes.radius_first + contacts, in_contact, radius_i);
    store_kept(lanes.radius_second + contacts, in_contact, radius_j);
    store_kept(separated + separations, apart, pair);
    contacts += __builtin_popcount(in_contact);
    separations += __builtin_popcount(apart);
  }
  notes.contacts = contacts;
  notes.separations = separations;
  return k;
}
#pragma GCC diagnostic pop
#else
std::uint32_t note_pairs_by_eight_avx512(const Vec3*, const double*, const std::uint32_t*, const std::uint32_t*,
                                         std::uint32_t begin, std::uint32_t, std::uint32_t, int, PairNotes&,
                                         const FetchAhead*, const PeriodicCell&) {
  return begin;  // never called: avx512_available() is false
}
#endif

#ifdef CREEPDEM_HAVE_AVX2_RECORDS
namespace {

// For each set of kept lanes among four (a 4-bit mask), the 32-bit lanes that pack them from
// the start: of four doubles (two words each), and of four words. AVX2 has no compress.
struct KeptLanes {
  alignas(32) std::int32_t doubles[16][8];
  alignas(32) std::int32_t words[16][8];
};
constexpr KeptLanes kept_lanes = [] {
  KeptLanes kept{};
  for (int mask = 0; mask < 16; ++mask)
    for (int lane = 0, to = 0; lane < 4; ++lane)
      if ((mask >> lane) & 1) {
        kept.doubles[mask][2 * to] = 2 * lane;
        kept.doubles[mask][2 * to + 1] = 2 * lane + 1;
        kept.words[mask][to++] = lane;
      }
  return kept;
}();

// The four lanes of `values` where `keep` is set, packed from its start, stored at `out`
// (whole: four values, the lists have room).
CREEPDEM_AVX2 inline void store_kept(std::uint32_t* out, int keep, __m128i values) {
  const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(kept_lanes.words[keep]));
  const __m256i packed = _mm256_permutevar8x32_epi32(_mm256_zextsi128_si256(values), order);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(packed));
}
CREEPDEM_AVX2 inline void store_kept(double* out, int keep, __m256d values) {
  const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(kept_lanes.doubles[keep]));
  _mm256_storeu_pd(out, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(values), order)));
}

// image_turns and nearest_images of four branch components, as the AVX-512 ones.
CREEPDEM_AVX2 inline __m256d image_turns(__m256d d, double inverse_period) {
  const __m256d shifter = _mm256_set1_pd(6755399441055744.0);
  return _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(d, _mm256_set1_pd(inverse_period)), shifter), shifter);
}
CREEPDEM_AVX2 inline __m256d nearest_images(__m256d d, double period, double inverse_period) {
  return _mm256_sub_pd(d, _mm256_mul_pd(_mm256_set1_pd(period), image_turns(d, inverse_period)));
}

}  // namespace

CREEPDEM_AVX2 std::uint32_t note_pairs_by_four_avx2(const Vec3* position, const double* radius,
                                                     const std::uint32_t* first, const std::uint32_t* partner,
                                                     std::uint32_t begin, std::uint32_t end,
                                                     std::uint32_t partner_end, int full, PairNotes& notes,
                                                     const FetchAhead* ahead, const PeriodicCell& cell) {
  const double* coordinates = &position[0].x;
  PairLanes& lanes = notes.lanes;
  std::uint32_t* const separated = notes.separated;
  int contacts = notes.contacts, separations = notes.separations;
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  // Unsigned j < partner_end as a signed comparison, both shifted by 2^31.
  const __m128i sign = _mm_set1_epi32(static_cast<int>(0x80000000u));
  const __m128i partners_end = _mm_xor_si128(_mm_set1_epi32(static_cast<int>(partner_end)), sign);
  const bool periodic = cell.periodic();
  std::uint32_t k = begin;
  for (; k + 4 <= end && contacts < full && separations < full; k += 4) {
    if (ahead != nullptr) {
#pragma GCC unroll 4
      for (std::uint32_t p = k; p < k + 4; ++p) fetch_pair_ahead(*ahead, partner, p);
    }
    const __m128i i = _mm_loadu_si128(reinterpret_cast<const __m128i*>(first + k));
    const __m128i j = _mm_loadu_si128(reinterpret_cast<const __m128i*>(partner + k));
    const __m128i own_lanes = _mm_cmpgt_epi32(partners_end, _mm_xor_si128(j, sign));  // not a cross pair
    const int own = _mm_movemask_ps(_mm_castsi128_ps(own_lanes));
    // sphere_read_for, four at a time (see the AVX-512 form)
    alignas(16) std::uint32_t read_at[4];
    const __m128i j_read = _mm_blendv_epi8(i, j, own_lanes);
    const std::uint32_t* rows_j = partner + k;
    if (own != 0xF) [[unlikely]] {
      _mm_store_si128(reinterpret_cast<__m128i*>(read_at), j_read);
      rows_j = read_at;
    }
    const FourRecords at_i = load_four_records<3, 3>(coordinates, first + k);
    const FourRecords at_j = load_four_records<3, 3>(coordinates, rows_j);
    __m256d bx = _mm256_sub_pd(at_j.x, at_i.x), by = _mm256_sub_pd(at_j.y, at_i.y), bz = _mm256_sub_pd(at_j.z, at_i.z);
    if (periodic) {
      if (cell.tilt == 0.0) {
        bx = nearest_images(bx, cell.period.x, cell.inverse_period.x);
        bz = nearest_images(bz, cell.period.z, cell.inverse_period.z);
      } else {
        const __m256d turns_z = image_turns(bz, cell.inverse_period.z);
        bz = _mm256_sub_pd(bz, _mm256_mul_pd(_mm256_set1_pd(cell.period.z), turns_z));
        bx = nearest_images(_mm256_sub_pd(bx, _mm256_mul_pd(_mm256_set1_pd(cell.tilt), turns_z)), cell.period.x,
                            cell.inverse_period.x);
      }
      by = nearest_images(by, cell.period.y, cell.inverse_period.y);
    }
    const __m256d distance_squared =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bx, bx), _mm256_mul_pd(by, by)), _mm256_mul_pd(bz, bz));
    const std::uint32_t* rows_i = first + k;
    const __m256d radius_i = _mm256_setr_pd(radius[rows_i[0]], radius[rows_i[1]], radius[rows_i[2]], radius[rows_i[3]]);
    const __m256d radius_j = _mm256_setr_pd(radius[rows_j[0]], radius[rows_j[1]], radius[rows_j[2]], radius[rows_j[3]]);
    const __m256d touch = _mm256_add_pd(radius_i, radius_j);
    const int touching =
        _mm256_movemask_pd(_mm256_cmp_pd(distance_squared, _mm256_mul_pd(touch, touch), _CMP_NGE_UQ));
    const int in_contact = touching & own;
    const int apart = ~touching & own;
    const __m128i pair = _mm_add_epi32(_mm_set1_epi32(static_cast<int>(k)), lane);
    store_kept(lanes.pair + contacts, in_contact, pair);
    store_kept(lanes.first + contacts, in_contact, i);
    store_kept(lanes.second + contacts, in_contact, j);
    store_kept(lanes.branch_x + contacts, in_contact, bx);
    store_kept(lanes.branch_y + contacts, in_contact, by);
    store_kept(lanes.branch_z + contacts, in_contact, bz);
    store_kept(lanes.radius_first + contacts, in_contact, radius_i);
    store_kept(lanes.radius_second + contacts, in_contact, radius_j);
    store_kept(separated + separations, apart, pair);
    contacts += __builtin_popcount(static_cast<unsigned>(in_contact));
    separations += __builtin_popcount(static_cast<unsigned>(apart));
  }
  notes.contacts = contacts;
  notes.separations = separations;
  return k;
}
#else
std::uint32_t note_pairs_by_four_avx2(const Vec3*, const double*, const std::uint32_t*, const std::uint32_t*,
                                      std::uint32_t begin, std::uint32_t, std::uint32_t, int, PairNotes&,
                                      const FetchAhead*, const PeriodicCell&) {
  return begin;  // never called: avx2_available() is false
}
#endif

VectorPairTest vector_pair_test() {
  if (avx512_available()) return {note_pairs_by_eight_avx512, 8};
  if (avx2_available()) return {note_pairs_by_four_avx2, 4};
  return {nullptr, 1};
}

}  // namespace creepdem
