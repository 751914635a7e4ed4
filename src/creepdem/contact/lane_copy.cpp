#include "creepdem/contact/lane_copy.hpp"

#include "creepdem/platform/avx512_records.hpp"

namespace creepdem {

void copy_records_into_lanes_portable(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                   int fields, double* const out[4]) {
  for (int f = 0; f < fields; ++f)
    for (int c = 0; c < count; ++c) out[f][c] = base[stride * index[c] + static_cast<std::size_t>(f)];
}

#ifdef CREEPDEM_HAVE_AVX512_RECORDS
// The copy for one record shape: the stride and the fields known, so that the record addresses are
// shifts and adds, and the lanes' addresses stay in registers.
template <std::size_t stride, int fields>
CREEPDEM_AVX512 void copy_records_avx512(const double* base, const std::uint32_t* index, int count,
                                       double* const out[4]) {
  double* const x = out[0];
  double* const y = out[1];
  double* const z = out[2];
  double* const w = out[3];
  int c = 0;
  for (; c + 8 <= count; c += 8) {
    const EightRecords records = load_eight_records<stride, fields>(base, index + c);
    _mm512_storeu_pd(x + c, records.x);
    _mm512_storeu_pd(y + c, records.y);
    _mm512_storeu_pd(z + c, records.z);
    if constexpr (fields == 4) _mm512_storeu_pd(w + c, records.w);
  }
  double* const rest[4] = {x + c, y + c, z + c, fields == 4 ? w + c : nullptr};
  copy_records_into_lanes_portable(base, stride, index + c, count - c, fields, rest);
}

CREEPDEM_AVX512 void copy_records_into_lanes_avx512(const double* base, std::size_t stride, const std::uint32_t* index,
                                                  int count, int fields, double* const out[4]) {
  if (stride == 3 && fields == 3)
    copy_records_avx512<3, 3>(base, index, count, out);
  else if (stride == 6 && fields == 4)
    copy_records_avx512<6, 4>(base, index, count, out);
  else
    copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}

#else
void copy_records_into_lanes_avx512(const double* base, std::size_t stride, const std::uint32_t* index, int count,
                                 int fields, double* const out[4]) {
  copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}
#endif

void copy_records_into_lanes(const double* base, std::size_t stride, const std::uint32_t* index, int count, int fields,
                          double* const out[4]) {
  if (avx512_available())
    copy_records_into_lanes_avx512(base, stride, index, count, fields, out);
  else
    copy_records_into_lanes_portable(base, stride, index, count, fields, out);
}

}  // namespace creepdem
