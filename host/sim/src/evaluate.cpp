// evaluate(): decode, then run the interpreter on every robot every step.
#include "phormica/sim/evaluate.h"

#include <cmath>
#include <stdexcept>

#include "phormica/sim/rng.h"

namespace phormica::sim {
namespace {

constexpr uint8_t kAllColours = (1u << rm41::kColourCount) - 1;

uint8_t colour_bit(rm41::Colour c) {
  auto k = static_cast<uint8_t>(c);
  return k < rm41::kColourCount ? static_cast<uint8_t>(1u << k) : 0;
}

// The controller of every robot: the decoded blob, one RobotState each.
class PfsmDriver {
 public:
  PfsmDriver(const pfsm::Controller& controller, uint64_t seed, int robots, bool lazy)
      : controller_(controller), states_(static_cast<size_t>(robots)) {
    uint64_t controller_seed = derive_seed(seed, Stream::kController, 0, 0);
    for (int i = 0; i < robots; ++i) {
      pfsm::reset(controller_, controller_seed, static_cast<uint32_t>(i), states_[i]);
    }
    const bool pfsm_kind = controller.kind == pfsm::Kind::kPfsm;
    const bool ground = !(lazy && pfsm_kind) || tests_floor(controller.pfsm);
    for (int s = 0; s < pfsm::kMaxStates; ++s) {
      needs_[s] = (lazy && pfsm_kind && s < controller.pfsm.state_count)
                      ? needs_of_state(controller.pfsm, s)
                      : Needs{};
      needs_[s].ground = ground;
    }
  }
  Needs needs(int robot) const {
    uint8_t s = states_[robot].state;
    return needs_[s < pfsm::kMaxStates ? s : 0];
  }
  void step(int robot, const rm41::Perception& in, rm41::Outputs& out, pfsm::StepTrace* trace) {
    pfsm::step(controller_, states_[robot], in, out, trace);
  }

 private:
  const pfsm::Controller& controller_;
  std::vector<pfsm::RobotState> states_;
  Needs needs_[pfsm::kMaxStates];
};

}  // namespace

Needs needs_of_state(const pfsm::Pfsm& pfsm, int state) {
  Needs n{false, 0, 0, 0};
  const pfsm::State& st = pfsm.states[state];
  switch (st.behaviour) {
    case pfsm::Behaviour::kExploration:
      n.proximity = true;
      break;
    case pfsm::Behaviour::kGoToColour:
    case pfsm::Behaviour::kAvoidColour:
      n.proximity = true;
      (st.fov == pfsm::Fov::kNarrow ? n.sums_narrow : n.sums_omni) |= colour_bit(st.colour);
      break;
    case pfsm::Behaviour::kGoToPheromone:
    case pfsm::Behaviour::kAvoidPheromone:
      n.proximity = true;
      (st.fov == pfsm::Fov::kNarrow ? n.sums_narrow : n.sums_omni) |=
          colour_bit(rm41::kPheromoneColour);
      break;
    case pfsm::Behaviour::kStop:
    case pfsm::Behaviour::kWaggle:
      break;
    default:  // unknown ids stop (interpreter.h); read everything to stay on the safe side
      return Needs{true, kAllColours, 0, 0};
  }
  for (uint8_t k = 0; k < st.transition_count && k < pfsm::kMaxTransitions; ++k) {
    const pfsm::Transition& t = st.transitions[k];
    uint8_t bit = 0;
    if (t.condition == pfsm::Condition::kColourDetected) bit = colour_bit(t.colour);
    if (t.condition == pfsm::Condition::kPheromoneDetected)
      bit = colour_bit(rm41::kPheromoneColour);
    (t.fov == pfsm::Fov::kNarrow ? n.detect_narrow : n.detect_omni) |= bit;
  }
  return n;
}

bool tests_floor(const pfsm::Pfsm& pfsm) {
  for (int s = 0; s < pfsm.state_count && s < pfsm::kMaxStates; ++s) {
    const pfsm::State& st = pfsm.states[s];
    for (uint8_t k = 0; k < st.transition_count && k < pfsm::kMaxTransitions; ++k) {
      switch (st.transitions[k].condition) {
        case pfsm::Condition::kFixedProbability:
        case pfsm::Condition::kColourDetected:
        case pfsm::Condition::kPheromoneDetected:
          break;
        default:  // the floor conditions, and any unknown one to stay on the safe side
          return true;
      }
    }
  }
  return false;
}

const char* describe(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kBadBlob:
      return "the controller blob does not decode";
    case Status::kStartFailed:
      return "the start distribution cannot place the swarm";
  }
  return "unknown status";
}

