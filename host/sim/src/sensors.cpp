// Proximity rays and ground sensors (simulation.md section 1).
//
// Proximity: 8 rays in the floor plane from the ring of radius 0.036 m, at pi/16 + k pi/4 (ARGoS
// e-puck geometry), 0.05 m long, against wall rectangles and robot discs (the sensors sit 0.032 m
// above the ground, under the 0.1 m walls and within the 0.076 m bodies, so the plane is exact).
#include <algorithm>
#include <atomic>
#include <cmath>
#if defined(__x86_64__) && defined(__SSE2__)
#include "simd_lanes.h"
#endif

#include "phormica/sim/rng.h"
#include "world_state.h"

namespace phormica::sim {
namespace {

constexpr double kMiss = 1e9;
// Obstacles farther than this from a robot centre cannot reach its rays.
constexpr double kRayReachM = kProximityRingM + kProximityRangeM + kBodyRadiusM;

struct RayDirs {
  double c[rm41::kProximityCount], s[rm41::kProximityCount];
  RayDirs() {
    for (int k = 0; k < rm41::kProximityCount; ++k) {
      c[k] = std::cos(proximity_ray_angle(k)), s[k] = std::sin(proximity_ray_angle(k));
    }
  }
};
const RayDirs kRays;

// Distance along the ray o + t u (|u| = 1) to the rectangle, or kMiss beyond `range`.
double ray_box(const WallBox& b, double ox, double oy, double ux, double uy, double range) {
  double rx = ox - b.cx, ry = oy - b.cy;
  double l[2] = {rx * b.nx + ry * b.ny, rx * b.tx + ry * b.ty};
  double d[2] = {ux * b.nx + uy * b.ny, ux * b.tx + uy * b.ty};
  double h[2] = {b.hx, b.hy};
  // Common case: the origin in front of a long face (a robot by a wall). A ray leaving the face
  // misses; one meeting it within the face's length hits there (the slab test's answer too).
  if (std::fabs(l[0]) > h[0]) {
    if (l[0] * d[0] >= 0) return kMiss;
    double t = ((l[0] > 0 ? h[0] : -h[0]) - l[0]) / d[0];
    if (t > range) return kMiss;
    if (std::fabs(l[1] + t * d[1]) <= h[1]) return t;
  }
  double t0 = 0, t1 = range;
  for (int a = 0; a < 2; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (std::fabs(l[a]) > h[a]) return kMiss;
      continue;
    }
    double ta = (-h[a] - l[a]) / d[a], tb = (h[a] - l[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return kMiss;
  }
  return t0;
}

double ray_disc(double qx, double qy, double r, double ox, double oy, double ux, double uy,
                double range) {
  double mx = ox - qx, my = oy - qy;
  double b = mx * ux + my * uy, c = mx * mx + my * my - r * r;
  if (c <= 0) return 0;  // the ray starts inside the disc
  if (b > 0) return kMiss;
  double disc = b * b - c;
  if (disc < 0) return kMiss;
  double t = -b - std::sqrt(disc);
  return t <= range ? t : kMiss;
}

double box_distance2(const WallBox& w, double x, double y) {
  double dx = x - w.cx, dy = y - w.cy;
  double lx = std::fabs(dx * w.nx + dy * w.ny) - w.hx;
  double ly = std::fabs(dx * w.tx + dy * w.ty) - w.hy;
  double ox = std::max(lx, 0.0), oy = std::max(ly, 0.0);
  return ox * ox + oy * oy;
}

// Walls are kept for the rays when closer than this squared distance. A little beyond the
// rays' reach: a wall kept in vain is missed by every ray (a hit at exactly 0.05 m reads 0).
constexpr double kWallKeep2 =
    (kProximityRingM + kProximityRangeM) * (kProximityRingM + kProximityRangeM) * (1 + 1e-9);

float floor_value(const Mission& m, double x, double y) {
  float v = m.floor_value;
  for (const FloorPatch& p : m.floor) {
    bool in = p.shape == FloorPatch::Shape::kRect
                  ? p.rect.contains(x, y)
                  : (x - p.cx) * (x - p.cx) + (y - p.cy) * (y - p.cy) <= p.r * p.r;
    if (in) v = p.value;
  }
  return v;
}

// std::clamp(v, 0.0, 1.0), signed zeros and NaN included, without branches: noisy readings of 0
// and 1 fall on either side of the bounds at random, so a branch per value would be mispredicted
// half of the time (and the compiler keeps one for std::max with 0). maxsd(0, v) is 0 > v ? 0 : v
// and minsd(1, m) is 1 < m ? 1 : m, the very expressions of std::max(v, 0.0) and std::min(m, 1.0).
inline double clamp01(double v) {
#if defined(__x86_64__) && defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(1.0), _mm_max_sd(_mm_set_sd(0.0), _mm_set_sd(v))));
#else
  return std::min(std::max(v, 0.0), 1.0);
#endif
}

void add_uniform_noise(const World::State& s, uint64_t stream_key, int robot, double range,
                       float* v, int count) {
  if (!s.noise || range <= 0) return;
  Rng rng(keyed_seed(stream_key, static_cast<uint32_t>(robot), static_cast<uint32_t>(s.t + 1)));
  for (int k = 0; k < count; ++k) {
    double noisy = v[k] + range * (2 * rng.uniform() - 1);
    v[k] = static_cast<float>(clamp01(noisy));
  }
}

// The obstacles one robot's rays can reach, and its pose.
constexpr int kMaxRayWalls = 64, kMaxRayDiscs = 64;
struct RayScene {
  double x = 0, y = 0, c = 1, sn = 0;
  const WallBox* walls[kMaxRayWalls];
  double qx[kMaxRayDiscs], qy[kMaxRayDiscs];
  int wall_count = 0, disc_count = 0;
};

// The distance along each ray to the nearest obstacle, or kMiss: ray by ray (any target).
void rays_scalar(const RayScene& q, double out[rm41::kProximityCount]) {
  for (int k = 0; k < rm41::kProximityCount; ++k) {
    double ux = q.c * kRays.c[k] - q.sn * kRays.s[k], uy = q.sn * kRays.c[k] + q.c * kRays.s[k];
    double ox = q.x + kProximityRingM * ux, oy = q.y + kProximityRingM * uy;
    double best = kMiss;
    for (int w = 0; w < q.wall_count; ++w) {
      best = std::min(best, ray_box(*q.walls[w], ox, oy, ux, uy, kProximityRangeM));
    }
    for (int j = 0; j < q.disc_count; ++j) {
      best = std::min(best,
                      ray_disc(q.qx[j], q.qy[j], kBodyRadiusM, ox, oy, ux, uy, kProximityRangeM));
    }
    out[k] = best;
  }
}

using RaysFn = void (*)(const RayScene&, double*);

// The rays 4 at a time (proximity_rays.inc), for the baseline and for AVX2; both give the bits
// of rays_scalar.
#if defined(__x86_64__) && defined(__SSE2__)
static_assert(rm41::kProximityCount == 8, "two groups of 4 rays");
using simd::D4;
using simd::M4;

// |v| lane by lane.
#define PROXIMITY_ABS4(v) reinterpret_cast<D4>(reinterpret_cast<M4>(v) & kAbsMask4)

// The kernel once per build: PROXIMITY_SIMD names the simd_lanes.h namespace it runs on.
#define PROXIMITY_RAYS_NAME rays_baseline
#define PROXIMITY_SIMD simd::baseline
#include "proximity_rays.inc"
#undef PROXIMITY_RAYS_NAME
#undef PROXIMITY_SIMD

#pragma GCC push_options
#pragma GCC target("avx2")  // not "fma": no fused operations, the same roundings as baseline
#define PROXIMITY_RAYS_NAME rays_avx2
#define PROXIMITY_SIMD simd::avx2
#include "proximity_rays.inc"
#undef PROXIMITY_RAYS_NAME
#undef PROXIMITY_SIMD
#undef PROXIMITY_ABS4
#pragma GCC pop_options

RaysFn pick_rays(RayKernel k) {
  if (k == RayKernel::kScalar) return rays_scalar;
  if (k == RayKernel::kBaseline) return rays_baseline;
  return simd::avx2_available() ? rays_avx2 : rays_baseline;
}
#else
RaysFn pick_rays(RayKernel) {
  return rays_scalar;
}
#endif

// Chosen once at start-up (no initialisation guard on the sensors' path).
const RaysFn g_rays_best = pick_rays(RayKernel::kBest);
std::atomic<RaysFn> g_rays{g_rays_best};

}  // namespace

double proximity_ray_angle(int k) {
  return M_PI / 16 + k * (M_PI / 4);
}

float proximity_reading(double d) {
  const double v = clamp01(298.701 * d * d - 36.8961 * d + 1.08212);
#if defined(__x86_64__) && defined(__SSE2__)
  // Both outcomes computed, then masked: whether a ray hit is data (kMiss gives a large but
  // finite polynomial, discarded); the compiler keeps a branch for the plain expression.
  const __m128d keep = _mm_cmpngt_sd(_mm_set_sd(d), _mm_set_sd(kProximityRangeM));
  return static_cast<float>(_mm_cvtsd_f64(_mm_and_pd(keep, _mm_set_sd(v))));
#else
  return d > kProximityRangeM ? 0.0f : static_cast<float>(v);
#endif
}

void proximity(const World::State& s, int i, bool needed, float out[rm41::kProximityCount]) {
  std::fill(out, out + rm41::kProximityCount, 0.0f);
  if (!needed) return;
  const uint16_t *gb, *ge;
  s.cm->walls_near(s.x[i], s.y[i], gb, ge);
  RayScene q;
  for (const uint16_t* w = gb; w != ge && q.wall_count < kMaxRayWalls; ++w) {
    // Only the walls that a ray can actually reach.
    if (box_distance2(s.cm->walls[*w], s.x[i], s.y[i]) < kWallKeep2) {
      q.walls[q.wall_count++] = &s.cm->walls[*w];
    }
  }
  for (int k = s.nb_start[i]; k < s.nb_start[i + 1] && q.disc_count < kMaxRayDiscs; ++k) {
    int j = s.nb[k];
    double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    if (dx * dx + dy * dy < kRayReachM * kRayReachM) {
      q.qx[q.disc_count] = s.x[j];
      q.qy[q.disc_count++] = s.y[j];
    }
  }
  if (q.wall_count > 0 || q.disc_count > 0) {
    q.x = s.x[i], q.y = s.y[i], q.c = s.hc[i], q.sn = s.hs[i];
    double best[rm41::kProximityCount];
    g_rays.load(std::memory_order_relaxed)(q, best);
    for (int k = 0; k < rm41::kProximityCount; ++k) out[k] = proximity_reading(best[k]);
  }
  add_uniform_noise(s, s.key_proximity, i, s.cm->mission.noise.proximity_range, out,
                    rm41::kProximityCount);
}

bool set_ray_kernel(RayKernel kernel) {
  const RaysFn fn = pick_rays(kernel);
  g_rays.store(fn, std::memory_order_relaxed);
  return kernel == RayKernel::kBest || fn != g_rays_best;
}

void ground(const World::State& s, int i, float out[rm41::kGroundCount]) {
  const double c = s.hc[i], sn = s.hs[i];
  for (int k = 0; k < rm41::kGroundCount; ++k) {
    double wx = s.x[i] + c * kGroundSensorX[k] - sn * kGroundSensorY[k];
    double wy = s.y[i] + sn * kGroundSensorX[k] + c * kGroundSensorY[k];
    out[k] = floor_value(s.cm->mission, wx, wy);
  }
  add_uniform_noise(s, s.key_ground, i, s.cm->mission.noise.ground_range, out, rm41::kGroundCount);
}

}  // namespace phormica::sim
