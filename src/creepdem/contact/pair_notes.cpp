#include "creepdem/contact/pair_notes.hpp"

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

}  // namespace creepdem
