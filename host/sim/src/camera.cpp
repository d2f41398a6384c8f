// The omnidirectional camera (simulation.md section 1; habanero-modules.md section 1).
//
// Occlusion geometry: the camera is a point 0.122 m above the robot centre. A target (a floor
// cell at z = 0, an LED at z = 0.067 m) is hidden when the 3D segment camera -> target meets
// another robot (a solid cylinder, radius 0.035 m, height 0.076 m) or a wall block (a box 0.1 m
// high). The part of the segment low enough to meet a cylinder of height h starts at
// t0 = (H - h) / (H - z_target) (t = 0 at the camera, 1 at the target), so the 3D test is the 2D
// test of the segment [t0, 1] against the robot's disc; the same with the wall height for walls.
// The observing robot's own body never hides anything.
//
// Fast path (camera_summary): per colour the RM 4.1 summary straight from the world, as the
// vector sum of polar(1 / (d_cm + 1), bearing) over blobs in 4.5..30 cm; the bearing's unit
// vector is the target's offset over its distance, so no atan2 per blob. Pheromone cells are
// found through the per-row bit masks, so an empty floor costs a few word tests per row.
// Blob path (camera_blobs): the full blob list of the camera square, for logs and replay.
// Both share the offset, distance and visibility code, so they agree on which blobs count.
#include <algorithm>
#include <atomic>
#include <cmath>
#if defined(__x86_64__) && defined(__SSE2__)
#include "simd_lanes.h"
#endif

#include "world_state.h"