Result evaluate(const Mission& mission, const uint8_t* blob, size_t size, uint64_t seed,
                Trace* trace, EvalOptions options) {
  return evaluate(compile(mission), blob, size, seed, trace, options);
}

Result evaluate(const std::shared_ptr<const CompiledMission>& mission, const uint8_t* blob,
                size_t size, uint64_t seed, Trace* trace, EvalOptions options) {
  Result result;
  auto controller = std::make_unique<pfsm::Controller>();
  result.decode = pfsm::decode(blob, size, *controller);
  if (result.decode.status != pfsm::DecodeStatus::kOk) {
    result.status = Status::kBadBlob;
    return result;
  }
  std::unique_ptr<World> world;
  try {
    world = std::make_unique<World>(mission, seed, WorldOptions{options.noise});
  } catch (const std::runtime_error&) {
    result.status = Status::kStartFailed;
    return result;
  }
  PfsmDriver driver(*controller, seed, world->robots(), options.lazy_perception);
  run(*world, driver, trace);
  result.score = world->score();
  return result;
}

bool Trace::pheromone_at(int step, int col, int row) const {
  size_t k = static_cast<size_t>(row) * grid_cols + col;
  return pheromone[static_cast<size_t>(step) * pheromone_words + k / 64] >> (k % 64) & 1;
}

std::array<double, pfsm::kBehaviourCount> Trace::behaviour_share() const {
  std::array<double, pfsm::kBehaviourCount> share{};
  size_t total = 0;
  for (const pfsm::StepTrace& s : controller) {
    auto b = static_cast<size_t>(s.behaviour);
    if (b < share.size()) share[b] += 1, ++total;
  }
  if (total > 0) {
    for (double& v : share) v /= static_cast<double>(total);
  }
  return share;
}

void trace_begin(const World& world, Trace& trace) {
  const CompiledMission& m = world.compiled();
  const Mission& mission = mission_of(m);
  trace = Trace{};
  trace.robots = world.robots();
  trace.blocks = static_cast<int>(mission.arena.blocks.size());
  trace.grid_cols = mission.arena.grid.cols;
  trace.grid_rows = mission.arena.grid.rows;
  size_t steps = static_cast<size_t>(mission.steps);
  trace.poses.reserve((steps + 1) * trace.robots);
  trace.controller.reserve(steps * trace.robots);
  trace.outputs.reserve(steps * trace.robots);
  trace_step(world, nullptr, nullptr, trace);
}

void trace_step(const World& world, const pfsm::StepTrace* steps, const rm41::Outputs* outputs,
                Trace& trace) {
  if (steps != nullptr) {
    trace.steps = world.step();
    trace.controller.insert(trace.controller.end(), steps, steps + trace.robots);
    trace.outputs.insert(trace.outputs.end(), outputs, outputs + trace.robots);
  }
  for (int i = 0; i < trace.robots; ++i) trace.poses.push_back(world.pose(i));
  std::vector<uint64_t> bits;
  world.pheromone_bits(bits);
  trace.pheromone_words = static_cast<int>(bits.size());
  trace.pheromone.insert(trace.pheromone.end(), bits.begin(), bits.end());
  trace.block_lights.insert(trace.block_lights.end(), world.block_lights().begin(),
                            world.block_lights().end());
  trace.score.push_back(world.score());
}

}  // namespace phormica::sim
