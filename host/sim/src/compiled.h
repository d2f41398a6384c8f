// A mission with its geometry precomputed for the step loop (immutable, shared by runs).
#pragma once

#include <cstdint>
#include <vector>

#include "phormica/sim/mission.h"
#include "phormica/sim/world.h"

namespace phormica::sim {

// A wall block as an oriented rectangle of the floor plane, extruded to `height`.
struct WallBox {
  double cx, cy;  // centre, m
  double nx, ny;  // unit inward normal (block frame x)
  double tx, ty;  // unit direction along the block (block frame y)
  double hx, hy;  // half thickness, half length, m
  double height;  // m
  bool outer;     // every other block lies on its inner side (part of the convex outer ring)
};

struct Led {
  double x, y, z;  // m
  int block;
};

// Walls within reach of any point of a grid cell: robot contact and proximity rays look only
// at the walls listed for the cell that holds the robot centre (usually none).
constexpr double kWallCellM = 0.1;
constexpr double kWallReachM = kProximityRingM + kProximityRangeM + 0.02;  // 0.106 m from a centre

// floor(v) and ceil(v) as int, for grid indices (|v| < 2^31): the values of std::floor and
// std::ceil, from one truncation and a comparison instead of their rounding sequences.
inline int floor_int(double v) {
  const int t = static_cast<int>(v);
  return t - (static_cast<double>(t) > v);
}
inline int ceil_int(double v) {
  const int t = static_cast<int>(v);
  return t + (static_cast<double>(t) < v);
}

struct CompiledMission {
  Mission mission;
  std::vector<WallBox> walls;
  std::vector<int> interior_walls;  // walls that can hide a point inside the outer ring
  std::vector<Led> leds;            // 2 per block with LEDs, block order

  double wall_grid_x0 = 0, wall_grid_y0 = 0;
  int wall_grid_cols = 0, wall_grid_rows = 0;
  std::vector<uint32_t> wall_cell_start;  // CSR: walls of cell k in [start[k], start[k + 1])
  std::vector<uint16_t> wall_cell_walls;

  // Pheromone grid: cell centres and, per cell, whether it is inside the outer ring (then only
  // interior walls can hide it from a camera inside the arena).
  PheromoneGrid grid;
  int words_per_row = 0;
  std::vector<double> cell_x, cell_y;
  std::vector<uint8_t> cell_inside;   // rows * cols
  std::vector<uint64_t> inside_mask;  // the same as row bit masks, rows * words_per_row
  bool convex = true;                 // no interior walls

  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // walls' bounding box

  // Walls near point (x, y): [begin, end) into wall_cell_walls. The cell is found with a product
  // by 1 / kWallCellM rather than a division; a point within rounding of a cell's edge may land
  // in the cell next door, whose list holds the same walls within kWallReachM - 1e-12 of it, in
  // the same (index) order. Callers use only walls much nearer than that (contacts within the
  // body radius, rays within kProximityRingM + kProximityRangeM), so either cell gives the same
  // results.
  void walls_near(double x, double y, const uint16_t*& begin, const uint16_t*& end) const {
    constexpr double kPerM = 1 / kWallCellM;
    int col = floor_int((x - wall_grid_x0) * kPerM);
    int row = floor_int((y - wall_grid_y0) * kPerM);
    col = col < 0 ? 0 : (col > wall_grid_cols - 1 ? wall_grid_cols - 1 : col);
    row = row < 0 ? 0 : (row > wall_grid_rows - 1 ? wall_grid_rows - 1 : row);
    const size_t k = static_cast<size_t>(row) * wall_grid_cols + col;
    begin = wall_cell_walls.data() + wall_cell_start[k];
    end = wall_cell_walls.data() + wall_cell_start[k + 1];
  }
  // Whether (x, y) is on the inner side of every outer wall's inner face.
  bool inside_outer(double x, double y) const;
};

}  // namespace phormica::sim
