#pragma once
// What the CPU offers beyond the x86-64 baseline the library is compiled for, asked once at
// run time: the AVX2 paths of the skin classification and of the Condensation update are
// taken only when it is there (the same results as the baseline code, bit for bit).

namespace werkbank::perception::detail {

#if defined(__x86_64__) && defined(__GNUC__)
#define WERKBANK_HAVE_AVX2_PATHS 1
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#else
inline bool cpu_has_avx2() { return false; }
#endif

}  // namespace werkbank::perception::detail
