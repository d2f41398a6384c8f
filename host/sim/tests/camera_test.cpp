// The omnidirectional camera: LEDs and pheromone cells, range, occlusion, and the agreement of
// the fast summary with the blob list that the robot's own derivation summarises.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "compiled.h"
#include "phormica/rm41/derive.h"
#include "phormica/sim/rng.h"
#include "test_util.h"
#include "world_state.h"

namespace phormica::sim {
namespace {

constexpr int kBlue = static_cast<int>(rm41::Colour::kBlue);
constexpr int kMagenta = static_cast<int>(rm41::Colour::kMagenta);

rm41::Perception sense(World& w, int robot) {
  rm41::Perception p{};
  w.begin_step();
  w.perceive(robot, Needs{}, p);
  return p;
}

// `count` thick discs (0.045 m) around points drawn uniformly in the arena's bounding box.
void lay_at_random(World& w, uint64_t rng_seed, int count) {
  const CompiledMission& cm = w.compiled();
  Rng rng(rng_seed);
  for (int k = 0; k < count; ++k) {
    w.lay_pheromone_at(rng.uniform(cm.min_x, cm.max_x), rng.uniform(cm.min_y, cm.max_y), 0.045);
  }
}

Mission lit_block_2(int robots) {
  return test::habanero_mission(
      robots, 10, "{\"name\": \"aggregation\"}",
      "\"lights\": {\"initial\": [{\"blocks\": [\"block_2\"], \"colour\": \"blue\"}]}");
}

TEST(Camera, SeesBothLedsOfALitBlockWithTheirBearings) {
  World w(compile(lit_block_2(1)), 1, WorldOptions{false});
  // Block 2 at (0, 0.81), yaw -90: LEDs at (+-0.0625, 0.81 - 0.0075) = (+-0.0625, 0.8025).
  // Robot at (0, 0.6) facing +y: offsets (+-0.0625, 0.2025), d = 0.211926 m = 21.19 cm, in range;
  // robot frame (x forward = world y): (0.2025, -+0.0625). Sum = 2 x 0.2025 / d / (21.1926 + 1).
  w.place({Pose{0, 0.6, M_PI / 2}});
  rm41::Perception p = sense(w, 0);
  const rm41::ColourSummary& b = p.colours[kBlue];
  double d = std::hypot(0.0625, 0.2025);
  EXPECT_EQ(b.count_omni, 2);
  EXPECT_NEAR(b.sum_omni.x, 2 * 0.2025 / d / (100 * d + 1), 1e-6);
  EXPECT_NEAR(b.sum_omni.y, 0.0, 1e-6);
  // Bearing atan(0.0625 / 0.2025) = 0.2993 rad > 0.26: outside the narrow window.
  EXPECT_EQ(b.count_narrow, 0);
  EXPECT_EQ(p.colours[kMagenta].count_omni, 0);
}

TEST(Camera, NarrowWindowAndRange) {
  World w(compile(lit_block_2(1)), 1, WorldOptions{false});
  // From (0.0625, 0.55) facing +y: LED (0.0625, 0.8025) straight ahead at 25.25 cm (narrow);
  // LED (-0.0625, 0.8025) at bearing atan(0.125 / 0.2525) = 0.46 rad (omni only).
  w.place({Pose{0.0625, 0.55, M_PI / 2}});
  rm41::Perception p = sense(w, 0);
  EXPECT_EQ(p.colours[kBlue].count_omni, 2);
  EXPECT_EQ(p.colours[kBlue].count_narrow, 1);
  EXPECT_NEAR(p.colours[kBlue].sum_narrow.x, 1 / (25.25 + 1), 1e-6);
  // From 0.31 m away the block is out of range (30 cm).
  World far(compile(lit_block_2(1)), 1, WorldOptions{false});
  far.place({Pose{0.0625, 0.8025 - 0.31, M_PI / 2}});
  EXPECT_EQ(sense(far, 0).colours[kBlue].count_narrow, 0);
}

TEST(Camera, RobotBetweenCameraAndLedHidesIt) {
  // Camera robot at (0.0625, 0.55); LED at (0.0625, 0.8025, 0.067). The ray is below the
  // bodies' top (0.076 m) only for t >= (0.122 - 0.076) / (0.122 - 0.067) = 0.836, i.e.
  // y >= 0.761: a robot at y = 0.765 on the line hides the LED...
  World w(compile(lit_block_2(2)), 1, WorldOptions{false});
  w.place({Pose{0.0625, 0.55, M_PI / 2}, Pose{0.0625, 0.765, 0}});
  rm41::Perception p = sense(w, 0);
  EXPECT_EQ(p.colours[kBlue].count_narrow, 0);
  EXPECT_EQ(p.colours[kBlue].count_omni, 1);  // the other LED is off the line
  // ... while one at y = 0.65, on the same line in the plane, is below the ray (the ray is at
  // z = 0.122 - 0.055 x 0.396 = 0.100 m there).
  World low(compile(lit_block_2(2)), 1, WorldOptions{false});
  low.place({Pose{0.0625, 0.55, M_PI / 2}, Pose{0.0625, 0.65, 0}});
  EXPECT_EQ(sense(low, 0).colours[kBlue].count_narrow, 1);
}

TEST(Camera, RobotHidesAPheromoneCellBehindIt) {
  // Cell (24, 27) is centred at (0.165, 0.015); a radius of 1 mm marks it alone.
  auto cm = compile(test::habanero_mission(2, 10, "{\"name\": \"aggregation\"}"));
  auto seen = [&](Pose other) {
    World w(cm, 1, WorldOptions{false});
    w.place({Pose{0, 0.015, 0}, other});
    w.lay_pheromone_at(0.165, 0.015, 0.001);
    return sense(w, 0).colours[kMagenta].count_omni;
  };
  // Floor ray from z = 0.122 to 0: below 0.076 from t = 0.377, x >= 0.062; a robot at
  // x = 0.10 on the line covers x in [0.065, 0.135].
  EXPECT_EQ(seen(Pose{0.10, 0.015, 0}), 0);
  EXPECT_EQ(seen(Pose{0.10, 0.065, 0}), 1);  // 5 cm beside the line: visible
  EXPECT_EQ(seen(Pose{-0.2, 0.015, 0}), 1);  // behind the camera
  World w(cm, 1, WorldOptions{false});
  w.place({Pose{0, 0.015, 0}, Pose{-0.2, 0.015, 0}});
  w.lay_pheromone_at(0.165, 0.015, 0.001);
  rm41::Perception p = sense(w, 0);
  // Straight ahead at 16.5 cm: weight 1 / 17.5 along +x, narrow too.
  EXPECT_NEAR(p.colours[kMagenta].sum_omni.x, 1 / 17.5, 1e-6);
  EXPECT_EQ(p.colours[kMagenta].count_narrow, 1);
}

TEST(Camera, WallWithAGateHidesWhatIsBehindIt) {
  // rendezvous_point_gate: blocks at y = 0 from x = -0.56 to -0.06 and 0.06 to 0.56. Cells at
  // (-0.195, 0.075) and (-0.015, 0.075). Every ray from y = -0.105 crosses y = 0 at 58 % of its
  // length, where it is 0.122 x 0.42 = 0.051 m above the floor: under the 0.1 m wall top.
  // From (-0.195, -0.105) both rays cross the wall (at x = -0.195 and -0.09); from
  // (-0.015, -0.105) the straight one passes the gate and the other crosses at x = -0.12.
  auto cm = test::builtin("rendezvous_point_gate");
  World w(cm, 1, WorldOptions{false});
  std::vector<Pose> poses(8);
  for (int i = 0; i < 8; ++i) poses[i] = Pose{0.3, -0.7 + 0.08 * i, 0};
  poses[0] = Pose{-0.195, -0.105, M_PI / 2};
  poses[1] = Pose{-0.015, -0.105, M_PI / 2};  // below the gate
  w.place(poses);
  w.lay_pheromone_at(-0.195, 0.075, 0.001);
  w.lay_pheromone_at(-0.015, 0.075, 0.001);
  rm41::Perception p0 = sense(w, 0);
  EXPECT_EQ(p0.colours[kMagenta].count_omni, 0);
  rm41::Perception p1{};
  w.perceive(1, Needs{}, p1);
  EXPECT_EQ(p1.colours[kMagenta].count_omni, 1);
  EXPECT_EQ(p1.colours[kMagenta].count_narrow, 1);  // straight through the gate
}

// Fast summary vs rm41::derive on the blob list, on random crowded scenes with pheromone.
TEST(Camera, FastSummaryEqualsTheBlobListSummary) {
  // scal_stop_l_22: a grid of 103 columns, two mask words per row.
  for (const char* name :
       {"decision_making", "rendezvous_point_gate", "scal_stop_s_22", "scal_stop_l_22"}) {
    SCOPED_TRACE(name);
    auto cm = test::builtin(name);
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      World w(cm, seed);
      lay_at_random(w, seed, 60);
      for (int i = 0; i < w.robots(); ++i) {  // and around every robot
        w.lay_pheromone_at(w.pose(i).x + 0.1, w.pose(i).y, 0.045);
      }
      w.begin_step();
      auto raw = std::make_unique<rm41::Inputs>();
      for (int i = 0; i < w.robots(); ++i) {
        rm41::Perception fast{}, slow{};
        w.perceive(i, Needs{}, fast);
        w.perceive_raw(i, *raw, nullptr);
        rm41::summarise_blobs(raw->blobs, raw->blob_count, slow);
        for (int c = 0; c < rm41::kColourCount; ++c) {
          const auto &f = fast.colours[c], &s = slow.colours[c];
          ASSERT_EQ(f.count_omni, s.count_omni) << "robot " << i << " colour " << c;
          ASSERT_EQ(f.count_narrow, s.count_narrow) << "robot " << i << " colour " << c;
          EXPECT_NEAR(f.sum_omni.x, s.sum_omni.x, 1e-4);
          EXPECT_NEAR(f.sum_omni.y, s.sum_omni.y, 1e-4);
          EXPECT_NEAR(f.sum_narrow.x, s.sum_narrow.x, 1e-4);
          EXPECT_NEAR(f.sum_narrow.y, s.sum_narrow.y, 1e-4);
        }
        for (int k = 0; k < rm41::kProximityCount; ++k) {
          EXPECT_EQ(fast.proximity[k], raw->proximity[k]);  // same noise draws
        }
      }
    }
  }
}

// With nothing asked of the omni window the scan covers only the box around the narrow sector;
// the narrow window's sums and counts must keep their bits, and presence checks must answer as
// the full scan's counts (dense scan: decision_making and the
// scal_stop arenas, two mask words per row in the large one; sparse: the gate's interior wall).
TEST(Camera, NarrowAndPresenceScansAgreeWithTheFullScan) {
  int compared = 0;
  for (const char* name :
       {"decision_making", "scal_stop_s_22", "scal_stop_l_22", "rendezvous_point_gate"}) {
    SCOPED_TRACE(name);
    auto cm = test::builtin(name);
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      World w(cm, seed);
      lay_at_random(w, seed * 104729, 120);
      for (int i = 0; i < w.robots(); ++i) {  // and a trail ahead of every robot
        const Pose p = w.pose(i);
        for (double d = 0.06; d < 0.32; d += 0.03) {
          w.lay_pheromone_at(p.x + d * std::cos(p.yaw), p.y + d * std::sin(p.yaw), 0.02);
        }
      }
      w.begin_step();
      const uint8_t magenta = 1u << kMagenta;
      Needs sums{true, 0}, detect{true, 0}, detect_omni{true, 0}, detect_both{true, 0};
      sums.sums_narrow = magenta;
      detect.detect_narrow = magenta;
      detect_omni.detect_omni = magenta;
      detect_both.detect_omni = detect_both.detect_narrow = magenta;
      for (int i = 0; i < w.robots(); ++i) {
        rm41::Perception full{}, only{}, presence{}, omni{}, both{};
        w.perceive(i, Needs{}, full);
        w.perceive(i, sums, only);
        w.perceive(i, detect, presence);
        w.perceive(i, detect_omni, omni);
        w.perceive(i, detect_both, both);
        // Presence scans (rows nearest the camera first) answer as the full scan's counts.
        const int seen_omni = full.colours[kMagenta].count_omni > 0 ? 1 : 0;
        const int seen_narrow = full.colours[kMagenta].count_narrow > 0 ? 1 : 0;
        EXPECT_EQ(omni.colours[kMagenta].count_omni, seen_omni) << "robot " << i;
        EXPECT_EQ(both.colours[kMagenta].count_omni, seen_omni) << "robot " << i;
        EXPECT_EQ(both.colours[kMagenta].count_narrow, seen_narrow) << "robot " << i;
        const auto &f = full.colours[kMagenta], &o = only.colours[kMagenta];
        EXPECT_EQ(std::memcmp(&f.sum_narrow, &o.sum_narrow, sizeof f.sum_narrow), 0)
            << "robot " << i << " seed " << seed;
        EXPECT_EQ(f.count_narrow, o.count_narrow) << "robot " << i << " seed " << seed;
        EXPECT_EQ(presence.colours[kMagenta].count_narrow, f.count_narrow > 0 ? 1 : 0)
            << "robot " << i << " seed " << seed;
        compared += f.count_narrow > 0;
      }
    }
  }
  EXPECT_GT(compared, 300);  // the scenes do put pheromone in the narrow windows
}

