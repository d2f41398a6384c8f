// Ziggurat for N(0, 1): 128 layers of equal area v under f(x) = exp(-x^2 / 2), the bottom one
// being the rectangle [0, r] x [0, f(r)] plus the tail beyond r. Constants r and v for 128
// layers from Marsaglia and Tsang, "The Ziggurat Method for Generating Random Variables" (2000).
#include <cmath>
#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "phormica/sim/rng.h"

namespace phormica::sim {
namespace {

constexpr int kLayers = 128;
constexpr double kR = 3.442619855899;
constexpr double kV = 9.91256303526217e-3;

double f(double x) {
  return std::exp(-0.5 * x * x);
}

// edge[i]: right edge of layer i (edge[0] is the bottom layer's virtual width v / f(r), so that
// a uniform x in [0, edge[0]) lands in the tail with the right probability); edge[kLayers] = 0.
// height[i] = f(edge[i]).
struct Tables {
  double edge[kLayers + 1];
  double height[kLayers + 1];
  Tables() {
    edge[0] = kV / f(kR);
    edge[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i) {
      double y = f(edge[i]) + kV / edge[i];
      edge[i + 1] = y >= 1.0 ? 0.0 : std::sqrt(-2.0 * std::log(y));
    }
    edge[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) height[i] = f(edge[i]);
    height[0] = 0.0;
  }
};

const Tables& tables() {
  static const Tables t;  // immutable after construction (thread-safe initialisation)
  return t;
}

// -x when negative, else x: the sign bit flipped by the random bit rather than by a branch that
// would be mispredicted half of the time (the same bits as negative ? -x : x, zero included). The
// mask is made from the random bits, known early, and meets x in the vector unit.
double with_sign(double x, bool negative) {
#if defined(__x86_64__) && defined(__SSE2__)
  const __m128d sign = _mm_castsi128_pd(
      _mm_cvtsi64_si128(static_cast<long long>(static_cast<uint64_t>(negative) << 63)));
  return _mm_cvtsd_f64(_mm_xor_pd(_mm_set_sd(x), sign));
#else
  return negative ? -x : x;
#endif
}

}  // namespace

double Rng::normal() {
  const Tables& t = tables();
  for (;;) {
    uint64_t bits = next();
    int layer = static_cast<int>(bits & (kLayers - 1));
    bool negative = (bits >> 7) & 1;
    double u = static_cast<double>(static_cast<int64_t>(bits >> 11)) * 0x1.0p-53;  // as uniform()
    double x = u * t.edge[layer];
    if (x < t.edge[layer + 1]) return with_sign(x, negative);
    if (layer == 0) {
      // Tail beyond r (Marsaglia 1964): x = r + e1 / r with e2 >= (e1 / r)^2 / 2 ... accepted.
      double a, b;
      do {
        a = -std::log(1.0 - uniform()) / kR;
        b = -std::log(1.0 - uniform());
      } while (b + b < a * a);
      return negative ? -(kR + a) : (kR + a);
    }
    double y = t.height[layer] + uniform() * (t.height[layer + 1] - t.height[layer]);
    if (y < f(x)) return negative ? -x : x;
  }
}

}  // namespace phormica::sim
