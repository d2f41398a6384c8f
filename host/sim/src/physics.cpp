// Differential drive and contacts.
//
// Motion: each control step integrates the wheel speeds (clipped to +-0.12 m/s, then the
// reference noise v += v N(0, 0.05)) exactly along a circular arc over 100 ms. One move per step
// is enough: a robot covers at most 1.2 cm (about a third of its radius), so two bodies cannot
// pass through each other or through a 1 cm wall between two contact resolutions.
//
// Contacts: position projection after the move (Gauss-Seidel): every overlapping pair is pushed
// apart along the line of centres by half the overlap each, every robot overlapping a wall is
// pushed out along the wall's closest-point normal; repeated until the deepest penetration is
// below 1 micrometre or 10 sweeps, then a last wall-only sweep so that no robot ends a step
// inside a wall. A robot driving into another pushes it at half speed; nothing bounces.
#include <algorithm>
#include <cmath>

#include "phormica/sim/rng.h"
#if defined(__x86_64__) && defined(__SSE2__)
#include "simd_lanes.h"
#endif
#include "world_state.h"

namespace phormica::sim {
namespace {

constexpr int kContactSweeps = 10;
constexpr double kContactTolerance = 1e-6;  // m
constexpr int kAllPairsMax =
    24;  // above this, neighbours come from a uniform grid (<= 32: bit sets)

// Small swarms: every pair's distance once (the same bits either way round), neighbours and
// contact candidates as bit sets, then the lists in ascending order.
void add_neighbour_all_pairs(World::State& s) {
  uint32_t near[kAllPairsMax] = {}, touch[kAllPairsMax] = {};
  const double r2 = kNeighbourM * kNeighbourM, c2 = kContactCandidateM * kContactCandidateM;
  int total = 0;
  for (int i = 0; i < s.n; ++i) {
    for (int j = i + 1; j < s.n; ++j) {
      double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      double d2 = dx * dx + dy * dy;
      // Without branches: which pairs are near is data a branch would mispredict.
      const uint32_t is_near = !(d2 >= r2), is_touch = is_near & (d2 < c2);
      near[i] |= is_near << j, near[j] |= is_near << i;
      total += 2 * static_cast<int>(is_near);
      touch[i] |= is_touch << j;
    }
  }
  s.nb.resize(static_cast<size_t>(total));
  int q = 0;
  for (int i = 0; i < s.n; ++i) {
    s.nb_start[i] = q;
    for (uint32_t b = near[i]; b != 0; b &= b - 1) s.nb[q++] = __builtin_ctz(b);
    for (uint32_t b = touch[i]; b != 0; b &= b - 1) {
      s.pair_a.push_back(i), s.pair_b.push_back(__builtin_ctz(b));
    }
  }
  s.nb_start[s.n] = q;
}

void add_neighbour_grid(World::State& s) {
  const CompiledMission& m = *s.cm;
  int cols = static_cast<int>(std::ceil((m.max_x - m.min_x) / kNeighbourM)) + 1;
  int rows = static_cast<int>(std::ceil((m.max_y - m.min_y) / kNeighbourM)) + 1;
  size_t cells = static_cast<size_t>(cols) * rows;
  s.cell_start.assign(cells + 1, 0);
  s.robot_cell.resize(s.n);
  s.cell_robots.resize(s.n);
  for (int i = 0; i < s.n; ++i) {
    int c = std::clamp(static_cast<int>((s.x[i] - m.min_x) / kNeighbourM), 0, cols - 1);
    int r = std::clamp(static_cast<int>((s.y[i] - m.min_y) / kNeighbourM), 0, rows - 1);
    s.robot_cell[i] = r * cols + c;
    ++s.cell_start[s.robot_cell[i] + 1];
  }
  for (size_t k = 0; k < cells; ++k) s.cell_start[k + 1] += s.cell_start[k];
  std::vector<int>& fill = s.pair_a;  // scratch, rebuilt below
  fill.assign(s.cell_start.begin(), s.cell_start.end() - 1);
  for (int i = 0; i < s.n; ++i) s.cell_robots[fill[s.robot_cell[i]]++] = i;

  s.nb.clear();
  const double r2 = kNeighbourM * kNeighbourM;
  for (int i = 0; i < s.n; ++i) {
    s.nb_start[i] = static_cast<int>(s.nb.size());
    int ci = s.robot_cell[i] % cols, ri = s.robot_cell[i] / cols;
    for (int r = std::max(ri - 1, 0); r <= std::min(ri + 1, rows - 1); ++r) {
      for (int c = std::max(ci - 1, 0); c <= std::min(ci + 1, cols - 1); ++c) {
        size_t k = static_cast<size_t>(r) * cols + c;
        for (int q = s.cell_start[k]; q < s.cell_start[k + 1]; ++q) {
          int j = s.cell_robots[q];
          double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
          if (j != i && dx * dx + dy * dy < r2) s.nb.push_back(j);
        }
      }
    }
    std::sort(s.nb.begin() + s.nb_start[i], s.nb.end());  // same order as the all-pairs scan
  }
  s.nb_start[s.n] = static_cast<int>(s.nb.size());
}

double push_out_of_walls(World::State& s, int i) {
  const uint16_t *begin, *end;
  s.cm->walls_near(s.x[i], s.y[i], begin, end);
  double worst = 0;
  for (const uint16_t* w = begin; w != end; ++w) {
    const WallBox& b = s.cm->walls[*w];
    double dx = s.x[i] - b.cx, dy = s.y[i] - b.cy;
    double lx = dx * b.nx + dy * b.ny, ly = dx * b.tx + dy * b.ty;
    double ex = lx - std::clamp(lx, -b.hx, b.hx), ey = ly - std::clamp(ly, -b.hy, b.hy);
    double d2 = ex * ex + ey * ey;
    if (d2 >= kBodyRadiusM * kBodyRadiusM) continue;
    double ux, uy, depth;  // push direction (block frame) and distance
    if (d2 > 1e-24) {
      double d = std::sqrt(d2);
      ux = ex / d, uy = ey / d, depth = kBodyRadiusM - d;
    } else if (b.hx - std::fabs(lx) <= b.hy - std::fabs(ly)) {  // centre inside the block
      ux = lx < 0 ? -1 : 1, uy = 0, depth = b.hx - std::fabs(lx) + kBodyRadiusM;
    } else {
      ux = 0, uy = ly < 0 ? -1 : 1, depth = b.hy - std::fabs(ly) + kBodyRadiusM;
    }
    s.x[i] += depth * (ux * b.nx + uy * b.tx);
    s.y[i] += depth * (ux * b.ny + uy * b.ty);
    worst = std::max(worst, depth);
  }
  return worst;
}

// Pushes overlapping pairs apart; robots it moves are marked for the wall check.
double separate_pairs(World::State& s) {
  double worst = 0;
  const double dmin = 2 * kBodyRadiusM;
  for (size_t p = 0; p < s.pair_a.size(); ++p) {
    int i = s.pair_a[p], j = s.pair_b[p];
    double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    double d2 = dx * dx + dy * dy;
    if (d2 >= dmin * dmin) continue;
    s.wall_check[i] = s.wall_check[j] = 1;
    double d = std::sqrt(d2);
    double ux = 1, uy = 0;  // coincident centres: separate along +x
    if (d > 1e-12) ux = dx / d, uy = dy / d;
    double half = (dmin - d) / 2;
    s.x[i] -= half * ux, s.y[i] -= half * uy;
    s.x[j] += half * ux, s.y[j] += half * uy;
    worst = std::max(worst, dmin - d);
  }
  return worst;
}

}  // namespace

void build_neighbours(World::State& s) {
  if (s.n <= kAllPairsMax) {
    s.pair_a.clear();
    s.pair_b.clear();
    add_neighbour_all_pairs(s);
    return;
  }
  add_neighbour_grid(s);  // uses pair_a as scratch
  s.pair_a.clear();
  s.pair_b.clear();
  const double c2 = kContactCandidateM * kContactCandidateM;
  for (int i = 0; i < s.n; ++i) {
    for (int q = s.nb_start[i]; q < s.nb_start[i + 1]; ++q) {
      int j = s.nb[q];
      double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
      if (j > i && dx * dx + dy * dy < c2) s.pair_a.push_back(i), s.pair_b.push_back(j);
    }
  }
}

namespace {

// Four robots' kinematics side by side, lane by lane the scalar expressions (IEEE operations in
// the same order, no contraction), so each robot's pose keeps its bits; what four lanes buy is
// four independent chains of divisions and a square root in flight at once.
typedef double D4 __attribute__((vector_size(32)));
typedef int64_t M4 __attribute__((vector_size(32)));
constexpr int kMoveLanes = 4;

// a where the mask is set, else b.
inline void select(const M4& mask, const D4& a, const D4& b, D4& out) {
  out = reinterpret_cast<D4>((reinterpret_cast<M4>(a) & mask) | (reinterpret_cast<M4>(b) & ~mask));
}
inline void lane_sqrt(const D4& v, D4& out) {
#if defined(__x86_64__) && defined(__SSE2__)
  simd::baseline::sqrt(out, v);
#else
  for (int l = 0; l < kMoveLanes; ++l) out[l] = std::sqrt(v[l]);
#endif
}

// sin and cos of small angles (|x| <= 0.5 rad) by their Taylor series to x^10: error below 1e-12,
// deterministic everywhere and cheaper than libm; s = x (1 - x2/6 (1 - x2/20 (...))),
// c = 1 - x2/2 (1 - x2/12 (...)), the quotients x^2 / k being IEEE divisions (not products with
// 1 / k, which round differently). Lanes beyond 0.5 rad (none at the e-puck's speeds) take libm.
void small_sincos(const D4& x, D4& s, D4& c) {
  const D4 x2 = x * x, one = D4{} + 1;
  s = x * (one - x2 / 6 * (one - x2 / 20 * (one - x2 / 42 * (one - x2 / 72 * (one - x2 / 110)))));
  c = one - x2 / 2 * (one - x2 / 12 * (one - x2 / 30 * (one - x2 / 56 * (one - x2 / 90))));
  for (int l = 0; l < kMoveLanes; ++l) {
    if (std::fabs(x[l]) > 0.5) s[l] = std::sin(x[l]), c[l] = std::cos(x[l]);
  }
}

}  // namespace

void move_robots(World::State& s, const rm41::Outputs* outputs) {
  const double sigma = s.noise ? s.cm->mission.noise.wheel_sigma : 0.0;
  const uint32_t step = static_cast<uint32_t>(s.t + 1);
  for (int i0 = 0; i0 < s.n; i0 += kMoveLanes) {
    const int lanes = std::min(kMoveLanes, s.n - i0);
    // The wheel speeds, noisy, robot by robot; padding lanes stand still at the origin.
    D4 vl = {}, vr = {}, c = D4{} + 1, sn = {}, x = {}, y = {};
    for (int l = 0; l < lanes; ++l) {
      const int i = i0 + l;
      double wl = std::clamp(static_cast<double>(outputs[i].left_mps), -kMaxWheelMps, kMaxWheelMps);
      double wr =
          std::clamp(static_cast<double>(outputs[i].right_mps), -kMaxWheelMps, kMaxWheelMps);
      if (!(wl == wl)) wl = 0;  // NaN from a broken controller: wheels stop
      if (!(wr == wr)) wr = 0;
      if (sigma > 0) {
        Rng rng(keyed_seed(s.key_wheels, static_cast<uint32_t>(i), step));
        double nl = rng.normal(), nr = rng.normal();
        wl += wl * sigma * nl;
        wr += wr * sigma * nr;
      }
      vl[l] = wl, vr[l] = wr;
      c[l] = s.hc[i], sn[l] = s.hs[i], x[l] = s.x[i], y[l] = s.y[i];
    }
    // Exactly along a circular arc: chord of length arc at half the turn.
    const D4 v = (vl + vr) / 2, half = (vr - vl) / kWheelBaseM * kStepS / 2;
    D4 sh, ch;
    small_sincos(half, sh, ch);
    const D4 abs_half = reinterpret_cast<D4>(reinterpret_cast<M4>(half) & (M4{} + INT64_MAX));
    D4 chord_factor;  // sh / half, or 1 for a straight move
    select(abs_half > 1e-12, sh / half, D4{} + 1, chord_factor);
    const D4 arc = v * kStepS * chord_factor;
    x += arc * (c * ch - sn * sh);
    y += arc * (sn * ch + c * sh);
    const D4 c2 = ch * ch - sh * sh, s2 = 2 * sh * ch;
    const D4 nc = c * c2 - sn * s2, ns = sn * c2 + c * s2;
    D4 length;
    lane_sqrt(nc * nc + ns * ns, length);
    const D4 norm = 1 / length;
    const D4 hc = nc * norm, hs = ns * norm;
    for (int l = 0; l < lanes; ++l) {
      const int i = i0 + l;
      s.x[i] = x[l], s.y[i] = y[l], s.hc[i] = hc[l], s.hs[i] = hs[l];
    }
  }
}

// A robot whose last wall check pushed it nowhere and that has not moved since would be pushed
// nowhere again, so only robots that moved (the step's motion, a pair or a wall push) are checked:
// the same positions as checking every robot in every sweep.
void resolve_contacts(World::State& s) {
  std::fill(s.wall_check.begin(), s.wall_check.end(), uint8_t{1});
  auto walls = [&s](double& worst) {
    for (int i = 0; i < s.n; ++i) {
      if (!s.wall_check[i]) continue;
      const double pushed = push_out_of_walls(s, i);
      s.wall_check[i] = pushed > 0;
      worst = std::max(worst, pushed);
    }
  };
  for (int sweep = 0; sweep < kContactSweeps; ++sweep) {
    double worst = separate_pairs(s);
    walls(worst);
    if (worst < kContactTolerance) return;
  }
  double ignored = 0;
  walls(ignored);
}

}  // namespace phormica::sim
