// 32-byte lane vectors (8 floats or 4 doubles, with their integer masks) and the two operations
// the vector kernels need beyond GCC's vector arithmetic, for the x86-64 baseline (SSE2: each
// operation on two 16-byte halves) and for AVX2. The camera's pheromone scan (camera_rows.inc)
// and the proximity rays (proximity_rays.inc) are each compiled once per namespace, so that a
// kernel built for AVX2 gives the bits of the baseline one. Internal to host/sim, x86-64 only.
#pragma once

#include <immintrin.h>

#include <cstdint>

namespace phormica::sim::simd {

typedef float F8 __attribute__((vector_size(32)));
typedef int32_t I8 __attribute__((vector_size(32)));
typedef double D4 __attribute__((vector_size(32)));
typedef int64_t M4 __attribute__((vector_size(32)));

// Whether the processor runs the AVX2 builds (checked once by each kernel's start-up choice).
inline bool avx2_available() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

namespace baseline {
inline void sqrt(F8& out, const F8& in) {
  __m128 h[2];
  __builtin_memcpy(h, &in, sizeof h);
  h[0] = _mm_sqrt_ps(h[0]), h[1] = _mm_sqrt_ps(h[1]);
  __builtin_memcpy(&out, h, sizeof h);
}
inline void sqrt(D4& out, const D4& in) {
  __m128d h[2];
  __builtin_memcpy(h, &in, sizeof h);
  h[0] = _mm_sqrt_pd(h[0]), h[1] = _mm_sqrt_pd(h[1]);
  __builtin_memcpy(&out, h, sizeof h);
}
// Whether any lane of a mask (I8 or M4: lanes all ones or all zeros) is set.
template <typename Mask>
inline bool any(const Mask& m) {
  static_assert(sizeof(Mask) == 32, "a 32-byte mask");
  __m128i h[2];
  __builtin_memcpy(h, &m, sizeof h);
  return _mm_movemask_epi8(_mm_or_si128(h[0], h[1])) != 0;
}
}  // namespace baseline

#pragma GCC push_options
#pragma GCC target("avx2")  // not "fma": no fused operations, the same roundings as baseline
namespace avx2 {
inline void sqrt(F8& out, const F8& in) {
  out = _mm256_sqrt_ps(in);
}
inline void sqrt(D4& out, const D4& in) {
  out = _mm256_sqrt_pd(in);
}
template <typename Mask>
inline bool any(const Mask& m) {
  static_assert(sizeof(Mask) == 32, "a 32-byte mask");
  __m256i v;
  __builtin_memcpy(&v, &m, sizeof v);
  return _mm256_movemask_epi8(v) != 0;
}
}  // namespace avx2
#pragma GCC pop_options

}  // namespace phormica::sim::simd
