// The mutable state of one run, as structs of arrays. Internal to host/sim.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "compiled.h"
#include "phormica/rm41/perception.h"
#include "phormica/sim/world.h"

namespace phormica::sim {

// Robots farther apart than this cannot interact in one step: a robot at distance D hides floor
// points only beyond D - r, and the camera summary stops at 0.30 m, so 0.30 + r = 0.335 m.
constexpr double kNeighbourM = 0.335;
// Contact candidates: pairs closer than this at the start of a step (relative motion per step
// is at most 2 x 0.012 m, so pairs farther apart cannot touch).
constexpr double kContactCandidateM = 0.15;

// Lit LEDs grouped by colour: entries [start[c], start[c + 1]) have rm41 colour c.
struct LitLeds {
  int start[rm41::kColourCount + 1] = {};
  std::vector<double> x, y, z;
  std::vector<int> block;
};

// Reference pheromone model: per cell the last step at which it is still visible (expiry);
// per row a bit mask of visible cells and a lower bound of their expiries, so that expiring
// touches only the rows that have something to expire.
struct ReferencePheromone {
  std::vector<int32_t> expiry;   // rows * cols; visible at perceive of step t iff t <= expiry
  std::vector<uint64_t> mask;    // rows * words_per_row
  std::vector<int32_t> row_min;  // per row, <= the smallest expiry of its visible cells
};

// The cells a robot laid at the previous step and where it stood: a robot that has not moved since
// (stopped, or a stopped robot's neighbour) lays the same cells again, so only their timers are
// restarted, without the disc test.
constexpr int kMaxLayMemoCells = 32;  // a 0.045 m disc on the 3 cm grid covers at most 16
struct LayMemo {
  double x = 0, y = 0, radius = -1;
  int32_t expiry = INT32_MIN;  // of the last lay; the memo is used when the next one is 1 later
  int count = 0;
  uint32_t cells[kMaxLayMemoCells];  // row * cols + col
};

struct World::State {
  std::shared_ptr<const CompiledMission> owner;
  const CompiledMission* cm = nullptr;
  uint64_t seed = 0;
  uint64_t key_wheels = 0, key_proximity = 0, key_ground = 0;  // stream_key(seed, ...)
  bool noise = true;
  int n = 0;
  int t = 0;  // completed steps

  std::vector<double> x, y;    // centre, m
  std::vector<double> hc, hs;  // heading as a unit vector
  std::vector<double> px, py;  // centre before the last step's motion
  std::vector<rm41::GroundWindow> ground_window;

  std::vector<Light> block_light;
  std::vector<int> event_step;               // drawn time of each light event
  std::vector<std::vector<int>> event_pick;  // per event, per setting: the picked block or -1
  LitLeds lit;

  ReferencePheromone phe;
  std::vector<LayMemo> lay_memo;  // per robot

  // Neighbours within kNeighbourM, rebuilt by begin_step: robot i's in [start[i], start[i + 1]).
  std::vector<int> nb_start, nb;
  std::vector<int> pair_a, pair_b;  // contact candidates
  std::vector<uint8_t> wall_check;  // per robot: moved since its last wall check found nothing
  // Uniform grid used to find neighbours when the swarm is large.
  std::vector<int> cell_start, cell_robots, robot_cell;

  double score = 0;
  bool patch_entered = false;
};

// Pieces of the step, one file each.
void rebuild_lit_leds(World::State& s);
void apply_light_setting(World::State& s, const LightSetting& setting, int pick);
void draw_start(World::State& s);
void build_neighbours(World::State& s);
void move_robots(World::State& s, const rm41::Outputs* outputs);
void resolve_contacts(World::State& s);
void pheromone_init(World::State& s);
void pheromone_expire(World::State& s, int step);
void pheromone_lay(World::State& s, double x, double y, double radius, int expiry);
// Robot i lays a disc of `radius` around its centre (the same cells and timers as pheromone_lay).
void pheromone_lay_robot(World::State& s, int i, double radius, int expiry);
bool pheromone_visible(const World::State& s, int col, int row, int step);
void proximity(const World::State& s, int robot, bool needed, float out[rm41::kProximityCount]);
void ground(const World::State& s, int robot, float out[rm41::kGroundCount]);
void camera_summary(const World::State& s, int robot, const Needs& needs,
                    rm41::ColourSummary out[rm41::kColourCount]);
uint16_t camera_blobs(const World::State& s, int robot, rm41::Blob* out, uint16_t capacity);
// The dense pheromone scan's kernel: the best the processor has (AVX2 on x86-64 when present)
// or the baseline one. Both give the same bits; tests compare them. Process-wide; returns
// whether the kernel asked for is the one now in use (kBest always is).
enum class CameraKernel { kBest, kBaseline };
bool set_camera_kernel(CameraKernel kernel);
// The proximity rays' kernel: all 8 rays at once with the best vector unit the processor has,
// with the baseline one, or ray by ray. All give the same bits; tests compare them.
// Process-wide; returns false when the kernel asked for is the best one anyway (nothing to
// compare), as the baseline is on a processor without AVX2.
enum class RayKernel { kBest, kBaseline, kScalar };
bool set_ray_kernel(RayKernel kernel);
void score_step(World::State& s);

}  // namespace phormica::sim
