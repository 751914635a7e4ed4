#include "creepdem/platform/avx2_records.hpp"

namespace creepdem {
namespace {
bool avx2_allowed = true;
}

bool avx2_available() {
#ifdef CREEPDEM_HAVE_AVX2_RECORDS
  static const bool cpu_has = __builtin_cpu_supports("avx2");
  return cpu_has && avx2_allowed;
#else
  return false;
#endif
}

void allow_avx2(bool allowed) { avx2_allowed = allowed; }

}  // namespace creepdem