// The dense scan's kernels (AVX2 where the processor has it, the SSE2 baseline) give the same
// bits, so a run's result does not depend on the machine. Without AVX2 both are the baseline.
TEST(Camera, DenseKernelsGiveTheSameBits) {
  struct Restore {
    ~Restore() { set_camera_kernel(CameraKernel::kBest); }
  } restore;
  int compared = 0;
  for (const char* name : {"decision_making", "scal_stop_s_22", "scal_stop_m_22"}) {
    SCOPED_TRACE(name);
    auto cm = test::builtin(name);
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      World w(cm, seed);
      lay_at_random(w, seed * 7919, 150);
      w.begin_step();
      // Both windows, and one window's sums (the kernel's one-window variants).
      const uint8_t magenta = 1u << kMagenta;
      Needs omni{true, 0}, narrow{true, 0};
      omni.sums_omni = magenta;
      narrow.sums_narrow = magenta;
      for (int i = 0; i < w.robots(); ++i) {
        for (const Needs& needs : {Needs{}, omni, narrow}) {
          rm41::Perception best{}, base{};
          ASSERT_TRUE(set_camera_kernel(CameraKernel::kBest));
          w.perceive(i, needs, best);
          if (!set_camera_kernel(CameraKernel::kBaseline)) GTEST_SKIP() << "one kernel only";
          w.perceive(i, needs, base);
          const auto &a = best.colours[kMagenta], &b = base.colours[kMagenta];
          EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "robot " << i << " seed " << seed;
          compared += a.count_omni > 0 || a.count_narrow > 0;
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);  // the scenes do exercise the scan
}

}  // namespace
}  // namespace phormica::sim
