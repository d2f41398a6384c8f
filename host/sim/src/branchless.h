// Branch-free min/max for the step loop's hot paths. The sensor noise clamps values that sit on
// the bounds about half of the time (a free proximity sensor reads 0 plus noise), where a
// compare-and-branch is mispredicted half of the time. These give exactly the values of
// `x < lo ? lo : x` and `hi < x ? hi : x` (std::clamp's tests), NaN and signed zeros included.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace phormica::sim {

// x < lo ? lo : x
inline double at_least(double x, double lo) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(lo), _mm_set_sd(x)));  // lo > x ? lo : x
#else
  return x < lo ? lo : x;
#endif
}

// hi < x ? hi : x
inline double at_most(double x, double hi) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(hi), _mm_set_sd(x)));  // hi < x ? hi : x
#else
  return hi < x ? hi : x;
#endif
}

// std::clamp(x, lo, hi) for lo <= hi.
inline double clamp_to(double x, double lo, double hi) {
  return at_most(at_least(x, lo), hi);
}

// static_cast<int>(std::floor(v)) and std::ceil(v) for |v| < 2^31, without a libm call or the
// long inline sequence baseline x86-64 needs for them.
inline int floor_int(double v) {
  const int i = static_cast<int>(v);  // truncates towards zero
  return i - static_cast<int>(v < i);
}
inline int ceil_int(double v) {
  const int i = static_cast<int>(v);
  return i + static_cast<int>(v > i);
}

}  // namespace phormica::sim
