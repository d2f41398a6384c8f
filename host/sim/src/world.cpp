// World: construction, the step sequence and accessors. The kernels live in physics.cpp,
// sensors.cpp, camera.cpp, pheromone.cpp, lights.cpp and objective.cpp.
#include <cmath>
#include <stdexcept>

#include "phormica/rm41/derive.h"
#include "phormica/sim/rng.h"
#include "world_state.h"

namespace phormica::sim {

World::World(std::shared_ptr<const CompiledMission> mission, uint64_t seed, WorldOptions options)
    : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.owner = std::move(mission);
  s.cm = s.owner.get();
  s.seed = seed;
  s.key_wheels = stream_key(seed, Stream::kWheels);
  s.key_proximity = stream_key(seed, Stream::kProximity);
  s.key_ground = stream_key(seed, Stream::kGround);
  s.noise = options.noise;
  s.n = s.cm->mission.robots;
  size_t n = static_cast<size_t>(s.n);
  for (auto* v : {&s.x, &s.y, &s.hc, &s.hs, &s.px, &s.py}) v->assign(n, 0.0);
  s.ground_window.resize(n);
  s.wall_check.assign(n, 1);
  for (auto& w : s.ground_window) rm41::reset_ground_window(w);
  s.block_light.assign(s.cm->walls.size(), Light::kOff);
  s.nb_start.assign(n + 1, 0);
  s.nb.reserve(n * 8);
  s.pair_a.reserve(n * 4);
  s.pair_b.reserve(n * 4);
  pheromone_init(s);
  draw_start(s);  // also draws the light events and applies the initial lights
  s.px = s.x;
  s.py = s.y;
}

World::~World() = default;

void World::place(const std::vector<Pose>& poses) {
  State& s = *s_;
  if (static_cast<int>(poses.size()) != s.n || s.t != 0) {
    throw std::invalid_argument("World::place: one pose per robot, before the first step");
  }
  for (int i = 0; i < s.n; ++i) {
    s.x[i] = s.px[i] = poses[i].x;
    s.y[i] = s.py[i] = poses[i].y;
    s.hc[i] = std::cos(poses[i].yaw);
    s.hs[i] = std::sin(poses[i].yaw);
  }
}

void World::lay_pheromone_at(double x, double y, double radius_m) {
  State& s = *s_;
  pheromone_lay(s, x, y, radius_m, s.t + s.cm->mission.pheromone.lifetime_steps);
}

void World::begin_step() {
  State& s = *s_;
  pheromone_expire(s, s.t + 1);
  build_neighbours(s);
}

void World::perceive(int robot, const Needs& needs, rm41::Perception& out) {
  State& s = *s_;
  float prox[rm41::kProximityCount];
  proximity(s, robot, needs.proximity, prox);
  rm41::aggregate_proximity(prox, out);
  if (needs.ground) {
    float gr[rm41::kGroundCount];
    ground(s, robot, gr);
    rm41::update_ground(s.ground_window[robot], gr, out);
  } else {
    for (float& g : out.ground) g = 0.0f;
    out.ground_reading = 0.5f;
  }
  camera_summary(s, robot, needs, out.colours);
}

void World::perceive_raw(int robot, rm41::Inputs& out, rm41::Perception* derived) {
  State& s = *s_;
  proximity(s, robot, true, out.proximity);
  ground(s, robot, out.ground);
  out.blob_count = camera_blobs(s, robot, out.blobs, rm41::kMaxBlobs);
  if (derived != nullptr) rm41::derive(out, s.ground_window[robot], *derived);
}

void World::act(const rm41::Outputs* outputs) {
  State& s = *s_;
  s.px = s.x;
  s.py = s.y;
  move_robots(s, outputs);
  resolve_contacts(s);
  const PheromoneSpec& phe = s.cm->mission.pheromone;
  int expiry = s.t + 1 + phe.lifetime_steps;
  for (int i = 0; i < s.n; ++i) {
    if (outputs[i].pheromone == rm41::Pheromone::kThin) {
      pheromone_lay_robot(s, i, phe.thin_radius_m, expiry);
    } else if (outputs[i].pheromone == rm41::Pheromone::kThick) {
      pheromone_lay_robot(s, i, phe.thick_radius_m, expiry);
    }
  }
  s.t += 1;
  score_step(s);
  const auto& events = s.cm->mission.lights.events;
  bool changed = false;
  for (size_t e = 0; e < events.size(); ++e) {
    if (s.event_step[e] != s.t) continue;
    for (size_t k = 0; k < events[e].set.size(); ++k) {
      apply_light_setting(s, events[e].set[k], s.event_pick[e][k]);
    }
    changed = true;
  }
  if (changed) rebuild_lit_leds(s);
}

int World::robots() const {
  return s_->n;
}
int World::step() const {
  return s_->t;
}
bool World::done() const {
  return s_->t >= s_->cm->mission.steps;
}
double World::score() const {
  return s_->score;
}

Pose World::pose(int robot) const {
  const State& s = *s_;
  return Pose{s.x[robot], s.y[robot], std::atan2(s.hs[robot], s.hc[robot])};
}

double World::moved(int robot) const {
  const State& s = *s_;
  return std::hypot(s.x[robot] - s.px[robot], s.y[robot] - s.py[robot]);
}

const std::vector<Light>& World::block_lights() const {
  return s_->block_light;
}
const std::vector<int>& World::event_steps() const {
  return s_->event_step;
}

bool World::pheromone_active(int col, int row) const {
  return pheromone_visible(*s_, col, row, s_->t + 1);
}

void World::pheromone_bits(std::vector<uint64_t>& out) const {
  const State& s = *s_;
  const PheromoneGrid& g = s.cm->grid;
  size_t cells = static_cast<size_t>(g.cols) * g.rows;
  out.assign((cells + 63) / 64, 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (!pheromone_visible(s, c, r, s.t + 1)) continue;
      size_t k = static_cast<size_t>(r) * g.cols + c;
      out[k / 64] |= uint64_t{1} << (k % 64);
    }
  }
}

const CompiledMission& World::compiled() const {
  return *s_->cm;
}

}  // namespace phormica::sim
