// The simulated world of one run: e-pucks, walls with LEDs, floor, pheromone, lights, score.
// Plain structs of arrays, allocated once at construction; stepping allocates nothing.
//
// One control step (100 ms), for steps t = 1 .. mission.steps:
//   begin_step()          pheromone expiry, neighbour lists for the step
//   perceive(i, ...)      every robot senses the world as it is after step t-1 (synchronous)
//   <controller>          the caller runs each robot's controller
//   act(outputs)          move (exact arc, wheel noise), resolve contacts, lay pheromone at the new
//                         poses, accumulate the score, then apply the light events drawn for t
// Models, contact scheme and deviations from the reference setup: docs/simulator.md.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "phormica/rm41/perception.h"
#include "phormica/rm41/types.h"
#include "phormica/sim/mission.h"

namespace phormica::sim {

// e-puck geometry (simulation.md section 1).
constexpr double kBodyRadiusM = 0.035;
constexpr double kBodyHeightM = 0.076;
constexpr double kWheelBaseM = 0.053;
constexpr double kMaxWheelMps = 0.12;
constexpr double kStepS = 0.1;
constexpr double kProximityRingM = 0.036;
constexpr double kProximityRangeM = 0.05;
constexpr double kCameraHeightM = 0.122;
constexpr double kCameraSquareHalfM = 0.335;
// Proximity ray directions in the robot frame (ARGoS e-puck geometry): pi/16 + k pi/4, CCW.
// The RM 4.1 aggregate uses the reference code's angles instead (rm41::kProximityAngleRad).
double proximity_ray_angle(int k);
// Ground sensors in the robot frame (simulation.md section 1), x forward, y left.
constexpr double kGroundSensorX[rm41::kGroundCount] = {0.03, 0.03, 0.03};
constexpr double kGroundSensorY[rm41::kGroundCount] = {-0.009, 0.0, 0.009};

// Proximity reading for an obstacle at distance d (m) along a ray: the calibration polynomial
// 298.701 d^2 - 36.8961 d + 1.08212 clipped to [0, 1] for d <= 0.05, else 0.
float proximity_reading(double d);

struct Pose {
  double x = 0, y = 0;  // m
  double yaw = 0;       // rad, CCW from +x
};

// What a controller reads in a step; the world computes only that (a value not needed is zero).
// Noise is keyed by (robot, step), so skipping a sensor never changes another one's values.
// Bit c of a mask stands for rm41::Colour c.
struct Needs {
  bool proximity = true;
  uint8_t colours = 0x3F;  // full summaries: sums and counts
  // Presence only (the colour-detected conditions test count > 0): for these colours, unless
  // also in `colours`, the camera stops at the first visible blob and the counts read 0 or 1.
  uint8_t detect_omni = 0;
  uint8_t detect_narrow = 0;
  // One window's sums and counts (a go-to or avoid behaviour reads the window of its fov): for
  // these colours, unless also in `colours`, the other window reads 0 (or 0 / 1 when detected).
  uint8_t sums_omni = 0;
  uint8_t sums_narrow = 0;
  // The ground sensors and their window. Only floor conditions read the window, and it holds the
  // last 5 steps, so a controller drops it for the whole run or not at all; without it the ground
  // readings are 0 and the window's reading 0.5.
  bool ground = true;
};

// Mission compiled for simulation: geometry precomputed, immutable, shareable between threads.
struct CompiledMission;
std::shared_ptr<const CompiledMission> compile(const Mission& mission);
const Mission& mission_of(const CompiledMission& compiled);

struct WorldOptions {
  bool noise = true;  // false: no wheel, proximity or ground noise (tests)
};

class World {
 public:
  // Draws the light event times and start poses from the seed (stream kWorld). Throws
  // std::runtime_error when the start distribution cannot place the swarm (10 000 tries/robot).
  World(std::shared_ptr<const CompiledMission> mission, uint64_t seed, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Tests and tools: replaces the start poses (before the first step).
  void place(const std::vector<Pose>& poses);
  // Tests: lays pheromone on the cells within radius of (x, y) as a robot would at this step.
  void lay_pheromone_at(double x, double y, double radius_m);

  void begin_step();
  // Fast path: the derived inputs straight from the world (no blob list).
  void perceive(int robot, const Needs& needs, rm41::Perception& out);
  // Blob-list path: raw inputs as the robot would log them, with the full blob list (every lit
  // LED and pheromone cell in the camera square, unoccluded). Uses the same noise values as
  // perceive() for this robot and step. When `derived` is given, rm41::derive turns the inputs
  // into it with this robot's ground window (use either perceive or this in a step, not both).
  void perceive_raw(int robot, rm41::Inputs& out, rm41::Perception* derived);
  void act(const rm41::Outputs* outputs);  // outputs[robots()]

  int robots() const;
  int step() const;  // completed steps
  bool done() const;
  double score() const;
  Pose pose(int robot) const;
  // Centre displacement of a robot during the last step, m.
  double moved(int robot) const;
  // Current colour of each block's LEDs (block order); the light event times drawn for this run.
  const std::vector<Light>& block_lights() const;
  const std::vector<int>& event_steps() const;
  // Pheromone: whether cell (col, row) is visible to the camera at the next perceive().
  bool pheromone_active(int col, int row) const;
  // The active cells as a bitset, bit (row * cols + col), 64 bits a word.
  void pheromone_bits(std::vector<uint64_t>& out) const;
  const CompiledMission& compiled() const;

  struct State;  // the structs of arrays (src/world_state.h)

 private:
  std::unique_ptr<State> s_;
};

}  // namespace phormica::sim
