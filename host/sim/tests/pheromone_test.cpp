// Reference pheromone model: stencil radii and the 400-step lifetime.
#include <gtest/gtest.h>

#include "test_util.h"

namespace phormica::sim {
namespace {

constexpr int kMagenta = static_cast<int>(rm41::Colour::kMagenta);

int active_cells(const World& w) {
  const PheromoneGrid& g = mission_of(w.compiled()).arena.grid;
  int n = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) n += w.pheromone_active(c, r);
  }
  return n;
}

World parked(int robots, double duration = 60) {
  return World(compile(test::habanero_mission(robots, duration, "{\"name\": \"aggregation\"}")), 1,
               WorldOptions{false});
}

TEST(Pheromone, ThinMarksOneCellThickNine) {
  // Robot on the centre of cell (18, 26) = (-0.015, -0.015). Thin: cells within 0.02 m, only
  // its own (neighbours are 0.03 away). Thick: within 0.045 m, offsets (i, j) with
  // 0.0009 (i^2 + j^2) <= 0.002025, i.e. i^2 + j^2 <= 2.25: the 3 x 3 block.
  for (auto [phe, expected] :
       {std::pair{rm41::Pheromone::kThin, 1}, std::pair{rm41::Pheromone::kThick, 9}}) {
    World w = parked(1);
    w.place({Pose{-0.015, -0.015, 0}});
    test::step_all(w, {test::wheels(0, 0, phe)});
    EXPECT_EQ(active_cells(w), expected);
    EXPECT_TRUE(w.pheromone_active(18, 26));
  }
}

TEST(Pheromone, LastsExactly400Steps) {
  // Robot 0 lays thick on step 1 only; robot 1, 0.15 m away, counts the steps on which its
  // camera sees the trail: steps 2 .. 401, exactly 400.
  World w = parked(2);
  w.place({Pose{-0.015, -0.015, 0}, Pose{0.135, -0.015, M_PI}});
  int seen = 0, first = 0, last = 0;
  for (int t = 1; t <= 600; ++t) {
    w.begin_step();
    rm41::Perception p{};
    w.perceive(1, Needs{}, p);
    if (p.colours[kMagenta].count_omni > 0) {
      ++seen;
      if (first == 0) first = t;
      last = t;
    }
    rm41::Pheromone phe = t == 1 ? rm41::Pheromone::kThick : rm41::Pheromone::kNone;
    std::vector<rm41::Outputs> out = {test::wheels(0, 0, phe), test::wheels(0, 0)};
    w.act(out.data());
  }
  EXPECT_EQ(seen, 400);
  EXPECT_EQ(first, 2);
  EXPECT_EQ(last, 401);
}

TEST(Pheromone, LayingAgainRestartsTheTimer) {
  World w = parked(1);
  w.place({Pose{-0.015, -0.015, 0}});
  for (int t = 1; t <= 700; ++t) {
    // Lays on steps 1 and 300: the cell stays until step 300 + 400.
    bool lay = t == 1 || t == 300;
    test::step_all(w, {test::wheels(0, 0, lay ? rm41::Pheromone::kThin : rm41::Pheromone::kNone)});
    EXPECT_EQ(w.pheromone_active(18, 26), t < 700) << "after step " << t;
  }
}

TEST(Pheromone, ARobotLayingInPlaceKeepsItsCellsAsFreshLaysWould) {
  // Robot 0 stands on the centre of cell (18, 26): thin on steps 1..100, thick on 101..200, then
  // nothing; later thick on 700..709 only, after everything expired. As in LayingAgainRestarts-
  // TheTimer, a cell last laid on step L is there after step t for t < L + 400. Centre: t < 600
  // (L = 200) or 700 <= t < 1109 (L = 709); the thick ring cell (17, 26) the same from step 101.
  // Robot 1, 0.15 m away, must see the thick disc exactly while it is there (the camera reads the
  // row masks, pheromone_active the timers).
  World w = parked(2, 120);
  w.place({Pose{-0.015, -0.015, 0}, Pose{0.135, -0.015, M_PI}});
  bool there = false;
  for (int t = 1; t <= 1150; ++t) {
    w.begin_step();
    rm41::Perception p{};
    w.perceive(1, Needs{}, p);
    ASSERT_EQ(p.colours[kMagenta].count_omni > 0, there) << "step " << t;
    rm41::Pheromone phe = rm41::Pheromone::kNone;
    if (t <= 100) phe = rm41::Pheromone::kThin;
    if ((t > 100 && t <= 200) || (t >= 700 && t < 710)) phe = rm41::Pheromone::kThick;
    std::vector<rm41::Outputs> out = {test::wheels(0, 0, phe), test::wheels(0, 0)};
    w.act(out.data());
    const bool centre = t < 600 || (t >= 700 && t < 1109);
    const bool ring = (t > 100 && t < 600) || (t >= 700 && t < 1109);
    ASSERT_EQ(w.pheromone_active(18, 26), centre) << "after step " << t;
    ASSERT_EQ(w.pheromone_active(17, 26), ring) << "after step " << t;
    ASSERT_EQ(active_cells(w), ring ? 9 : (centre ? 1 : 0)) << "after step " << t;
    there = ring;  // the centre cell alone lies under robot 0, hidden from robot 1
  }
}

}  // namespace
}  // namespace phormica::sim
