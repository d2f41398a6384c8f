// Reference pheromone model (simulation.md section 3): binary cells on a 3 cm grid. A cell laid
// at step t (after the move) is visible to the cameras at steps t+1 .. t+400 and clear from
// t+401: "a timer of 400 steps that decreases every step". Laying again restarts the timer.
//
// This file is the seam for other models: the step loop only calls pheromone_init, _expire,
// _lay_robot (tests and tools _lay) and _visible (and the camera reads the row masks).
#include <algorithm>
#include <cmath>
#include <limits>

#include "world_state.h"

namespace phormica::sim {

void pheromone_init(World::State& s) {
  const CompiledMission& m = *s.cm;
  size_t cells = static_cast<size_t>(m.grid.cols) * m.grid.rows;
  s.phe.expiry.assign(cells, std::numeric_limits<int32_t>::min());
  s.phe.mask.assign(static_cast<size_t>(m.grid.rows) * m.words_per_row, 0);
  s.phe.row_min.assign(m.grid.rows, std::numeric_limits<int32_t>::max());
  s.lay_memo.assign(static_cast<size_t>(s.n), LayMemo{});
}

// Clears the bits of cells whose timer ran out before `step`; visits only rows that may hold one.
void pheromone_expire(World::State& s, int step) {
  const CompiledMission& m = *s.cm;
  const int cols = m.grid.cols, words = m.words_per_row;
  for (int r = 0; r < m.grid.rows; ++r) {
    if (s.phe.row_min[r] >= step) continue;
    int32_t lowest = std::numeric_limits<int32_t>::max();
    const int32_t* e = &s.phe.expiry[static_cast<size_t>(r) * cols];
    uint64_t* mask = &s.phe.mask[static_cast<size_t>(r) * words];
    for (int w = 0; w < words; ++w) {
      uint64_t bits = mask[w];
      while (bits) {
        int b = __builtin_ctzll(bits);
        bits &= bits - 1;
        int c = w * 64 + b;
        if (e[c] < step) {
          mask[w] &= ~(uint64_t{1} << b);
        } else {
          lowest = std::min(lowest, e[c]);
        }
      }
    }
    s.phe.row_min[r] = lowest;
  }
}

namespace {

// The disc's cells get timer `expiry`; their indices go to `memo` (count -1 when they do not fit).
void lay_disc(World::State& s, double x, double y, double radius, int expiry, LayMemo* memo) {
  const PheromoneGrid& g = s.cm->grid;
  int c0 = std::max(0, ceil_int((x - radius - g.x0_m) / g.spacing_m));
  int c1 = std::min(g.cols - 1, floor_int((x + radius - g.x0_m) / g.spacing_m));
  int r0 = std::max(0, ceil_int((y - radius - g.y0_m) / g.spacing_m));
  int r1 = std::min(g.rows - 1, floor_int((y + radius - g.y0_m) / g.spacing_m));
  const double r2 = radius * radius;
  const int words = s.cm->words_per_row;
  int count = 0;
  for (int r = r0; r <= r1; ++r) {
    double dy = s.cm->cell_y[r] - y;
    for (int c = c0; c <= c1; ++c) {
      double dx = s.cm->cell_x[c] - x;
      if (dx * dx + dy * dy > r2) continue;
      const size_t cell = static_cast<size_t>(r) * g.cols + c;
      s.phe.expiry[cell] = expiry;
      s.phe.mask[static_cast<size_t>(r) * words + c / 64] |= uint64_t{1} << (c % 64);
      s.phe.row_min[r] = std::min(s.phe.row_min[r], expiry);
      if (memo != nullptr && count < kMaxLayMemoCells)
        memo->cells[count] = static_cast<uint32_t>(cell);
      ++count;
    }
  }
  if (memo != nullptr) memo->count = count <= kMaxLayMemoCells ? count : -1;
}

}  // namespace

void pheromone_lay(World::State& s, double x, double y, double radius, int expiry) {
  lay_disc(s, x, y, radius, expiry, nullptr);
}

// When robot i laid the same disc (same centre and radius, bit for bit) at the previous step, its
// cells are the same; they are still visible (their timers run to expiry - 1 >= this step, and only
// pheromone_expire clears cells), and their row minima are below the new timer: restarting the
// timers is all a new lay would change.
void pheromone_lay_robot(World::State& s, int i, double radius, int expiry) {
  LayMemo& memo = s.lay_memo[static_cast<size_t>(i)];
  const double x = s.x[i], y = s.y[i];
  const bool same = memo.count >= 0 && memo.expiry == expiry - 1 && memo.x == x && memo.y == y &&
                    memo.radius == radius;
  memo.x = x, memo.y = y, memo.radius = radius, memo.expiry = expiry;
  if (same) {
    for (int k = 0; k < memo.count; ++k) s.phe.expiry[memo.cells[k]] = expiry;
    return;
  }
  lay_disc(s, x, y, radius, expiry, &memo);
}

bool pheromone_visible(const World::State& s, int col, int row, int step) {
  return s.phe.expiry[static_cast<size_t>(row) * s.cm->grid.cols + col] >= step;
}

}  // namespace phormica::sim
