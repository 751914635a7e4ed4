#include "creepdem/contact/lane_copy.hpp"

#include "creepdem/platform/avx2_records.hpp"
#include "creepdem/platform/avx512_records.hpp"

namespace creepdem {

void copy_records_into_lanes_portable(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                   int fields, double* const out[4]) {
  for (int f = 0; f < fields; ++f)
    for (int c = 0; c < count; ++c) out[f][c] = base[stride * index[c] + static_cast<std::size_t>(f)];
}

namespace {

// The copy for one record shape, `width` records at a time by `copy_group(index + c, c)`, the
// rest by the portable loop: the stride and the fields known, so that the record addresses are
// shifts and adds, and the lanes' addresses stay in registers. Inlined into each instruction
// set's caller, whose target the group's intrinsics need.
template <int width, std::size_t stride, int fields, class CopyGroup>
[[gnu::always_inline]] inline void copy_by_groups(const double* base, const std::uint32_t* index, int count,
                                                  double* const out[4], CopyGroup copy_group) {
  int c = 0;
  for (; c + width <= count; c += width) copy_group(index + c, c);
  double* const rest[4] = {out[0] + c, out[1] + c, out[2] + c, fields == 4 ? out[3] + c : nullptr};
  copy_records_into_lanes_portable(base, stride, index + c, count - c, fields, rest);
}

// The record shapes the engine copies, each by `copy<stride, fields>`; any other by the portable loop.
template <class Copy>
[[gnu::always_inline]] inline void copy_by_shape(const double* base, std::size_t stride, const std::uint32_t* index,
                                                 int count, int fields, double* const out[4], Copy copy) {
  if (stride == 3 && fields == 3)  // a Vec3 array
    copy.template operator()<3, 3>();
  else if (stride == 6 && fields == 4)  // ContactState: shear force and slip
    copy.template operator()<6, 4>();
  else
    copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}

}  // namespace

#ifdef CREEPDEM_HAVE_AVX512_RECORDS
CREEPDEM_AVX512 void copy_records_into_lanes_avx512(const double* base, std::size_t stride, const std::uint32_t* index,
                                                  int count, int fields, double* const out[4]) {
  copy_by_shape(base, stride, index, count, fields, out, [&]<std::size_t s, int f>() CREEPDEM_AVX512 {
    copy_by_groups<8, s, f>(base, index, count, out, [&](const std::uint32_t* group, int c) CREEPDEM_AVX512 {
      const EightRecords records = load_eight_records<s, f>(base, group);
      _mm512_storeu_pd(out[0] + c, records.x);
      _mm512_storeu_pd(out[1] + c, records.y);
      _mm512_storeu_pd(out[2] + c, records.z);
      if constexpr (f == 4) _mm512_storeu_pd(out[3] + c, records.w);
    });
  });
}
#else
void copy_records_into_lanes_avx512(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                 int fields, double* const out[4]) {
  copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}
#endif

#ifdef CREEPDEM_HAVE_AVX2_RECORDS
CREEPDEM_AVX2 void copy_records_into_lanes_avx2(const double* base, std::size_t stride, const std::uint32_t* index,
                                                int count, int fields, double* const out[4]) {
  copy_by_shape(base, stride, index, count, fields, out, [&]<std::size_t s, int f>() CREEPDEM_AVX2 {
    copy_by_groups<4, s, f>(base, index, count, out, [&](const std::uint32_t* group, int c) CREEPDEM_AVX2 {
      const FourRecords records = load_four_records<s, f>(base, group);
      _mm256_storeu_pd(out[0] + c, records.x);
      _mm256_storeu_pd(out[1] + c, records.y);
      _mm256_storeu_pd(out[2] + c, records.z);
      if constexpr (f == 4) _mm256_storeu_pd(out[3] + c, records.w);
    });
  });
}
#else
void copy_records_into_lanes_avx2(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                  int fields, double* const out[4]) {
  copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}
#endif

void copy_records_into_lanes(const double* base, std::size_t stride, const std::uint32_t* index, int count, int fields,
                          double* const out[4]) {
  if (avx512_available())
    copy_records_into_lanes_avx512(base, stride, index, count, fields, out);
  else if (avx2_available())
    copy_records_into_lanes_avx2(base, stride, index, count, fields, out);
  else
    copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}

}  // namespace creepdem
