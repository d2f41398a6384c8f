// Proximity rays and ground sensors (simulation.md section 1).
//
// Proximity: 8 rays in the floor plane from the ring of radius 0.036 m, at pi/16 + k pi/4 (ARGoS
// e-puck geometry), 0.05 m long, against wall rectangles and robot discs (the sensors sit 0.032 m
// above the ground, under the 0.1 m walls and within the 0.076 m bodies, so the plane is exact).
#include <algorithm>
#include <cmath>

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

void add_uniform_noise(const World::State& s, uint64_t stream_key, int robot, double range,
                       float* v, int count) {
  if (!s.noise || range <= 0) return;
  Rng rng(keyed_seed(stream_key, static_cast<uint32_t>(robot), static_cast<uint32_t>(s.t + 1)));
  for (int k = 0; k < count; ++k) {
    double noisy = v[k] + range * (2 * rng.uniform() - 1);
    v[k] = static_cast<float>(std::clamp(noisy, 0.0, 1.0));
  }
}

}  // namespace

double proximity_ray_angle(int k) {
  return M_PI / 16 + k * (M_PI / 4);
}

float proximity_reading(double d) {
  if (d > kProximityRangeM) return 0.0f;
  double v = 298.701 * d * d - 36.8961 * d + 1.08212;
  return static_cast<float>(std::clamp(v, 0.0, 1.0));
}

void proximity(const World::State& s, int i, bool needed, float out[rm41::kProximityCount]) {
  std::fill(out, out + rm41::kProximityCount, 0.0f);
  if (!needed) return;
  const uint16_t *gb, *ge;
  s.cm->walls_near(s.x[i], s.y[i], gb, ge);
  uint16_t walls[64];  // the grid cell's walls that a ray can actually reach
  int wall_count = 0;
  for (const uint16_t* w = gb; w != ge && wall_count < 64; ++w) {
    if (box_distance2(s.cm->walls[*w], s.x[i], s.y[i]) < kWallKeep2) {
      walls[wall_count++] = *w;
    }
  }
  const uint16_t *wb = walls, *we = walls + wall_count;
  int near[64];
  int near_count = 0;
  for (int q = s.nb_start[i]; q < s.nb_start[i + 1] && near_count < 64; ++q) {
    int j = s.nb[q];
    double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    if (dx * dx + dy * dy < kRayReachM * kRayReachM) near[near_count++] = j;
  }
  if (wb != we || near_count > 0) {
    const double c = s.hc[i], sn = s.hs[i];
    for (int k = 0; k < rm41::kProximityCount; ++k) {
      double ux = c * kRays.c[k] - sn * kRays.s[k], uy = sn * kRays.c[k] + c * kRays.s[k];
      double ox = s.x[i] + kProximityRingM * ux, oy = s.y[i] + kProximityRingM * uy;
      double best = kMiss;
      for (const uint16_t* w = wb; w != we; ++w) {
        best = std::min(best, ray_box(s.cm->walls[*w], ox, oy, ux, uy, kProximityRangeM));
      }
      for (int q = 0; q < near_count; ++q) {
        int j = near[q];
        best = std::min(best,
                        ray_disc(s.x[j], s.y[j], kBodyRadiusM, ox, oy, ux, uy, kProximityRangeM));
      }
      out[k] = proximity_reading(best);
    }
  }
  add_uniform_noise(s, s.key_proximity, i, s.cm->mission.noise.proximity_range, out,
                    rm41::kProximityCount);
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
