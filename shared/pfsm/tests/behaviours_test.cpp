// Wheels, obstacle test, goal vectors, conditions and pheromone output: hand-computed fixtures.
#include "phormica/pfsm/behaviours.h"

#include <gtest/gtest.h>

#include <cmath>

#include "interpreter_fixtures.h"
#include "phormica/rm41/derive.h"

namespace phormica::pfsm {
namespace {

using rm41::Colour;
using rm41::Outputs;
using rm41::Perception;
using rm41::Vec2;
using testing::quiet;

constexpr float kV = 0.12f;

Outputs wheels(float x, float y) {
  Outputs out{};
  wheels_from_goal(Vec2{x, y}, out);
  return out;
}

float next_up(float x) {
  return std::nextafter(x, HUGE_VALF);
}
float next_down(float x) {
  return std::nextafter(x, -HUGE_VALF);
}

// --- Wheels from a goal vector
// --------------------------------------------------------------------

TEST(Wheels, StraightAheadDrivesBothWheelsFull) {
  // theta = 0 is not in (0, pi): left = 1, right = cos 0 = 1, times 0.12.
  const Outputs o = wheels(1.0f, 0.0f);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_EQ(o.right_mps, kV);
}

TEST(Wheels, LeftHalfPlaneSlowsTheLeftWheel) {
  // theta = pi/2: right 0.12, left 0.12 cos(pi/2) = 0.
  Outputs o = wheels(0.0f, 1.0f);
  EXPECT_EQ(o.right_mps, kV);
  EXPECT_EQ(o.left_mps, 0.0f);
  // theta = pi/4: left = 0.12 / sqrt 2 = 0.0848528.
  o = wheels(1.0f, 1.0f);
  EXPECT_EQ(o.right_mps, kV);
  EXPECT_NEAR(o.left_mps, 0.0848528f, 1e-7f);
  // (-3, 4): cos theta = -3/5: left = -0.072.
  o = wheels(-3.0f, 4.0f);
  EXPECT_EQ(o.right_mps, kV);
  EXPECT_NEAR(o.left_mps, -0.072f, 1e-8f);
}

TEST(Wheels, RightHalfPlaneAndTheAxisBehindSlowTheRightWheel) {
  // (3, -4): theta in (pi, 2 pi): left 0.12, right 0.12 * 3/5 = 0.072.
  Outputs o = wheels(3.0f, -4.0f);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_NEAR(o.right_mps, 0.072f, 1e-8f);
  // (0, -1): theta = 3 pi / 2: right = 0.
  o = wheels(0.0f, -1.0f);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_EQ(o.right_mps, 0.0f);
  // (-1, 0) and (-1, -0): theta = pi is not in (0, pi): left 0.12, right 0.12 cos pi = -0.12.
  for (float y : {0.0f, -0.0f}) {
    o = wheels(-1.0f, y);
    EXPECT_EQ(o.left_mps, kV);
    EXPECT_EQ(o.right_mps, -kV);
  }
}

TEST(Wheels, ZeroGoalDrivesStraightWithoutDividingByZero) {
  // The zero vector has angle 0 (atan2(0, 0) = 0): left 1, right cos 0 = 1.
  for (Vec2 g : {Vec2{0.0f, 0.0f}, Vec2{-0.0f, 0.0f}, Vec2{0.0f, -0.0f}}) {
    Outputs o{};
    wheels_from_goal(g, o);
    EXPECT_EQ(o.left_mps, kV);
    EXPECT_EQ(o.right_mps, kV);
  }
  // A tiny nonzero goal still has a direction: (1e-30, -1e-30) is at 7 pi / 4.
  const Outputs o = wheels(1e-30f, -1e-30f);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_NEAR(o.right_mps, 0.0848528f, 1e-7f);
}

TEST(Wheels, SpeedsNeverExceedTheLimit) {
  for (float x = -2.0f; x <= 2.0f; x += 0.125f) {
    for (float y = -2.0f; y <= 2.0f; y += 0.125f) {
      const Outputs o = wheels(x, y);
      EXPECT_LE(std::fabs(o.left_mps), kV);
      EXPECT_LE(std::fabs(o.right_mps), kV);
      EXPECT_EQ(std::fmax(std::fabs(o.left_mps), std::fabs(o.right_mps)), kV);
    }
  }
}

// --- Obstacle in front ---------------------------------------------------------------------------

TEST(Obstacle, ThresholdPointOneIsInclusive) {
  // 0.1f = 0.10000000149 >= 0.1: obstacle; the float below (0.099999994) is not.
  EXPECT_TRUE(obstacle_in_front(Vec2{0.1f, 0.0f}));
  EXPECT_FALSE(obstacle_in_front(Vec2{next_down(0.1f), 0.0f}));
}

TEST(Obstacle, SensorAtNinetyDegreesReadingExactlyPointOne) {
  // Sensor 2 sits at pi/2: P = 0.1 * (6.1e-17, 1) = (6.1e-18, 0.1f); |P| = 0.1f: in front (the
  // angle is a hair under pi/2).
  float readings[rm41::kProximityCount] = {0, 0, 0.1f, 0, 0, 0, 0, 0};
  Perception p = quiet();
  rm41::aggregate_proximity(readings, p);
  EXPECT_TRUE(obstacle_in_front(p.proximity_aggregate));
  readings[2] = next_down(0.1f);
  rm41::aggregate_proximity(readings, p);
  EXPECT_FALSE(obstacle_in_front(p.proximity_aggregate));
}

TEST(Obstacle, SameAnswerAsTheSquareRootEverywhereNearTheThreshold) {
  // The test skips the root away from |P| = 0.1; compared here with the root itself on vectors
  // whose lengths sweep 0.0990 .. 0.1010 float by float along three directions, and on the bounds
  // of the skip (sums of squares 0.0099 and 0.0101, lengths 0.09950 and 0.10050).
  int near_flips = 0;
  for (float dir : {0.0f, 0.7f, 1.5707f}) {
    const double c = std::cos(dir), sn = std::sin(dir);
    bool last = false;
    for (float r = 0.0990f; r <= 0.1010f; r = std::nextafter(r, 1.0f)) {
      const Vec2 v{static_cast<float>(r * c), static_cast<float>(r * sn)};
      const double x = v.x, y = v.y;
      const bool want = v.x >= 0.0f && std::sqrt(x * x + y * y) >= 0.1;
      ASSERT_EQ(obstacle_in_front(v), want) << v.x << " " << v.y;
      near_flips += want != last;
      last = want;
    }
  }
  EXPECT_EQ(near_flips, 3);  // one change from clear to obstacle per direction
  for (double len : {0.0995, std::sqrt(0.0099), std::sqrt(0.0101), 0.1005}) {
    const Vec2 v{static_cast<float>(len), 0.0f};
    EXPECT_EQ(obstacle_in_front(v), static_cast<double>(v.x) >= 0.1) << len;
  }
}

TEST(Obstacle, AnglesUpToPlusMinusHalfPiAreInFront) {
  EXPECT_TRUE(obstacle_in_front(Vec2{0.0f, 0.5f}));     // exactly pi/2
  EXPECT_TRUE(obstacle_in_front(Vec2{0.0f, -0.5f}));    // exactly -pi/2
  EXPECT_TRUE(obstacle_in_front(Vec2{-0.0f, 0.5f}));    // -0 is not behind
  EXPECT_FALSE(obstacle_in_front(Vec2{-1e-9f, 0.5f}));  // just behind
  EXPECT_FALSE(obstacle_in_front(Vec2{-0.5f, 0.0f}));
  EXPECT_FALSE(obstacle_in_front(Vec2{0.0f, 0.0f}));
}

// --- Go-to and avoid -----------------------------------------------------------------------------

Perception seeing(Colour c, Vec2 omni, uint16_t n_omni, Vec2 narrow = {0, 0},
                  uint16_t n_narrow = 0) {
  Perception p = quiet();
  rm41::ColourSummary& s = p.colours[static_cast<int>(c)];
  s.sum_omni = omni;
  s.count_omni = n_omni;
  s.sum_narrow = narrow;
  s.count_narrow = n_narrow;
  return p;
}

TEST(GoTo, NoBlobHeadsStraightOn) {
  const Vec2 g = go_to_goal(quiet(), Colour::kGreen, Fov::kOmni);
  EXPECT_EQ(g.x, 1.0f);
  EXPECT_EQ(g.y, 0.0f);
}

TEST(GoTo, TurnsTowardTheBlobsAndAwayFromObstacles) {
  // S = (0.3, -0.4): unit (0.6, -0.8); P = (0.05, 0): goal = (0.6 - 0.3, -0.8) = (0.3, -0.8).
  Perception p = seeing(Colour::kBlue, Vec2{0.3f, -0.4f}, 2);
  p.proximity_aggregate = Vec2{0.05f, 0.0f};
  const Vec2 g = go_to_goal(p, Colour::kBlue, Fov::kOmni);
  EXPECT_NEAR(g.x, 0.3f, 1e-7f);
  EXPECT_NEAR(g.y, -0.8f, 1e-7f);
  // Wheels: theta in the right half: left 0.12, right 0.12 * 0.3 / sqrt(0.73) = 0.0421348.
  Outputs o{};
  wheels_from_goal(g, o);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_NEAR(o.right_mps, 0.0421348f, 1e-6f);
}

TEST(GoTo, NarrowFovUsesOnlyTheNarrowSum) {
  // Blobs to the left (omni only): narrow sees nothing and heads straight; omni turns left.
  const Perception p = seeing(Colour::kGreen, Vec2{0.0f, 0.2f}, 1);
  Vec2 g = go_to_goal(p, Colour::kGreen, Fov::kNarrow);
  EXPECT_EQ(g.x, 1.0f);
  EXPECT_EQ(g.y, 0.0f);
  g = go_to_goal(p, Colour::kGreen, Fov::kOmni);
  EXPECT_EQ(g.x, 0.0f);
  EXPECT_EQ(g.y, 1.0f);
  // Another colour's blobs are ignored.
  g = go_to_goal(p, Colour::kBlue, Fov::kOmni);
  EXPECT_EQ(g.x, 1.0f);
}

TEST(GoTo, GoalCancellingToZeroDrivesStraight) {
  // S = (0.1, 0): unit (1, 0); P = (1/6, 0): 6 * 0.16666667f rounds to 1.0f, goal = (0, 0).
  Perception p = seeing(Colour::kGreen, Vec2{0.1f, 0.0f}, 1);
  p.proximity_aggregate = Vec2{1.0f / 6.0f, 0.0f};
  const Vec2 g = go_to_goal(p, Colour::kGreen, Fov::kOmni);
  EXPECT_EQ(g.x, 0.0f);
  EXPECT_EQ(g.y, 0.0f);
  Outputs o{};
  run_reactive_behaviour(testing::state_of(Behaviour::kGoToColour), p, o);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_EQ(o.right_mps, kV);
}

TEST(Avoid, TurnsAwayFromTheBlobs) {
  // S = (0, 0.2): -unit = (0, -1): theta = 3 pi/2: left 0.12, right 0 (turns right, away).
  const Perception p = seeing(Colour::kGreen, Vec2{0.0f, 0.2f}, 1);
  const Vec2 g = avoid_goal(p, Colour::kGreen, Fov::kOmni);
  EXPECT_EQ(g.x, 0.0f);
  EXPECT_EQ(g.y, -1.0f);
  Outputs o{};
  run_reactive_behaviour(testing::state_of(Behaviour::kAvoidColour), p, o);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_EQ(o.right_mps, 0.0f);
}

TEST(Avoid, NoBlobOrCancelledBlobsHeadStraightWithWeightFive) {
  // No blob: (1, 0) - 5 P; P = (0, 0.1): goal (1, -0.5).
  Perception p = quiet();
  p.proximity_aggregate = Vec2{0.0f, 0.1f};
  Vec2 g = avoid_goal(p, Colour::kGreen, Fov::kOmni);
  EXPECT_EQ(g.x, 1.0f);
  EXPECT_NEAR(g.y, -0.5f, 1e-7f);
  // Blobs whose sum is exactly 0 (count 2) count as no direction: (1, 0), not (-1, 0).
  p = seeing(Colour::kGreen, Vec2{0.0f, 0.0f}, 2);
  g = avoid_goal(p, Colour::kGreen, Fov::kOmni);
  EXPECT_EQ(g.x, 1.0f);
  EXPECT_EQ(g.y, 0.0f);
}

TEST(Avoid, GoalCancellingToZeroDrivesStraight) {
  // S = (-0.5, 0): -unit = (1, 0); P = (0.2, 0): 5 * 0.2f rounds to 1.0f: goal (0, 0).
  Perception p = seeing(Colour::kBlue, Vec2{-0.5f, 0.0f}, 1);
  p.proximity_aggregate = Vec2{0.2f, 0.0f};
  const Vec2 g = avoid_goal(p, Colour::kBlue, Fov::kOmni);
  EXPECT_EQ(g.x, 0.0f);
  EXPECT_EQ(g.y, 0.0f);
}

TEST(Behaviours, StopWaggleAndThePheromoneBehavioursFollowMagenta) {
  Perception p = seeing(Colour::kMagenta, Vec2{0.0f, 0.3f}, 1);
  Outputs o{};
  run_reactive_behaviour(testing::state_of(Behaviour::kStop), p, o);
  EXPECT_EQ(o.left_mps, 0.0f);
  EXPECT_EQ(o.right_mps, 0.0f);
  run_reactive_behaviour(testing::state_of(Behaviour::kWaggle), p, o);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_EQ(o.right_mps, -kV);
  // Magenta to the left: go-to-pheromone pivots left (0, 0.12), avoid-pheromone right (0.12, 0),
  // whatever the state's colour parameter (green here).
  run_reactive_behaviour(testing::state_of(Behaviour::kGoToPheromone), p, o);
  EXPECT_EQ(o.left_mps, 0.0f);
  EXPECT_EQ(o.right_mps, kV);
  run_reactive_behaviour(testing::state_of(Behaviour::kAvoidPheromone), p, o);
  EXPECT_EQ(o.left_mps, kV);
  EXPECT_EQ(o.right_mps, 0.0f);
  // An unknown behaviour id stops.
  run_reactive_behaviour(testing::state_of(static_cast<Behaviour>(9)), p, o);
  EXPECT_EQ(o.left_mps, 0.0f);
  EXPECT_EQ(o.right_mps, 0.0f);
}

// --- Conditions ----------------------------------------------------------------------------------

bool holds(Condition c, const Perception& p, Fov fov = Fov::kOmni, Colour colour = Colour::kGreen) {
  return condition_predicate(testing::transition_to(1, c, 100, fov, colour), p);
}

Perception reading(float r) {
  Perception p = quiet();
  p.ground_reading = r;
  return p;
}

TEST(Conditions, FloorPredicatesOnTheThreeWindowReadings) {
  EXPECT_TRUE(holds(Condition::kBlackFloor, reading(0.0f)));
  EXPECT_FALSE(holds(Condition::kBlackFloor, reading(0.5f)));
  EXPECT_FALSE(holds(Condition::kBlackFloor, reading(1.0f)));
  EXPECT_FALSE(holds(Condition::kGrayFloor, reading(0.0f)));
  EXPECT_TRUE(holds(Condition::kGrayFloor, reading(0.5f)));
  EXPECT_FALSE(holds(Condition::kGrayFloor, reading(1.0f)));
  EXPECT_FALSE(holds(Condition::kWhiteFloor, reading(0.5f)));
  EXPECT_TRUE(holds(Condition::kWhiteFloor, reading(1.0f)));
}

TEST(Conditions, FloorThresholdsAreTheRealNumbersPointOneAndPointNineFive) {
  // r <= 0.1 and r >= 0.95 as real numbers: 0.1f (0.10000000149) is gray, not black; 0.95f
  // (0.94999999) is gray, not white. The window only produces 0, 0.5 and 1.
  EXPECT_FALSE(holds(Condition::kBlackFloor, reading(0.1f)));
  EXPECT_TRUE(holds(Condition::kGrayFloor, reading(0.1f)));
  EXPECT_TRUE(holds(Condition::kBlackFloor, reading(next_down(0.1f))));
  EXPECT_FALSE(holds(Condition::kWhiteFloor, reading(0.95f)));
  EXPECT_TRUE(holds(Condition::kGrayFloor, reading(0.95f)));
  EXPECT_TRUE(holds(Condition::kWhiteFloor, reading(next_up(0.95f))));
}

TEST(Conditions, FixedProbabilityAlwaysHolds) {
  EXPECT_TRUE(holds(Condition::kFixedProbability, quiet()));
  EXPECT_TRUE(holds(Condition::kFixedProbability, reading(0.0f)));
}

TEST(Conditions, ColourDetectedCountsBlobsOfTheColourInsideTheFov) {
  const Perception none = quiet();
  EXPECT_FALSE(holds(Condition::kColourDetected, none, Fov::kOmni, Colour::kBlue));
  const Perception side = seeing(Colour::kBlue, Vec2{0.0f, 0.1f}, 1);
  EXPECT_TRUE(holds(Condition::kColourDetected, side, Fov::kOmni, Colour::kBlue));
  EXPECT_FALSE(holds(Condition::kColourDetected, side, Fov::kNarrow, Colour::kBlue));
  EXPECT_FALSE(holds(Condition::kColourDetected, side, Fov::kOmni, Colour::kGreen));
  // Detection is by count: blobs whose vectors cancel are still detected.
  const Perception cancelled = seeing(Colour::kBlue, Vec2{0.0f, 0.0f}, 2, Vec2{0, 0}, 2);
  EXPECT_TRUE(holds(Condition::kColourDetected, cancelled, Fov::kNarrow, Colour::kBlue));
  // An out-of-range colour sees nothing.
  EXPECT_FALSE(holds(Condition::kColourDetected, side, Fov::kOmni, static_cast<Colour>(6)));
}

TEST(Conditions, ColourDetectedAtExactlyPlusMinusFovFromBlobs) {
  // Through summarise_blobs: 0.26f and -0.26f are inside the narrow window, the next float out is
  // not (but is omni).
  for (float a : {0.26f, -0.26f}) {
    const rm41::Blob b{Colour::kGreen, a, 10.0f};
    Perception p = quiet();
    rm41::summarise_blobs(&b, 1, p);
    EXPECT_TRUE(holds(Condition::kColourDetected, p, Fov::kNarrow)) << a;
    const rm41::Blob out{Colour::kGreen, a > 0 ? next_up(a) : next_down(a), 10.0f};
    rm41::summarise_blobs(&out, 1, p);
    EXPECT_FALSE(holds(Condition::kColourDetected, p, Fov::kNarrow)) << a;
    EXPECT_TRUE(holds(Condition::kColourDetected, p, Fov::kOmni)) << a;
  }
}

TEST(Conditions, PheromoneDetectedLooksForMagentaOnly) {
  const Perception green = seeing(Colour::kGreen, Vec2{0.1f, 0.0f}, 1, Vec2{0.1f, 0.0f}, 1);
  EXPECT_FALSE(holds(Condition::kPheromoneDetected, green, Fov::kOmni, Colour::kGreen));
  const Perception magenta = seeing(Colour::kMagenta, Vec2{0.1f, 0.0f}, 1, Vec2{0.1f, 0.0f}, 1);
  EXPECT_TRUE(holds(Condition::kPheromoneDetected, magenta, Fov::kNarrow, Colour::kGreen));
  const Perception behind = seeing(Colour::kMagenta, Vec2{-0.1f, 0.0f}, 1);
  EXPECT_FALSE(holds(Condition::kPheromoneDetected, behind, Fov::kNarrow));
  EXPECT_TRUE(holds(Condition::kPheromoneDetected, behind, Fov::kOmni));
}

TEST(Conditions, BlobsAtTheRangeLimitsAreDetected) {
  // 4.5 and 30 cm are inside the range, just beyond them is not.
  for (float d : {4.5f, 30.0f}) {
    const rm41::Blob b{Colour::kMagenta, 0.0f, d};
    Perception p = quiet();
    rm41::summarise_blobs(&b, 1, p);
    EXPECT_TRUE(holds(Condition::kPheromoneDetected, p, Fov::kNarrow)) << d;
    const rm41::Blob out{Colour::kMagenta, 0.0f, d < 10 ? next_down(d) : next_up(d)};
    rm41::summarise_blobs(&out, 1, p);
    EXPECT_FALSE(holds(Condition::kPheromoneDetected, p, Fov::kOmni)) << d;
  }
}

TEST(Conditions, UnknownConditionNeverHolds) {
  EXPECT_FALSE(holds(static_cast<Condition>(6), quiet()));
}

// --- Pheromone output ----------------------------------------------------------------------------

TEST(Pheromone, LevelsMapToTheReferenceUvCommands) {
  Outputs o{};
  set_pheromone(rm41::Pheromone::kNone, o);
  EXPECT_EQ(o.pheromone, rm41::Pheromone::kNone);
  EXPECT_EQ(o.uv.led_count, 0);
  EXPECT_EQ(o.uv.brightness, 0);
  set_pheromone(rm41::Pheromone::kThin, o);
  EXPECT_EQ(o.pheromone, rm41::Pheromone::kThin);
  EXPECT_EQ(o.uv.led_count, 3);
  EXPECT_EQ(o.uv.brightness, 255);
  set_pheromone(rm41::Pheromone::kThick, o);
  EXPECT_EQ(o.uv.led_count, 9);
  EXPECT_EQ(o.uv.brightness, 255);
  set_pheromone(static_cast<rm41::Pheromone>(3), o);
  EXPECT_EQ(o.pheromone, rm41::Pheromone::kNone);
  EXPECT_EQ(o.uv.led_count, 0);
}

}  // namespace
}  // namespace phormica::pfsm
