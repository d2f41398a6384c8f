// Reactive parts of the Habanero modules (behaviours.h; docs/interpreter.md).
#include "phormica/pfsm/behaviours.h"

#include "phormica/rm41/dmath.h"

namespace phormica {
namespace pfsm {
namespace {

constexpr double kBlackAtMost = 0.1;
constexpr double kWhiteAtLeast = 0.95;

const rm41::ColourSummary* summary_of(const rm41::Perception& in, rm41::Colour colour) {
  const uint8_t index = static_cast<uint8_t>(colour);
  return index < rm41::kColourCount ? &in.colours[index] : nullptr;
}

// unit(S), or (1, 0) when S is the zero vector.
rm41::Vec2 heading_to(rm41::Vec2 sum) {
  const double length = rm41::dmath::length(sum.x, sum.y);
  if (length == 0.0) return rm41::Vec2{1.0f, 0.0f};
  return rm41::Vec2{static_cast<float>(static_cast<double>(sum.x) / length),
                    static_cast<float>(static_cast<double>(sum.y) / length)};
}

rm41::Vec2 minus_scaled(rm41::Vec2 a, float k, rm41::Vec2 b) {
  return rm41::Vec2{a.x - k * b.x, a.y - k * b.y};
}

void drive(float left, float right, rm41::Outputs& out) {
  out.left_mps = left;
  out.right_mps = right;
}

}  // namespace

void wheels_from_goal(rm41::Vec2 goal, rm41::Outputs& out) {
  const double length = rm41::dmath::length(goal.x, goal.y);
  if (length == 0.0) {
    drive(kWheelSpeedMps, kWheelSpeedMps, out);
    return;
  }
  // |goal.x| <= length (the rounded sum of squares is at least goal.x^2), so |slow| <= 0.12.
  const float slow =
      static_cast<float>(rm41::kMaxWheelSpeedMps * (static_cast<double>(goal.x) / length));
  if (goal.y > 0.0f) {
    drive(slow, kWheelSpeedMps, out);
  } else {
    drive(kWheelSpeedMps, slow, out);
  }
}

// The square root is taken only near the threshold: a sum of squares below 0.0099 has a root
// below 0.0995 and one above 0.0101 a root above 0.1004 (sqrt is monotonic and correctly rounded),
// so those decide the test as the root would.
bool obstacle_in_front(rm41::Vec2 aggregate) {
  static_assert(kObstacleThreshold == 0.1, "the bounds below are for 0.1");
  if (!(aggregate.x >= 0.0f)) return false;
  const double x = static_cast<double>(aggregate.x);
  const double y = static_cast<double>(aggregate.y);
  const double squares = x * x + y * y;
  if (squares < 0.0099) return false;
  if (squares > 0.0101) return true;
  return rm41::dmath::length(aggregate.x, aggregate.y) >= kObstacleThreshold;
}

rm41::Vec2 colour_sum(const rm41::Perception& in, rm41::Colour colour, Fov fov) {
  const rm41::ColourSummary* summary = summary_of(in, colour);
  if (summary == nullptr) return rm41::Vec2{0.0f, 0.0f};
  return fov == Fov::kNarrow ? summary->sum_narrow : summary->sum_omni;
}

uint16_t colour_count(const rm41::Perception& in, rm41::Colour colour, Fov fov) {
  const rm41::ColourSummary* summary = summary_of(in, colour);
  if (summary == nullptr) return 0;
  return fov == Fov::kNarrow ? summary->count_narrow : summary->count_omni;
}

rm41::Vec2 go_to_goal(const rm41::Perception& in, rm41::Colour colour, Fov fov) {
  const rm41::Vec2 heading = heading_to(colour_sum(in, colour, fov));
  return minus_scaled(heading, kGoToProximityWeight, in.proximity_aggregate);
}

rm41::Vec2 avoid_goal(const rm41::Perception& in, rm41::Colour colour, Fov fov) {
  const rm41::Vec2 sum = colour_sum(in, colour, fov);
  rm41::Vec2 heading = heading_to(sum);
  if (sum.x != 0.0f || sum.y != 0.0f) heading = rm41::Vec2{-heading.x, -heading.y};
  return minus_scaled(heading, kAvoidProximityWeight, in.proximity_aggregate);
}

void run_reactive_behaviour(const State& state, const rm41::Perception& in, rm41::Outputs& out) {
  switch (state.behaviour) {
    case Behaviour::kGoToColour:
      wheels_from_goal(go_to_goal(in, state.colour, state.fov), out);
      break;
    case Behaviour::kAvoidColour:
      wheels_from_goal(avoid_goal(in, state.colour, state.fov), out);
      break;
    case Behaviour::kWaggle:
      drive(kWheelSpeedMps, -kWheelSpeedMps, out);
      break;
    case Behaviour::kGoToPheromone:
      wheels_from_goal(go_to_goal(in, rm41::kPheromoneColour, state.fov), out);
      break;
    case Behaviour::kAvoidPheromone:
      wheels_from_goal(avoid_goal(in, rm41::kPheromoneColour, state.fov), out);
      break;
    default:  // stop; exploration is run by the interpreter
      drive(0.0f, 0.0f, out);
      break;
  }
}

bool condition_predicate(const Transition& transition, const rm41::Perception& in) {
  const double reading = static_cast<double>(in.ground_reading);
  switch (transition.condition) {
    case Condition::kBlackFloor:
      return reading <= kBlackAtMost;
    case Condition::kGrayFloor:
      return reading > kBlackAtMost && reading < kWhiteAtLeast;
    case Condition::kWhiteFloor:
      return reading >= kWhiteAtLeast;
    case Condition::kFixedProbability:
      return true;
    case Condition::kColourDetected:
      return colour_count(in, transition.colour, transition.fov) > 0;
    case Condition::kPheromoneDetected:
      return colour_count(in, rm41::kPheromoneColour, transition.fov) > 0;
  }
  return false;
}

void set_pheromone(rm41::Pheromone pheromone, rm41::Outputs& out) {
  const bool valid = pheromone == rm41::Pheromone::kThin || pheromone == rm41::Pheromone::kThick;
  out.pheromone = valid ? pheromone : rm41::Pheromone::kNone;
  out.uv = rm41::uv_output(out.pheromone);
}

}  // namespace pfsm
}  // namespace phormica
