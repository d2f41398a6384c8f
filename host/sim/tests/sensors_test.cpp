// Proximity rays and ground sensors against known geometry, noise off unless stated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "phormica/sim/rng.h"

#include "test_util.h"
#include "world_state.h"

namespace phormica::sim {
namespace {

rm41::Perception sense(World& w, int robot) {
  rm41::Perception p{};
  w.begin_step();
  w.perceive(robot, Needs{}, p);
  return p;
}

TEST(Proximity, CalibrationPolynomial) {
  // 298.701 d^2 - 36.8961 d + 1.08212, clipped to [0, 1]; 0 beyond 0.05 m.
  EXPECT_FLOAT_EQ(proximity_reading(0.01), 0.7430291f);  // 0.0298701 - 0.368961 + 1.08212
  EXPECT_FLOAT_EQ(proximity_reading(0.02), 0.4636784f);  // 0.1194804 - 0.737922 + 1.08212
  EXPECT_FLOAT_EQ(proximity_reading(0.0), 1.0f);         // 1.08212 clipped
  EXPECT_FLOAT_EQ(proximity_reading(0.049), 0.0f);       // -0.0053 clipped
  EXPECT_FLOAT_EQ(proximity_reading(0.06), 0.0f);
}

TEST(Proximity, RaysStartAtPiOver16Every45Degrees) {
  EXPECT_DOUBLE_EQ(proximity_ray_angle(0), M_PI / 16);
  EXPECT_DOUBLE_EQ(proximity_ray_angle(2), M_PI / 16 + M_PI / 2);
  EXPECT_DOUBLE_EQ(proximity_ray_angle(7), M_PI / 16 + 7 * M_PI / 4);
}

TEST(Proximity, WallAtAKnownDistance) {
  World w(compile(test::habanero_mission(1, 10, "{\"name\": \"aggregation\"}")), 1,
          WorldOptions{false});
  // Heading 15 pi / 16 puts ray 0 at pi: straight at the left wall, whose inner face is at
  // x = -0.56. Centre at x = -0.504: the ray starts at -0.540, 0.02 m from the face.
  w.place({Pose{-0.504, 0.0, 15 * M_PI / 16}});
  rm41::Perception p = sense(w, 0);
  EXPECT_NEAR(p.proximity[0], 0.4636784f, 1e-5);
  // Rays 1 and 7 at pi +- pi/4 start at x = -0.504 - 0.036 cos(pi/4) = -0.529456, 0.030544 m
  // from the face, and meet it after 0.030544 / cos(pi/4) = 0.0431960 m:
  // 298.701 x 0.00186589 - 36.8961 x 0.0431960 + 1.08212 = 0.0457010.
  EXPECT_NEAR(p.proximity[1], 0.0457010f, 1e-5);
  EXPECT_NEAR(p.proximity[7], 0.0457010f, 1e-5);
  for (int k : {2, 3, 4, 5, 6}) EXPECT_EQ(p.proximity[k], 0.0f) << k;
}

TEST(Proximity, AnotherRobotAtAKnownDistance) {
  World w(compile(test::habanero_mission(2, 10, "{\"name\": \"aggregation\"}")), 1,
          WorldOptions{false});
  // Robot 1 on ray 2 of robot 0, its surface 0.01 m from the sensor: centre distance
  // 0.036 + 0.01 + 0.035 = 0.081 m.
  double a = proximity_ray_angle(2);
  w.place({Pose{0, 0, 0}, Pose{0.081 * std::cos(a), 0.081 * std::sin(a), 0}});
  rm41::Perception p = sense(w, 0);
  EXPECT_NEAR(p.proximity[2], 0.7430291f, 1e-5);
  EXPECT_EQ(p.proximity[0], 0.0f);
}

TEST(Proximity, NoiseIsUniformFivePercentClipped) {
  World w(compile(test::habanero_mission(1, 120, "{\"name\": \"aggregation\"}")), 3);
  w.place({Pose{-0.504, 0.0, 15 * M_PI / 16}});
  double lo = 1, hi = 0, lo0 = 1, hi0 = 0;
  for (int t = 0; t < 500; ++t) {
    rm41::Perception p = sense(w, 0);
    lo = std::min(lo, double(p.proximity[0])), hi = std::max(hi, double(p.proximity[0]));
    lo0 = std::min(lo0, double(p.proximity[4])), hi0 = std::max(hi0, double(p.proximity[4]));
    rm41::Outputs still{};
    w.act(&still);
  }
  EXPECT_GE(lo, 0.4636784 - 0.05 - 1e-6);
  EXPECT_LE(hi, 0.4636784 + 0.05 + 1e-6);
  EXPECT_LT(lo, 0.4636784 - 0.04);  // the range is used
  EXPECT_GT(hi, 0.4636784 + 0.04);
  EXPECT_EQ(lo0, 0.0);  // nothing seen: noise clipped at 0
  EXPECT_GT(hi0, 0.04);
}

// The vector ray kernels against the ray-by-ray one, bit for bit, on crowds dropped anywhere in
// the arena's bounding box (by walls, in corners, bodies overlapping: every branch of the ray
// tests, including rays that start inside a wall or another robot).
TEST(Proximity, RayKernelsGiveTheSameBits) {
  struct Restore {
    ~Restore() { set_ray_kernel(RayKernel::kBest); }
  } restore;
  int hits = 0, inside = 0, kernels = 0;
  for (const char* name : {"decision_making", "rendezvous_point_gate", "scal_stop_s_22"}) {
    SCOPED_TRACE(name);
    auto cm = test::builtin(name);
    Rng rng(42);
    for (int trial = 0; trial < 300; ++trial) {
      World w(cm, 1, WorldOptions{false});
      const double cx = rng.uniform(cm->min_x, cm->max_x), cy = rng.uniform(cm->min_y, cm->max_y);
      std::vector<Pose> poses;
      for (int i = 0; i < w.robots(); ++i) {
        poses.push_back(Pose{cx + rng.uniform(-0.12, 0.12), cy + rng.uniform(-0.12, 0.12),
                             rng.uniform(-M_PI, M_PI)});
      }
      w.place(poses);
      w.begin_step();
      for (int i = 0; i < w.robots(); ++i) {
        rm41::Perception want{};
        ASSERT_TRUE(set_ray_kernel(RayKernel::kScalar));
        w.perceive(i, Needs{}, want);
        for (RayKernel k : {RayKernel::kBaseline, RayKernel::kBest}) {
          if (!set_ray_kernel(k)) continue;  // the same as the scalar one here
          ++kernels;
          rm41::Perception got{};
          w.perceive(i, Needs{}, got);
          EXPECT_EQ(std::memcmp(want.proximity, got.proximity, sizeof got.proximity), 0)
              << "trial " << trial << " robot " << i;
        }
        for (float v : want.proximity) hits += v > 0, inside += v == 1.0f;
      }
    }
  }
  EXPECT_GT(kernels, 0);
  EXPECT_GT(hits, 3000);  // the crowds do exercise the rays
  EXPECT_GT(inside, 100);
}

const char* kPatch =
    "\"floor\": {\"patches\": [{\"shape\": \"rect\", \"x\": [-0.375, -0.255], "
    "\"y\": [-0.645, -0.525], \"grey\": 0}, {\"shape\": \"circle\", \"centre\": [0.2, 0.2], "
    "\"radius\": 0.1, \"grey\": 128}]}";

TEST(Ground, SensorsAcrossAPatchEdge) {
  World w(compile(test::habanero_mission(1, 10, "{\"name\": \"aggregation\"}", kPatch)), 1,
          WorldOptions{false});
  // Facing +y, the sensors (0.03, -0.009), (0.03, 0), (0.03, 0.009) of the robot frame are at
  // world x + 0.009, x, x - 0.009. Centre x = -0.38: only the first is over the patch (x >=
  // -0.375).
  w.place({Pose{-0.38, -0.62, M_PI / 2}});
  rm41::Perception p = sense(w, 0);
  EXPECT_EQ(p.ground[0], 0.0f);
  EXPECT_EQ(p.ground[1], 1.0f);
  EXPECT_EQ(p.ground[2], 1.0f);
}

TEST(Ground, GreyCircle) {
  World w(compile(test::habanero_mission(1, 10, "{\"name\": \"aggregation\"}", kPatch)), 1,
          WorldOptions{false});
  // Sensors at (0.2 + 0.03, 0.2 +- 0.009): inside the circle of radius 0.1, grey 128 / 255.
  w.place({Pose{0.2, 0.2, 0}});
  rm41::Perception p = sense(w, 0);
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(p.ground[k], 128.0f / 255.0f);
}

TEST(Ground, NoiseStaysWithinItsRange) {
  World w(compile(test::habanero_mission(1, 120, "{\"name\": \"aggregation\"}", kPatch)), 3);
  w.place({Pose{0.2, 0.2, 0}});
  const double grey = 128.0 / 255.0;
  double lo = 1, hi = 0;
  for (int t = 0; t < 300; ++t) {
    rm41::Perception p = sense(w, 0);
    for (float v : p.ground) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
    rm41::Outputs still{};
    w.act(&still);
  }
  EXPECT_GE(lo, grey - 0.05 - 1e-6);
  EXPECT_LE(hi, grey + 0.05 + 1e-6);
  EXPECT_LT(lo, grey - 0.045);
  EXPECT_GT(hi, grey + 0.045);
}

}  // namespace
}  // namespace phormica::sim
