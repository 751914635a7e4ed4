#include "creepdem/platform/avx512_records.hpp"

namespace creepdem {
namespace {
bool avx512_allowed = true;
}

bool avx512_available() {
#ifdef CREEPDEM_HAVE_AVX512_RECORDS
  static const bool cpu_has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return cpu_has && avx512_allowed;
#else
  return false;
#endif
}

void allow_avx512(bool allowed) { avx512_allowed = allowed; }

}  // namespace creepdem
