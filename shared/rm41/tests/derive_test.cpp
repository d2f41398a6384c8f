// Derived RM 4.1 inputs: fixtures with hand-computed expectations (arithmetic in the comments).
#include "phormica/rm41/derive.h"

#include <gtest/gtest.h>
#include <math.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "phormica/rm41/dmath.h"

namespace phormica::rm41 {
namespace {

float next_up(float x) {
  return std::nextafter(x, HUGE_VALF);
}
float next_down(float x) {
  return std::nextafter(x, -HUGE_VALF);
}

Perception fresh() {
  return Perception{};
}

// --- Proximity aggregate -------------------------------------------------------------------------

TEST(ProximityAggregate, EachSensorPointsAlongItsReferenceAngle) {
  // A 0.5 reading on sensor i alone: P = 0.5 * (cos a_i, sin a_i), scaling by 0.5 is exact, so P
  // equals half the float-rounded libm values.
  for (int i = 0; i < kProximityCount; ++i) {
    float readings[kProximityCount] = {};
    readings[i] = 0.5f;
    Perception p = fresh();
    aggregate_proximity(readings, p);
    EXPECT_EQ(p.proximity_aggregate.x, 0.5f * static_cast<float>(::cos(kProximityAngleRad[i])))
        << i;
    EXPECT_EQ(p.proximity_aggregate.y, 0.5f * static_cast<float>(::sin(kProximityAngleRad[i])))
        << i;
  }
}

TEST(ProximityAggregate, LongerThanOneIsClippedToUnitLength) {
  // Sensors 0 (17 deg) and 7 (343 deg) at 1: sum = (0.9563061 + 0.9565757, 0.2923673 - 0.2914841)
  // = (1.9128818, 0.0008832); |sum| = 1.9128820 > 1 so P = sum / |sum| = (0.99999989, 0.00046171).
  float readings[kProximityCount] = {1.0f, 0, 0, 0, 0, 0, 0, 1.0f};
  Perception p = fresh();
  aggregate_proximity(readings, p);
  EXPECT_NEAR(p.proximity_aggregate.x, 0.99999989f, 1e-7f);
  EXPECT_NEAR(p.proximity_aggregate.y, 0.00046171f, 1e-7f);
  EXPECT_NEAR(dmath::length(p.proximity_aggregate.x, p.proximity_aggregate.y), 1.0, 1e-7);
}

TEST(ProximityAggregate, ShorterThanOneIsKept) {
  // Sensors 2 (90 deg) and 5 (270 deg, really 270.0135 deg: pi/0.6667) at 1: y = 1 - 1 = 0,
  // x = 6.1e-17 - 0.000235607673 = -0.000235607673: a short vector, not clipped.
  float readings[kProximityCount] = {0, 0, 1.0f, 0, 0, 1.0f, 0, 0};
  Perception p = fresh();
  aggregate_proximity(readings, p);
  EXPECT_EQ(p.proximity_aggregate.x, -0.000235607673f);
  EXPECT_EQ(p.proximity_aggregate.y, 0.0f);
}

TEST(ProximityAggregate, ClippedExactlyWhenTheLengthIsAboveOne) {
  // The root is taken only for sums of squares above 1; swept across |sum| = 1 with two sensors
  // (0 and 1, 45 degrees apart), the result is the one of the unconditional root and division.
  int clipped = 0;
  for (float a = 0.5f; a <= 0.6f; a += 1.0f / 4096) {
    for (float b = 0.5f; b <= 0.6f; b += 1.0f / 4096) {
      float readings[kProximityCount] = {a, b, 0, 0, 0, 0, 0, 0};
      Perception p = fresh();
      aggregate_proximity(readings, p);
      float x = a * static_cast<float>(::cos(kProximityAngleRad[0])) +
                b * static_cast<float>(::cos(kProximityAngleRad[1]));
      float y = a * static_cast<float>(::sin(kProximityAngleRad[0])) +
                b * static_cast<float>(::sin(kProximityAngleRad[1]));
      const double len = std::sqrt(static_cast<double>(x) * x + static_cast<double>(y) * y);
      if (len > 1.0) {
        x = static_cast<float>(x / len), y = static_cast<float>(y / len);
        ++clipped;
      }
      ASSERT_EQ(p.proximity_aggregate.x, x) << a << " " << b;
      ASSERT_EQ(p.proximity_aggregate.y, y) << a << " " << b;
    }
  }
  EXPECT_GT(clipped, 1000);
  EXPECT_LT(clipped, 410 * 410 - 1000);
}

TEST(ProximityAggregate, ReadingsAreClampedAndNanReadsAsNothing) {
  float readings[kProximityCount] = {NAN, -0.5f, 2.0f, 0.25f, 0, 0, 0, 0};
  Perception p = fresh();
  aggregate_proximity(readings, p);
  EXPECT_EQ(p.proximity[0], 0.0f);
  EXPECT_EQ(p.proximity[1], 0.0f);
  EXPECT_EQ(p.proximity[2], 1.0f);
  EXPECT_EQ(p.proximity[3], 0.25f);
  // Only sensor 2 at 1 and sensor 3 at 0.25: (6e-17 - 0.2165064, 1 + 0.125) = (-0.2165064, 1.125),
  // |.| = 1.1456 > 1: clipped to (-0.18899, 0.98198).
  EXPECT_NEAR(p.proximity_aggregate.x, -0.2165064f / 1.1456439f, 1e-6f);
  EXPECT_NEAR(p.proximity_aggregate.y, 1.125f / 1.1456439f, 1e-6f);
}

TEST(ProximityAggregate, AllZeroIsTheZeroVector) {
  float readings[kProximityCount] = {};
  Perception p = fresh();
  aggregate_proximity(readings, p);
  EXPECT_EQ(p.proximity_aggregate.x, 0.0f);
  EXPECT_EQ(p.proximity_aggregate.y, 0.0f);
}

// --- Ground window -------------------------------------------------------------------------------

// Feeds the same three readings for `steps` steps and returns the readings of each step.
std::vector<float> run_ground(GroundWindow& w, float l, float c, float r, int steps) {
  std::vector<float> readings;
  for (int i = 0; i < steps; ++i) {
    const float g[kGroundCount] = {l, c, r};
    Perception p = fresh();
    update_ground(w, g, p);
    readings.push_back(p.ground_reading);
  }
  return readings;
}

TEST(GroundWindow, BlackFloorFromTheStartReadsWhiteThenGrayThenBlack) {
  // Window slots on step k: steps k-4..k, steps <= 2 (and before the episode) white.
  //   step 1, 2: 15 white                          -> 1.0
  //   step 3:    4 white slots (12) + 3 black      -> 1.0 (12 white > 10)
  //   step 4:    9 white + 6 black                 -> 0.5
  //   step 5:    6 white + 9 black                 -> 0.5
  //   step 6:    3 white (step 2) + 12 black       -> 0.0
  //   step 7:    15 black                          -> 0.0
  GroundWindow w;
  reset_ground_window(w);
  EXPECT_EQ(run_ground(w, 0.0f, 0.0f, 0.0f, 7),
            (std::vector<float>{1.0f, 1.0f, 1.0f, 0.5f, 0.5f, 0.0f, 0.0f}));
}

TEST(GroundWindow, FirstFloorCheckSeesWhiteWhateverTheFloor) {
  // Step 2 is the earliest floor check (the entry step tests no condition): all white there and on
  // step 3, for a black or a gray floor alike.
  for (float floor : {0.0f, 0.5f, 0.05f}) {
    GroundWindow w;
    reset_ground_window(w);
    const std::vector<float> r = run_ground(w, floor, floor, floor, 3);
    EXPECT_EQ(r[1], 1.0f) << floor;
    EXPECT_EQ(r[2], 1.0f) << floor;
  }
}

TEST(GroundWindow, GrayFloorReadsGrayOnceTheWhitePaddingIsOutnumbered) {
  // 0.5 is neither black nor white. Step 4: 9 white + 6 gray -> 0.5; from step 7: 15 gray -> 0.5.
  GroundWindow w;
  reset_ground_window(w);
  const std::vector<float> r = run_ground(w, 0.5f, 0.5f, 0.5f, 8);
  EXPECT_EQ(r, (std::vector<float>{1.0f, 1.0f, 1.0f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f}));
}

TEST(GroundWindow, ThresholdsAreStrictAtPointOneAndPointNineFive) {
  // 0.1f (0.10000000149) is above 0.1: not black; the float below it is black.
  // 0.95f (0.94999999) is below 0.95: not white; the float above it is white.
  struct Case {
    float value;
    float expected;
  };
  const Case cases[] = {{0.1f, 0.5f},  {next_down(0.1f), 0.0f},
                        {0.95f, 0.5f}, {next_up(0.95f), 1.0f},
                        {0.0f, 0.0f},  {1.0f, 1.0f}};
  for (const Case& c : cases) {
    GroundWindow w;
    reset_ground_window(w);
    // 7 steps flush the white start out of the window: 15 values equal to c.value.
    EXPECT_EQ(run_ground(w, c.value, c.value, c.value, 7).back(), c.expected) << c.value;
  }
}

TEST(GroundWindow, MoreThanTenOfFifteenDecides) {
  // Steady state, per step left/centre/right. 11 black of 15 -> black; exactly 10 black -> gray.
  // Steps 3..7 (the window on step 7): 3 steps (0, 0, 0) + 2 steps (0, 1, 1) -> 9 + 2 = 11 black,
  // 4 white.
  GroundWindow w;
  reset_ground_window(w);
  run_ground(w, 0, 0, 0, 5);  // steps 1..5; steps 3, 4, 5 black x3
  EXPECT_EQ(run_ground(w, 0, 1, 1, 2).back(), 0.0f);
  // Step 8: steps 4, 5 (6 black), 6, 7 (2 black, 4 white), 8 (0, 1, 1): 9 black, 6 white -> gray.
  EXPECT_EQ(run_ground(w, 0, 1, 1, 1).back(), 0.5f);
  // Step 9 (1, 1, 1): steps 5 (3 black), 6..8 (3 black, 6 white), 9 (3 white): 6 black, 9 white.
  EXPECT_EQ(run_ground(w, 1, 1, 1, 1).back(), 0.5f);
  // Steps 6..10 with step 10 white: (0,1,1) x3 and (1,1,1) x2 = 3 black, 12 white -> white.
  EXPECT_EQ(run_ground(w, 1, 1, 1, 1).back(), 1.0f);
}

TEST(GroundWindow, ResetRestartsTheWhiteStart) {
  GroundWindow w;
  reset_ground_window(w);
  run_ground(w, 0, 0, 0, 9);
  reset_ground_window(w);
  EXPECT_EQ(run_ground(w, 0, 0, 0, 2), (std::vector<float>{1.0f, 1.0f}));
}

TEST(GroundWindow, SameReadingAsRecountingTheLastFifteenValues) {
  // Long sequences of values at and around the thresholds (and NaN, out-of-range values), against
  // a plain recount of the 15 values the reference model keeps: the last 5 steps, with the steps
  // before the episode and its steps 1 and 2 white.
  const float pool[] = {0.0f, next_down(0.1f), 0.1f, 0.5f, 0.95f, next_up(0.95f),
                        1.0f, -2.0f,           3.0f, NAN,  0.05f, 0.99f};
  uint32_t state = 12345;
  const auto draw = [&] {
    state = state * 1664525u + 1013904223u;  // Numerical Recipes LCG
    return pool[(state >> 16) % (sizeof pool / sizeof pool[0])];
  };
  int seen[3] = {0, 0, 0};  // black, gray, white readings
  for (int episode = 0; episode < 20; ++episode) {
    GroundWindow w;
    reset_ground_window(w);
    std::vector<std::vector<float>> history;
    for (int step = 1; step <= 300; ++step) {
      std::vector<float> g = {draw(), draw(), draw()};
      // Episodes of mostly one class, so that both majorities are reached.
      if (episode % 3 == 1 && step % 4 != 0) g = {0.0f, 0.05f, next_down(0.1f)};
      if (episode % 3 == 2 && step % 4 != 0) g = {1.0f, 0.99f, next_up(0.95f)};
      history.push_back(step <= 2 ? std::vector<float>{1.0f, 1.0f, 1.0f} : g);
      int black = 0, white = 0;
      for (int k = 0; k < 5; ++k) {
        const int at = static_cast<int>(history.size()) - 1 - k;
        for (int j = 0; j < 3; ++j) {
          float v = at >= 0 ? history[static_cast<size_t>(at)][static_cast<size_t>(j)] : 1.0f;
          if (std::isnan(v)) v = 0.5f;
          black += v < 0.1;
          white += v > 0.95;
        }
      }
      const float expected = black > 10 ? 0.0f : (white > 10 ? 1.0f : 0.5f);
      Perception p = fresh();
      update_ground(w, g.data(), p);
      ASSERT_EQ(p.ground_reading, expected) << "episode " << episode << " step " << step;
      ++seen[static_cast<int>(expected * 2)];
    }
  }
  EXPECT_GT(seen[0], 100);
  EXPECT_GT(seen[1], 100);
  EXPECT_GT(seen[2], 100);
}

TEST(GroundWindow, RawReadingsAreReportedAndSanitised) {
  GroundWindow w;
  reset_ground_window(w);
  const float g[kGroundCount] = {0.25f, NAN, 7.0f};
  Perception p = fresh();
  update_ground(w, g, p);
  EXPECT_EQ(p.ground[0], 0.25f);
  EXPECT_EQ(p.ground[1], 0.5f);
  EXPECT_EQ(p.ground[2], 1.0f);
}

// --- Blob summaries ------------------------------------------------------------------------------

Perception summarise(std::initializer_list<Blob> blobs) {
  std::vector<Blob> v(blobs);
  Perception p = fresh();
  summarise_blobs(v.data(), static_cast<uint16_t>(v.size()), p);
  return p;
}

const ColourSummary& of(const Perception& p, Colour c) {
  return p.colours[static_cast<int>(c)];
}

TEST(Blobs, NoBlobGivesZeroSummaries) {
  const Perception p = summarise({});
  for (const ColourSummary& s : p.colours) {
    EXPECT_EQ(s.count_omni, 0);
    EXPECT_EQ(s.count_narrow, 0);
    EXPECT_EQ(s.sum_omni.x, 0.0f);
    EXPECT_EQ(s.sum_omni.y, 0.0f);
    EXPECT_EQ(s.sum_narrow.x, 0.0f);
  }
}

TEST(Blobs, RangeIncludesExactlyFourPointFiveAndThirty) {
  // Weights 1 / (d + 1): 1/5.5 = 0.181818187f, 1/31 = 0.0322580636f; bearing 0: (w, 0).
  const Perception p = summarise({{Colour::kGreen, 0.0f, 4.5f},
                                  {Colour::kBlue, 0.0f, 30.0f},
                                  {Colour::kRed, 0.0f, next_down(4.5f)},
                                  {Colour::kCyan, 0.0f, next_up(30.0f)}});
  EXPECT_EQ(of(p, Colour::kGreen).count_omni, 1);
  EXPECT_EQ(of(p, Colour::kGreen).sum_omni.x, 1.0f / 5.5f);
  EXPECT_EQ(of(p, Colour::kGreen).sum_omni.y, 0.0f);
  EXPECT_EQ(of(p, Colour::kBlue).count_omni, 1);
  EXPECT_EQ(of(p, Colour::kBlue).sum_omni.x, 1.0f / 31.0f);
  EXPECT_EQ(of(p, Colour::kRed).count_omni, 0);
  EXPECT_EQ(of(p, Colour::kCyan).count_omni, 0);
}

TEST(Blobs, NarrowWindowIncludesExactlyPlusMinusPointTwoSix) {
  // 0.26f is the float nearest 0.26 (below it): inside; the next float up is outside the narrow
  // window but still omni.
  const Perception p = summarise({{Colour::kGreen, 0.26f, 10.0f},
                                  {Colour::kGreen, -0.26f, 10.0f},
                                  {Colour::kBlue, next_up(0.26f), 10.0f},
                                  {Colour::kBlue, -next_up(0.26f), 10.0f}});
  EXPECT_EQ(of(p, Colour::kGreen).count_narrow, 2);
  EXPECT_EQ(of(p, Colour::kGreen).count_omni, 2);
  EXPECT_EQ(of(p, Colour::kBlue).count_narrow, 0);
  EXPECT_EQ(of(p, Colour::kBlue).count_omni, 2);
  // +-0.26 with equal weights 1/11: the y parts cancel exactly (sin is odd bit for bit), x adds up
  // to 2 cos(0.26) / 11 = 2 * 0.966390 / 11 = 0.175707.
  EXPECT_EQ(of(p, Colour::kGreen).sum_narrow.y, 0.0f);
  EXPECT_NEAR(of(p, Colour::kGreen).sum_narrow.x, 0.175707f, 1e-6f);
  EXPECT_EQ(of(p, Colour::kGreen).sum_narrow.x, of(p, Colour::kGreen).sum_omni.x);
}

TEST(Blobs, PolarWeightAtAQuarterTurn) {
  // d = 9: weight 0.1f; bearing float(pi/2) = 1.57079637: cos = -4.371139e-8, sin = 1.
  const Perception p = summarise({{Colour::kYellow, 1.57079637f, 9.0f}});
  EXPECT_NEAR(of(p, Colour::kYellow).sum_omni.x, 0.1f * -4.371139e-8f, 1e-15f);
  EXPECT_EQ(of(p, Colour::kYellow).sum_omni.y, 0.1f);
  EXPECT_EQ(of(p, Colour::kYellow).count_narrow, 0);
}

TEST(Blobs, InvalidBlobsAreIgnored) {
  const Perception p = summarise({{static_cast<Colour>(6), 0.0f, 10.0f},
                                  {static_cast<Colour>(200), 0.0f, 10.0f},
                                  {Colour::kRed, NAN, 10.0f},
                                  {Colour::kRed, HUGE_VALF, 10.0f},
                                  {Colour::kRed, 0.0f, NAN}});
  for (const ColourSummary& s : p.colours) EXPECT_EQ(s.count_omni, 0);
}

TEST(Blobs, SummaryIsResetEachCall) {
  Perception p = fresh();
  const Blob b{Colour::kMagenta, 0.0f, 10.0f};
  summarise_blobs(&b, 1, p);
  summarise_blobs(&b, 1, p);
  EXPECT_EQ(of(p, Colour::kMagenta).count_omni, 1);
  EXPECT_EQ(of(p, Colour::kMagenta).sum_omni.x, 1.0f / 11.0f);
}

TEST(Derive, CombinesTheThreeAndClampsTheBlobCount) {
  static Inputs in{};  // 7 kB: not on the stack
  in.proximity[0] = 0.5f;
  in.ground[0] = in.ground[1] = in.ground[2] = 0.0f;
  in.blob_count = 65535;  // more than kMaxBlobs: only the 600 entries of the array are read
  for (Blob& b : in.blobs) b = Blob{Colour::kBlue, 0.0f, 9.0f};
  GroundWindow w;
  reset_ground_window(w);
  Perception p = fresh();
  derive(in, w, p);
  EXPECT_EQ(p.proximity_aggregate.x, 0.5f * 0.9563061f);
  EXPECT_EQ(p.ground_reading, 1.0f);  // step 1: white start
  EXPECT_EQ(of(p, Colour::kBlue).count_omni, kMaxBlobs);
  EXPECT_EQ(of(p, Colour::kBlue).count_narrow, kMaxBlobs);
}

}  // namespace
}  // namespace phormica::rm41
