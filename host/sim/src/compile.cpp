// Mission -> CompiledMission: wall rectangles, LED positions, the wall lookup grid and the
// pheromone cell table.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "compiled.h"

namespace phormica::sim {
namespace {

WallBox make_box(const Block& b) {
  WallBox w;
  w.cx = b.x, w.cy = b.y;
  w.nx = std::cos(b.yaw_rad), w.ny = std::sin(b.yaw_rad);
  w.tx = -w.ny, w.ty = w.nx;
  w.hx = b.thickness_m / 2, w.hy = b.length_m / 2;
  w.height = b.height_m;
  w.outer = false;
  return w;
}

void corners(const WallBox& w, double out[4][2]) {
  for (int k = 0; k < 4; ++k) {
    double lx = (k & 1) ? w.hx : -w.hx, ly = (k & 2) ? w.hy : -w.hy;
    out[k][0] = w.cx + w.nx * lx + w.tx * ly;
    out[k][1] = w.cy + w.ny * lx + w.ty * ly;
  }
}

// Distance from a point to a wall rectangle (0 inside).
double box_distance(const WallBox& w, double x, double y) {
  double dx = x - w.cx, dy = y - w.cy;
  double lx = std::fabs(dx * w.nx + dy * w.ny) - w.hx;
  double ly = std::fabs(dx * w.tx + dy * w.ty) - w.hy;
  double ox = std::max(lx, 0.0), oy = std::max(ly, 0.0);
  return std::sqrt(ox * ox + oy * oy);
}

// A block is outer when every other block lies on its inner side; corners of neighbouring blocks
// that poke up to one wall thickness behind its back face (the Habanero corners do, by 0.3 mm)
// do not count.
void classify_outer(CompiledMission& c) {
  for (size_t i = 0; i < c.walls.size(); ++i) {
    WallBox& w = c.walls[i];
    bool outer = true;
    for (size_t j = 0; j < c.walls.size() && outer; ++j) {
      if (j == i) continue;
      double p[4][2];
      corners(c.walls[j], p);
      for (auto& q : p) {
        if ((q[0] - w.cx) * w.nx + (q[1] - w.cy) * w.ny < -3 * w.hx) outer = false;
      }
    }
    w.outer = outer;
    if (!outer) c.interior_walls.push_back(static_cast<int>(i));
  }
  c.convex = c.interior_walls.empty();
}

void build_wall_grid(CompiledMission& c) {
  c.wall_grid_x0 = c.min_x - kWallReachM;
  c.wall_grid_y0 = c.min_y - kWallReachM;
  c.wall_grid_cols =
      static_cast<int>(std::ceil((c.max_x - c.min_x + 2 * kWallReachM) / kWallCellM));
  c.wall_grid_rows =
      static_cast<int>(std::ceil((c.max_y - c.min_y + 2 * kWallReachM) / kWallCellM));
  const double half_diag = kWallCellM * std::sqrt(0.5);
  c.wall_cell_start.assign(1, 0);
  for (int r = 0; r < c.wall_grid_rows; ++r) {
    for (int col = 0; col < c.wall_grid_cols; ++col) {
      double x = c.wall_grid_x0 + (col + 0.5) * kWallCellM;
      double y = c.wall_grid_y0 + (r + 0.5) * kWallCellM;
      for (size_t w = 0; w < c.walls.size(); ++w) {
        if (box_distance(c.walls[w], x, y) <= kWallReachM + half_diag) {
          c.wall_cell_walls.push_back(static_cast<uint16_t>(w));
        }
      }
      c.wall_cell_start.push_back(static_cast<uint32_t>(c.wall_cell_walls.size()));
    }
  }
}

void build_cells(CompiledMission& c) {
  const PheromoneGrid& g = c.grid;
  if (g.cols < 1 || g.rows < 1) throw std::runtime_error("pheromone grid is empty");
  c.words_per_row = (g.cols + 63) / 64;
  for (int i = 0; i < g.cols; ++i) c.cell_x.push_back(g.x0_m + i * g.spacing_m);
  for (int j = 0; j < g.rows; ++j) c.cell_y.push_back(g.y0_m + j * g.spacing_m);
  c.cell_inside.resize(static_cast<size_t>(g.cols) * g.rows);
  c.inside_mask.assign(static_cast<size_t>(g.rows) * c.words_per_row, 0);
  for (int j = 0; j < g.rows; ++j) {
    for (int i = 0; i < g.cols; ++i) {
      bool in = c.inside_outer(c.cell_x[i], c.cell_y[j]);
      c.cell_inside[static_cast<size_t>(j) * g.cols + i] = in;
      if (in)
        c.inside_mask[static_cast<size_t>(j) * c.words_per_row + i / 64] |= uint64_t{1} << (i % 64);
    }
  }
}

}  // namespace

bool CompiledMission::inside_outer(double x, double y) const {
  for (const WallBox& w : walls) {
    if (w.outer && (x - w.cx) * w.nx + (y - w.cy) * w.ny <= w.hx) return false;
  }
  return true;
}

std::shared_ptr<const CompiledMission> compile(const Mission& mission) {
  auto c = std::make_shared<CompiledMission>();
  c->mission = mission;
  c->min_x = c->min_y = kInf;
  c->max_x = c->max_y = -kInf;
  for (size_t i = 0; i < mission.arena.blocks.size(); ++i) {
    const Block& b = mission.arena.blocks[i];
    WallBox w = make_box(b);
    c->walls.push_back(w);
    double p[4][2];
    corners(w, p);
    for (auto& q : p) {
      c->min_x = std::min(c->min_x, q[0]), c->max_x = std::max(c->max_x, q[0]);
      c->min_y = std::min(c->min_y, q[1]), c->max_y = std::max(c->max_y, q[1]);
    }
    for (int k = 0; k < b.leds; ++k) {
      double ly = k == 0 ? b.led_y_m : -b.led_y_m;
      c->leds.push_back(Led{b.x + w.nx * b.led_x_m + w.tx * ly, b.y + w.ny * b.led_x_m + w.ty * ly,
                            b.led_z_m, static_cast<int>(i)});
    }
  }
  if (c->walls.size() > 65535) throw std::runtime_error("too many wall blocks");
  classify_outer(*c);
  build_wall_grid(*c);
  c->grid = mission.arena.grid;
  build_cells(*c);
  return c;
}

const Mission& mission_of(const CompiledMission& compiled) {
  return compiled.mission;
}

}  // namespace phormica::sim