namespace phormica::sim {
namespace {

constexpr float kRadius = static_cast<float>(kBodyRadiusM);
constexpr float kRadius2 = kRadius * kRadius;
constexpr double kFloorT0 = (kCameraHeightM - kBodyHeightM) / kCameraHeightM;
constexpr double kNarrowHalfAngle = 0.26;  // habanero-modules.md
const float kTanNarrow = static_cast<float>(std::tan(kNarrowHalfAngle));
const double kCosNarrow = std::cos(kNarrowHalfAngle), kSinNarrow = std::sin(kNarrowHalfAngle);
constexpr int kMagenta = static_cast<int>(rm41::Colour::kMagenta);
constexpr int kMaxOccluders = 1024;
// Squared distances that are surely outside 4.5..30 cm (kept loose so that the exact test on
// d_cm, shared with the blob path, decides every case near the bounds).
constexpr float kInnerSkip2 = 0.0020f;  // (0.0447 m)^2
constexpr float kOuterSkip2 = 0.0902f;  // (0.3003 m)^2

struct Occluders {
  float ux[kMaxOccluders], uy[kMaxOccluders];
  int count = 0;
};

// The floor shadow of a robot (the points whose ray meets its body) is the convex hull of its
// disc and of its top disc projected from the camera: centre k u, radius k r, with
// k = H / (H - h) = 2.652. Rows outside its y extent cannot be hidden by it.
constexpr float kShadowScale = static_cast<float>(kCameraHeightM / (kCameraHeightM - kBodyHeightM));

struct Shadows {
  float x0[kMaxOccluders], x1[kMaxOccluders], y0[kMaxOccluders], y1[kMaxOccluders];
};

void extent(float u, float& lo, float& hi) {
  const float margin = 1e-4f;  // float rounding of the extents; only ever widens them
  float a = u - kRadius, b = kShadowScale * (u - kRadius);
  float c = u + kRadius, d = kShadowScale * (u + kRadius);
  lo = std::min(a, b) - margin;
  hi = std::max(c, d) + margin;
}

// The shadows of o's occluders; up to the next multiple of 4, empty y extents that reach no row.
void shadows_of(const Occluders& o, Shadows& out) {
  int k = 0;
  for (; k < o.count; ++k) {
    extent(o.ux[k], out.x0[k], out.x1[k]);
    extent(o.uy[k], out.y0[k], out.y1[k]);
  }
  for (; k % 4 != 0 && k < kMaxOccluders; ++k) {
    out.x0[k] = out.y0[k] = 1e30f;
    out.x1[k] = out.y1[k] = -1e30f;
  }
}

// Whether any occluder's disc meets the 2D segment [t0 v, v] (v = target - camera).
bool hidden_by_robots(const Occluders& o, float vx, float vy, float d2, float t0) {
  for (int k = 0; k < o.count; ++k) {
    float ux = o.ux[k], uy = o.uy[k];
    float dot = ux * vx + uy * vy;
    if (dot <= 0) continue;  // behind the camera: the segment moves away from it
    float ex, ey;
    if (dot <= t0 * d2) {
      ex = t0 * vx - ux, ey = t0 * vy - uy;
    } else if (dot >= d2) {
      ex = vx - ux, ey = vy - uy;
    } else {
      float cross = ux * vy - uy * vx;
      if (cross * cross < kRadius2 * d2) return true;
      continue;
    }
    if (ex * ex + ey * ey < kRadius2) return true;
  }
  return false;
}

// 2D segment p + t (q - p), t in [0, 1], against a wall rectangle.
bool segment_hits_box(const WallBox& b, double px, double py, double qx, double qy) {
  double rx = px - b.cx, ry = py - b.cy, dx = qx - px, dy = qy - py;
  double l[2] = {rx * b.nx + ry * b.ny, rx * b.tx + ry * b.ty};
  double d[2] = {dx * b.nx + dy * b.ny, dx * b.tx + dy * b.ty};
  double h[2] = {b.hx, b.hy};
  double t0 = 0, t1 = 1;
  for (int a = 0; a < 2; ++a) {
    if (std::fabs(d[a]) < 1e-15) {
      if (std::fabs(l[a]) > h[a]) return false;
      continue;
    }
    double ta = (-h[a] - l[a]) / d[a], tb = (h[a] - l[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

bool hidden_by_wall(const WallBox& w, double cx, double cy, double tx, double ty, double tz) {
  double tw = kCameraHeightM > w.height ? (kCameraHeightM - w.height) / (kCameraHeightM - tz) : 0;
  if (tw >= 1) return false;
  return segment_hits_box(w, cx + tw * (tx - cx), cy + tw * (ty - cy), tx, ty);
}

// Walls: in an arena without interior walls a target inside the outer ring is seen from
// anywhere inside; otherwise test the walls that can be in the way.
bool hidden_by_walls(const CompiledMission& m, double cx, double cy, double tx, double ty,
                     double tz, bool inside, int own_block) {
  if (inside) {
    for (int w : m.interior_walls) {
      if (w != own_block && hidden_by_wall(m.walls[w], cx, cy, tx, ty, tz)) return true;
    }
    return false;
  }
  for (size_t w = 0; w < m.walls.size(); ++w) {
    if (static_cast<int>(w) != own_block && hidden_by_wall(m.walls[w], cx, cy, tx, ty, tz)) {
      return true;
    }
  }
  return false;
}

void gather_occluders(const World::State& s, int i, bool all, Occluders& o) {
  o.count = 0;
  if (all) {
    for (int j = 0; j < s.n && o.count < kMaxOccluders; ++j) {
      if (j == i) continue;
      o.ux[o.count] = static_cast<float>(s.x[j] - s.x[i]);
      o.uy[o.count++] = static_cast<float>(s.y[j] - s.y[i]);
    }
    return;
  }
  for (int q = s.nb_start[i]; q < s.nb_start[i + 1] && o.count < kMaxOccluders; ++q) {
    int j = s.nb[q];
    o.ux[o.count] = static_cast<float>(s.x[j] - s.x[i]);
    o.uy[o.count++] = static_cast<float>(s.y[j] - s.y[i]);
  }
}

struct Acc {
  float ox = 0, oy = 0, nx = 0, ny = 0;  // omni in the world frame, narrow in the robot frame
  uint16_t n_omni = 0, n_narrow = 0;
};

// What to compute for one colour: the sums (and counts) of the omni and / or narrow window, and
// whether a blob exists in either; presence-only scans stop at the first blob that answers.
struct Mode {
  bool sums_omni, sums_narrow, omni, narrow;  // omni, narrow: presence
  bool sums() const { return sums_omni || sums_narrow; }
  bool done(const Acc& a) const {
    return !sums() && (!omni || a.n_omni > 0) && (!narrow || a.n_narrow > 0);
  }
  // Nothing asked of the omni window: blobs outside the narrow one can be skipped before the
  // costly tests.
  bool narrow_only() const { return !sums_omni && !omni; }
  bool needs_narrow() const { return sums_narrow || narrow; }
};

inline bool in_narrow(float dx, float dy, float c, float s) {
  float xr = dx * c + dy * s, yr = dy * c - dx * s;
  return xr > 0 && std::fabs(yr) <= kTanNarrow * xr;
}

inline void accumulate(Acc& a, float dx, float dy, float d, float dcm, float c, float s) {
  float w = 1.0f / ((dcm + 1.0f) * d);
  a.ox += w * dx, a.oy += w * dy;
  ++a.n_omni;
  float xr = dx * c + dy * s, yr = dy * c - dx * s;
  if (xr > 0 && std::fabs(yr) <= kTanNarrow * xr) {
    a.nx += w * xr, a.ny += w * yr;
    ++a.n_narrow;
  }
}

// A window without sums asked reads no sums and a count of 0 or 1 (presence) or 0.
void finish(const Acc& a, const Mode& mode, float c, float s, rm41::ColourSummary& out) {
  out = rm41::ColourSummary{};
  if (mode.sums_omni) {
    out.sum_omni = rm41::Vec2{a.ox * c + a.oy * s, a.oy * c - a.ox * s};
    out.count_omni = a.n_omni;
  } else {
    out.count_omni = mode.omni && a.n_omni > 0;
  }
  if (mode.sums_narrow) {
    out.sum_narrow = rm41::Vec2{a.nx, a.ny};
    out.count_narrow = a.n_narrow;
  } else {
    out.count_narrow = mode.narrow && a.n_narrow > 0;
  }
}

inline bool in_range(float dcm) {
  return dcm >= static_cast<float>(rm41::kBlobMinDistanceCm) &&
         dcm <= static_cast<float>(rm41::kBlobMaxDistanceCm);
}

void summarise_leds(const World::State& s, int i, int colour, const Occluders& occ, float c,
                    float sn, const Mode& mode, Acc& a) {
  const LitLeds& lit = s.lit;
  for (int k = lit.start[colour]; k < lit.start[colour + 1] && !mode.done(a); ++k) {
    float dx = static_cast<float>(lit.x[k] - s.x[i]), dy = static_cast<float>(lit.y[k] - s.y[i]);
    if (mode.narrow_only() && !in_narrow(dx, dy, c, sn)) continue;
    float d2 = dx * dx + dy * dy;
    if (d2 < kInnerSkip2 || d2 > kOuterSkip2) continue;
    float d = std::sqrt(d2), dcm = d * 100.0f;
    if (!in_range(dcm)) continue;
    float t0 = static_cast<float>((kCameraHeightM - kBodyHeightM) / (kCameraHeightM - lit.z[k]));
    if (hidden_by_robots(occ, dx, dy, d2, t0)) continue;
    if (!s.cm->convex &&
        hidden_by_walls(*s.cm, s.x[i], s.y[i], lit.x[k], lit.y[k], lit.z[k], true, lit.block[k])) {
      continue;
    }
    accumulate(a, dx, dy, d, dcm, c, sn);
  }
}

// The camera's window on the pheromone grid: cells within 0.30 m (+1 mm) on both axes.
struct Window {
  int c0, c1, r0, r1;
  bool empty() const { return c0 > c1 || r0 > r1; }
};

Window window(const World::State& s, int i) {
  const PheromoneGrid& g = s.cm->grid;
  const double reach = rm41::kBlobMaxDistanceCm / 100.0 + 1e-3;
  return Window{std::max(0, ceil_int((s.x[i] - reach - g.x0_m) / g.spacing_m)),
                std::min(g.cols - 1, floor_int((s.x[i] + reach - g.x0_m) / g.spacing_m)),
                std::max(0, ceil_int((s.y[i] - reach - g.y0_m) / g.spacing_m)),
                std::min(g.rows - 1, floor_int((s.y[i] + reach - g.y0_m) / g.spacing_m))};
}

// The part of window `win` that can hold cells of robot i's narrow window: the bounding box of the
// sector within 0.30 m and 0.26 rad of the heading, widened by 1 mm (float rounding in the narrow
// and range tests is below 1e-6 m here). Cells outside it fail the narrow test or the range test,
// so they can be skipped when nothing is asked of the omni window.
Window narrow_part(const World::State& s, int i, const Window& win) {
  const PheromoneGrid& g = s.cm->grid;
  const double reach = rm41::kBlobMaxDistanceCm / 100.0, margin = 1e-3;
  const double c = s.hc[i], sn = s.hs[i];
  const double ca = kCosNarrow, sa = kSinNarrow;
  // The sector's corners: the camera and the ends of its two edges.
  const double ax = reach * (c * ca + sn * sa), ay = reach * (sn * ca - c * sa);  // heading - 0.26
  const double bx = reach * (c * ca - sn * sa), by = reach * (sn * ca + c * sa);  // heading + 0.26
  double x0 = std::min({0.0, ax, bx}), x1 = std::max({0.0, ax, bx});
  double y0 = std::min({0.0, ay, by}), y1 = std::max({0.0, ay, by});
  // The arc reaches an axis direction when that direction lies within 0.26 rad of the heading.
  const double within = ca - 1e-9;
  if (c >= within) x1 = reach;
  if (-c >= within) x0 = -reach;
  if (sn >= within) y1 = reach;
  if (-sn >= within) y0 = -reach;
  const double x = s.x[i], y = s.y[i];
  return Window{std::max(win.c0, ceil_int((x + x0 - margin - g.x0_m) / g.spacing_m)),
                std::min(win.c1, floor_int((x + x1 + margin - g.x0_m) / g.spacing_m)),
                std::max(win.r0, ceil_int((y + y0 - margin - g.y0_m) / g.spacing_m)),
                std::min(win.r1, floor_int((y + y1 + margin - g.y0_m) / g.spacing_m))};
}

// Every visible pheromone cell of the window within 4.5..30 cm of robot i, one set bit at a time
// (any arena).
void summarise_cells_sparse(const World::State& s, int i, const Window& win, const Occluders& occ,
                            float c, float sn, const Mode& mode, Acc& a) {
  const CompiledMission& m = *s.cm;
  const PheromoneGrid& g = m.grid;
  const float t0 = static_cast<float>(kFloorT0);
  const int w0 = win.c0 / 64, w1 = win.c1 / 64;
  for (int r = win.r0; r <= win.r1 && !mode.done(a); ++r) {
    const uint64_t* mask = &s.phe.mask[static_cast<size_t>(r) * m.words_per_row];
    float dy = static_cast<float>(m.cell_y[r] - s.y[i]);
    for (int w = w0; w <= w1; ++w) {
      uint64_t bits = mask[w];
      if (w == w0) bits &= ~uint64_t{0} << (win.c0 % 64);
      if (w == w1 && win.c1 % 64 != 63) bits &= (uint64_t{1} << (win.c1 % 64 + 1)) - 1;
      while (bits) {
        int col = w * 64 + __builtin_ctzll(bits);
        bits &= bits - 1;
        float dx = static_cast<float>(m.cell_x[col] - s.x[i]);
        float d2 = dx * dx + dy * dy;
        if (d2 < kInnerSkip2 || d2 > kOuterSkip2) continue;
        if (mode.narrow_only() && !in_narrow(dx, dy, c, sn)) continue;
        float d = std::sqrt(d2), dcm = d * 100.0f;
        if (!in_range(dcm)) continue;
        if (occ.count > 0 && hidden_by_robots(occ, dx, dy, d2, t0)) continue;
        bool inside = m.cell_inside[static_cast<size_t>(r) * g.cols + col];
        if ((!inside || !m.convex) &&
            hidden_by_walls(m, s.x[i], s.y[i], m.cell_x[col], m.cell_y[r], 0.0, inside, -1)) {
          continue;
        }
        accumulate(a, dx, dy, d, dcm, c, sn);
        if (mode.done(a)) return;
      }
    }
  }
}

// Dense variant for arenas without interior walls (x86-64, where SSE2 is part of the ABI): 8
// neighbouring cells of a row at a time (camera_rows.inc). Each lane does exactly the scalar
// arithmetic of the sparse variant (same range, occlusion and weight expressions, IEEE sqrt and
// division, no contraction), so both agree on which cells count; the sums are kept per lane
// (lane = column offset mod 8 in the window) and added in lane order at the end. The AVX2 build
// of the kernel is taken when the processor has it; it gives the same bits as the baseline one.
// A robot with more than 64 occluders in reach (none in the shipped missions) takes the sparse
// variant.
#if defined(__x86_64__) && defined(__SSE2__)
constexpr int kMaxWindowCols = 64;
constexpr int kMaxDenseOccluders = 64;  // one bit set per row
constexpr int kLanes = 8;

using simd::F8;
using simd::I8;

struct Lanes8 {
  F8 ox, oy, nx, ny;
  I8 no, nn;
};

// The window rows that hold cells to scan: their window bits, offset dy from the camera and the
// occluders whose floor shadow reaches them (row_occluders).
constexpr int kMaxWindowRows = 64;
struct DenseRows {
  uint64_t bits[kMaxWindowRows], near[kMaxWindowRows];
  float dy[kMaxWindowRows];
  int row[kMaxWindowRows];  // grid row
  int count;
};

// Bits [c0, c0 + n) of a row's mask words (n <= 64).
inline uint64_t window_bits(const uint64_t* words, int words_per_row, int c0, int n) {
  const int wi = c0 / 64, sh = c0 % 64;
  uint64_t v = words[wi] >> sh;
  if (sh != 0 && wi + 1 < words_per_row) v |= words[wi + 1] << (64 - sh);
  return n < 64 ? v & ((uint64_t{1} << n) - 1) : v;
}

// The kernel once per build: CAMERA_SIMD names the simd_lanes.h namespace it runs on.
#define CAMERA_ROWS_NAME rows_baseline
#define CAMERA_SIMD simd::baseline
#include "camera_rows.inc"
#undef CAMERA_ROWS_NAME
#undef CAMERA_SIMD

#pragma GCC push_options
#pragma GCC target("avx2")  // not "fma": no fused operations, the same roundings as baseline
#define CAMERA_ROWS_NAME rows_avx2
#define CAMERA_SIMD simd::avx2
#include "camera_rows.inc"
#undef CAMERA_ROWS_NAME
#undef CAMERA_SIMD

// The three variants (both windows, omni only, narrow only) of each build.
using RowsFn = void (*)(const float*, const DenseRows&, int, int, const Occluders&, const Shadows&,
                        float, float, Lanes8&);
struct RowsKernels {
  RowsFn both, omni, narrow;
};
constexpr RowsKernels kRowsAvx2{rows_avx2<true, true>, rows_avx2<true, false>,
                                rows_avx2<false, true>};
#pragma GCC pop_options

constexpr RowsKernels kRowsBaseline{rows_baseline<true, true>, rows_baseline<true, false>,
                                    rows_baseline<false, true>};

const RowsKernels* pick_rows(CameraKernel k) {
  if (k == CameraKernel::kBaseline) return &kRowsBaseline;
  return simd::avx2_available() ? &kRowsAvx2 : &kRowsBaseline;
}

// Chosen once at start-up (no initialisation guard on the camera's path).
std::atomic<const RowsKernels*> g_rows{pick_rows(CameraKernel::kBest)};

bool any_lane(const I8& counts) {
  int32_t n[kLanes];
  __builtin_memcpy(n, &counts, sizeof n);
  int32_t any = 0;
  for (int32_t v : n) any |= v;
  return any != 0;
}

void add_lanes(const Lanes8& L, Acc& a) {
  float ox[kLanes], oy[kLanes], nx[kLanes], ny[kLanes];
  int32_t no[kLanes], nn[kLanes];
  __builtin_memcpy(ox, &L.ox, sizeof ox), __builtin_memcpy(oy, &L.oy, sizeof oy);
  __builtin_memcpy(nx, &L.nx, sizeof nx), __builtin_memcpy(ny, &L.ny, sizeof ny);
  __builtin_memcpy(no, &L.no, sizeof no), __builtin_memcpy(nn, &L.nn, sizeof nn);
  for (int l = 0; l < kLanes; ++l) {
    a.ox += ox[l], a.oy += oy[l], a.nx += nx[l], a.ny += ny[l];
    a.n_omni = static_cast<uint16_t>(a.n_omni + no[l]);
    a.n_narrow = static_cast<uint16_t>(a.n_narrow + nn[l]);
  }
}

// The occluders whose shadow reaches the row at dy, as a bit set (the dense scan keeps at most
// 64): 4 shadows per compare, without a branch (which occluders reach a row is data a branch
// would mispredict); each lane is the scalar dy >= y0 && dy <= y1.
uint64_t row_occluders(const Occluders& o, const Shadows& sh, float dy) {
  const __m128 v = _mm_set1_ps(dy);
  uint64_t set = 0;
  for (int k = 0; k < o.count; k += 4) {
    const __m128 in = _mm_and_ps(_mm_cmpge_ps(v, _mm_loadu_ps(&sh.y0[k])),
                                 _mm_cmple_ps(v, _mm_loadu_ps(&sh.y1[k])));
    set |= static_cast<uint64_t>(_mm_movemask_ps(in)) << k;
  }
  return set;
}

// Cells of the window behind a wall (outside the outer ring) get the exact wall test one by one.
uint64_t drop_walled(const World::State& s, int i, int c0, int r, uint64_t bits, uint64_t outside) {
  const CompiledMission& m = *s.cm;
  while (outside) {
    int k = __builtin_ctzll(outside);
    outside &= outside - 1;
    if (hidden_by_walls(m, s.x[i], s.y[i], m.cell_x[c0 + k], m.cell_y[r], 0.0, false, -1)) {
      bits &= ~(uint64_t{1} << k);
    }
  }
  return bits;
}

// `part` (within `win`): the rows and columns to scan; the lanes are counted from win.c0 whatever
// the part, so that the same cells give the same sums.
void summarise_cells_dense(const World::State& s, int i, const Window& win, const Window& part,
                           const Occluders& occ, float c, float sn, const Mode& mode, Acc& a) {
  const CompiledMission& m = *s.cm;
  const int n = win.c1 - win.c0 + 1, wpr = m.words_per_row;
  // First the window rows holding pheromone, each with one masked load and test when the window
  // lies within one mask word (every window of a grid up to 64 columns wide, most of wider ones);
  // the set-up below is for windows with some.
  const int w0 = win.c0 / 64, sh0 = win.c0 % 64;
  const bool one_word = w0 == win.c1 / 64;
  const uint64_t in_word = (n < 64 ? (uint64_t{1} << n) - 1 : ~uint64_t{0}) << sh0;
  // The window's bits of grid row r in a row-mask array (the pheromone's or the inside mask).
  const auto bits_of = [&](const std::vector<uint64_t>& masks, int r) {
    const size_t row = static_cast<size_t>(r) * wpr;
    return one_word ? (masks[row + w0] & in_word) >> sh0 : window_bits(&masks[row], wpr, win.c0, n);
  };
  const int pn = part.c1 - part.c0 + 1, po = part.c0 - win.c0;
  const uint64_t part_cols = (pn < 64 ? (uint64_t{1} << pn) - 1 : ~uint64_t{0}) << po;
  DenseRows rows;
  rows.count = 0;
  for (int r = part.r0; r <= part.r1; ++r) {
    const uint64_t bits = bits_of(s.phe.mask, r) & part_cols;
    rows.bits[rows.count] = bits;
    rows.row[rows.count] = r;
    rows.count += bits != 0;
  }
  if (rows.count == 0) return;
  alignas(32) float dxs[kMaxWindowCols + kLanes];
  const double* cell_x = &m.cell_x[win.c0];
  const double x = s.x[i];
  int k = 0;
  for (; k < n; ++k) dxs[k] = static_cast<float>(cell_x[k] - x);      // vectorised by the compiler
  for (; k < (n + kLanes - 1) / kLanes * kLanes; ++k) dxs[k] = 1.0f;  // padding, 1 m: out
  Shadows shadows;
  shadows_of(occ, shadows);
  // Then per row: the cells behind a wall dropped, the offset and the occluders reaching it (into
  // slot `slot` of `out`; false when no cell is left).
  const auto prepare = [&](int q, DenseRows& out, int slot) {
    const int r = rows.row[q];
    uint64_t bits = rows.bits[q];
    const uint64_t outside = bits & ~bits_of(m.inside_mask, r);
    if (outside != 0 && (bits = drop_walled(s, i, win.c0, r, bits, outside)) == 0) return false;
    const float dy = static_cast<float>(m.cell_y[r] - s.y[i]);
    out.bits[slot] = bits;
    out.dy[slot] = dy;
    out.near[slot] = row_occluders(occ, shadows, dy);
    return true;
  };
  const RowsKernels& kernels = *g_rows.load(std::memory_order_relaxed);
  const RowsFn scan =
      !mode.narrow_only() ? (mode.needs_narrow() ? kernels.both : kernels.omni) : kernels.narrow;
  Lanes8 L;
  L.ox = L.oy = L.nx = L.ny = F8{};
  L.no = L.nn = I8{};
  if (mode.sums()) {
    // One kernel call for all rows, in grid order (the order of the sums' terms).
    int kept = 0;
    for (int q = 0; q < rows.count; ++q) kept += prepare(q, rows, kept);  // kept <= q: in place
    scan(dxs, rows, 0, kept, occ, shadows, c, sn, L);
  } else {
    // Presence only: one row at a time, nearest the camera's row first (the likeliest to hold a
    // cell in range), up to the first that answers; the answer does not depend on the order.
    const PheromoneGrid& g = m.grid;
    const int centre = floor_int((s.y[i] - g.y0_m) / g.spacing_m + 0.5);
    int hi = 0;
    while (hi < rows.count && rows.row[hi] < centre) ++hi;
    int lo = hi - 1;
    DenseRows one;
    while (lo >= 0 || hi < rows.count) {
      const bool below =
          hi >= rows.count || (lo >= 0 && centre - rows.row[lo] < rows.row[hi] - centre);
      if (!prepare(below ? lo-- : hi++, one, 0)) continue;
      scan(dxs, one, 0, 1, occ, shadows, c, sn, L);
      // A count is above 0 exactly when one of its lanes is.
      if ((!mode.omni || any_lane(L.no)) && (!mode.narrow || any_lane(L.nn))) break;
    }
  }
  add_lanes(L, a);
}
#else
constexpr int kMaxWindowCols = 0, kMaxWindowRows = 0;
constexpr int kMaxDenseOccluders = 0;
void summarise_cells_dense(const World::State&, int, const Window&, const Window&, const Occluders&,
                           float, float, const Mode&, Acc&) {}
#endif

void summarise_cells(const World::State& s, int i, const Occluders& occ, float c, float sn,
                     const Mode& mode, Acc& a) {
  const Window win = window(s, i);
  if (win.empty()) return;
  const Window part = mode.narrow_only() ? narrow_part(s, i, win) : win;
  if (part.empty()) return;
  if (s.cm->convex && win.c1 - win.c0 + 1 <= kMaxWindowCols &&
      win.r1 - win.r0 + 1 <= kMaxWindowRows && occ.count <= kMaxDenseOccluders) {
    summarise_cells_dense(s, i, win, part, occ, c, sn, mode, a);
  } else {
    summarise_cells_sparse(s, i, part, occ, c, sn, mode, a);
  }
}

bool push_blob(rm41::Blob* out, uint16_t capacity, uint16_t& count, int colour, float dx, float dy,
               float d2, float c, float sn) {
  if (count >= capacity) return false;
  float xr = dx * c + dy * sn, yr = dy * c - dx * sn;
  out[count++] =
      rm41::Blob{static_cast<rm41::Colour>(colour), std::atan2(yr, xr), std::sqrt(d2) * 100.0f};
  return true;
}

}  // namespace

void camera_summary(const World::State& s, int i, const Needs& needs,
                    rm41::ColourSummary out[rm41::kColourCount]) {
  for (int k = 0; k < rm41::kColourCount; ++k) out[k] = rm41::ColourSummary{};
  const uint8_t any =
      needs.colours | needs.detect_omni | needs.detect_narrow | needs.sums_omni | needs.sums_narrow;
  if (any == 0) return;
  Occluders occ;
  gather_occluders(s, i, false, occ);
  const float c = static_cast<float>(s.hc[i]), sn = static_cast<float>(s.hs[i]);
  for (int k = 0; k < rm41::kColourCount; ++k) {
    const uint8_t bit = static_cast<uint8_t>(1u << k);
    if (!(any & bit)) continue;
    const bool both = (needs.colours & bit) != 0;
    Mode mode{both || (needs.sums_omni & bit) != 0, both || (needs.sums_narrow & bit) != 0,
              (needs.detect_omni & bit) != 0, (needs.detect_narrow & bit) != 0};
    Acc a;
    summarise_leds(s, i, k, occ, c, sn, mode, a);
    if (k == kMagenta && !mode.done(a)) summarise_cells(s, i, occ, c, sn, mode, a);
    finish(a, mode, c, sn, out[k]);
  }
}

bool set_camera_kernel(CameraKernel kernel) {
#if defined(__x86_64__) && defined(__SSE2__)
  g_rows.store(pick_rows(kernel), std::memory_order_relaxed);
  return true;
#else
  return kernel == CameraKernel::kBest;  // one scalar scan only
#endif
}

uint16_t camera_blobs(const World::State& s, int i, rm41::Blob* out, uint16_t capacity) {
  const CompiledMission& m = *s.cm;
  Occluders occ;
  gather_occluders(s, i, true, occ);
  const float c = static_cast<float>(s.hc[i]), sn = static_cast<float>(s.hs[i]);
  const float half = static_cast<float>(kCameraSquareHalfM);
  uint16_t count = 0;
  for (int colour = 0; colour < rm41::kColourCount; ++colour) {
    for (int k = s.lit.start[colour]; k < s.lit.start[colour + 1]; ++k) {
      float dx = static_cast<float>(s.lit.x[k] - s.x[i]);
      float dy = static_cast<float>(s.lit.y[k] - s.y[i]);
      if (std::fabs(dx) >= half || std::fabs(dy) >= half) continue;
      float d2 = dx * dx + dy * dy;
      float t0 =
          static_cast<float>((kCameraHeightM - kBodyHeightM) / (kCameraHeightM - s.lit.z[k]));
      if (hidden_by_robots(occ, dx, dy, d2, t0)) continue;
      if (!m.convex && hidden_by_walls(m, s.x[i], s.y[i], s.lit.x[k], s.lit.y[k], s.lit.z[k], true,
                                       s.lit.block[k])) {
        continue;
      }
      if (!push_blob(out, capacity, count, colour, dx, dy, d2, c, sn)) return count;
    }
  }
  const float t0 = static_cast<float>(kFloorT0);
  for (int r = 0; r < m.grid.rows; ++r) {
    float dy = static_cast<float>(m.cell_y[r] - s.y[i]);
    if (std::fabs(dy) >= half) continue;
    for (int col = 0; col < m.grid.cols; ++col) {
      if (!(s.phe.mask[static_cast<size_t>(r) * m.words_per_row + col / 64] >> (col % 64) & 1)) {
        continue;
      }
      float dx = static_cast<float>(m.cell_x[col] - s.x[i]);
      if (std::fabs(dx) >= half) continue;
      float d2 = dx * dx + dy * dy;
      if (hidden_by_robots(occ, dx, dy, d2, t0)) continue;
      bool inside = m.cell_inside[static_cast<size_t>(r) * m.grid.cols + col];
      if ((!inside || !m.convex) &&
          hidden_by_walls(m, s.x[i], s.y[i], m.cell_x[col], m.cell_y[r], 0.0, inside, -1)) {
        continue;
      }
      if (!push_blob(out, capacity, count, kMagenta, dx, dy, d2, c, sn)) return count;
    }
  }
  return count;
}

}  // namespace phormica::sim
