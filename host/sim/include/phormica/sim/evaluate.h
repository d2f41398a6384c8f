// evaluate(mission, blob, seed) -> score: one simulated run of a controller blob, decoded and then
// executed by the same interpreter the robots run (shared/pfsm). Deterministic and re-entrant:
// no global mutable state, every random number from the seed (stream layout in rng.h), so any
// number of runs may go on in parallel threads and each gives the same result as alone.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "phormica/pfsm/codec.h"
#include "phormica/pfsm/interpreter.h"
#include "phormica/pfsm/model.h"
#include "phormica/sim/mission.h"
#include "phormica/sim/world.h"

namespace phormica::sim {

enum class Status : uint8_t {
  kOk = 0,
  kBadBlob = 1,      // the blob did not decode; Result::decode says why and where
  kStartFailed = 2,  // the start distribution could not place the swarm without overlaps
};
const char* describe(Status status);

struct Result {
  double score = 0;  // the mission's objective (Mission::goal says whether lower is better)
  Status status = Status::kOk;
  pfsm::DecodeResult decode{pfsm::DecodeStatus::kOk, 0};
};

// Everything a run did, for rendering and statistics. Step 0 is the start; step t the state
// after the t-th control step.
struct Trace {
  int robots = 0, steps = 0, blocks = 0;
  int grid_cols = 0, grid_rows = 0, pheromone_words = 0;
  std::vector<Pose> poses;                  // (steps + 1) * robots
  std::vector<pfsm::StepTrace> controller;  // steps * robots: what ran in step t + 1
  std::vector<rm41::Outputs> outputs;       // steps * robots
  std::vector<uint64_t> pheromone;          // (steps + 1) * pheromone_words, bit row*cols+col
  std::vector<Light> block_lights;          // (steps + 1) * blocks
  std::vector<double> score;                // (steps + 1): the running score

  const Pose& pose(int step, int robot) const {
    return poses[static_cast<size_t>(step) * robots + robot];
  }
  bool pheromone_at(int step, int col, int row) const;
  Light block_light(int step, int block) const {
    return block_lights[static_cast<size_t>(step) * blocks + block];
  }
  // Share of robot-steps spent in each behaviour (index = pfsm::Behaviour), summing to 1 for a
  // PFSM; all zero for a perceptron.
  std::array<double, pfsm::kBehaviourCount> behaviour_share() const;
};

struct EvalOptions {
  bool noise = true;
  // Compute only the inputs the current PFSM state reads (its behaviour and its outgoing
  // conditions). Off: every input every step. Both give identical runs (tested).
  bool lazy_perception = true;
};

// Decodes the blob (bad blob -> kBadBlob with the decoder's status and offset, score 0) and runs
// the mission with it. `trace` may be null.
Result evaluate(const Mission& mission, const uint8_t* blob, size_t size, uint64_t seed,
                Trace* trace = nullptr, EvalOptions options = {});
// The same on a mission compiled once (the design loop's hot path).
Result evaluate(const std::shared_ptr<const CompiledMission>& mission, const uint8_t* blob,
                size_t size, uint64_t seed, Trace* trace = nullptr, EvalOptions options = {});

// What the interpreter reads in PFSM state `state`: its behaviour's inputs (full summaries) and
// its outgoing conditions' (presence in the condition's fov). Its `ground` is left true: the
// ground window is a property of the whole controller (tests_floor).
Needs needs_of_state(const pfsm::Pfsm& pfsm, int state);

// Whether a transition of any state tests the floor (black, gray, white floor, or an unknown
// condition): only then does the run keep the ground sensors and their window.
bool tests_floor(const pfsm::Pfsm& pfsm);

// Runs a world to its end with any driver providing
//   Needs needs(int robot);
//   void step(int robot, const rm41::Perception&, rm41::Outputs&, pfsm::StepTrace*);
// (tests drive robots with fixed wheel speeds this way).
template <class Driver>
void run(World& world, Driver& driver, Trace* trace);

// --- implementation ------------------------------------------------------------------------------
void trace_begin(const World& world, Trace& trace);
void trace_step(const World& world, const pfsm::StepTrace* steps, const rm41::Outputs* outputs,
                Trace& trace);

template <class Driver>
void run(World& world, Driver& driver, Trace* trace) {
  const int n = world.robots();
  std::vector<rm41::Outputs> outputs(static_cast<size_t>(n), rm41::Outputs{});
  std::vector<pfsm::StepTrace> steps(static_cast<size_t>(n), pfsm::StepTrace{});
  rm41::Perception perception;
  if (trace != nullptr) trace_begin(world, *trace);
  while (!world.done()) {
    world.begin_step();
    for (int i = 0; i < n; ++i) {
      world.perceive(i, driver.needs(i), perception);
      driver.step(i, perception, outputs[i], trace != nullptr ? &steps[i] : nullptr);
    }
    world.act(outputs.data());
    if (trace != nullptr) trace_step(world, steps.data(), outputs.data(), *trace);
  }
}

}  // namespace phormica::sim
