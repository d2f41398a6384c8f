// evaluate(): decoding, determinism (checked-in hash, threads), lazy perception, the trace.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "sample_controllers.h"
#include "test_util.h"

namespace phormica::sim {
namespace {

// FNV-1a over the bit patterns of every pose of the trace and the final score.
uint64_t hash_run(const Trace& t, double score) {
  uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const Pose& p : t.poses) add(&p, sizeof p);
  add(&score, sizeof score);
  return h;
}

uint64_t run_hash(const std::shared_ptr<const CompiledMission>& m, const std::vector<uint8_t>& blob,
                  uint64_t seed, EvalOptions opt = {}) {
  Trace trace;
  Result r = evaluate(m, blob.data(), blob.size(), seed, &trace, opt);
  EXPECT_EQ(r.status, Status::kOk);
  return hash_run(trace, r.score);
}

// Regenerate after a deliberate change of the models by printing run_hash(...) here; a change
// that was not meant to alter results must leave it as it is.
constexpr uint64_t kDecisionMakingSeed42 = 0xdb4ccb667a4e1ec9;

TEST(Evaluate, DeterministicAgainstTheCheckedInHash) {
  auto m = test::builtin("decision_making");
  auto blob = samples::four_state_pheromone();
  uint64_t h = run_hash(m, blob, 42);
  EXPECT_EQ(h, run_hash(m, blob, 42));
  EXPECT_EQ(h, kDecisionMakingSeed42) << std::hex << "0x" << h;
}

TEST(Evaluate, SameHashWhileOtherRunsGoOnInOtherThreads) {
  auto m = test::builtin("decision_making");
  auto blob = samples::four_state_pheromone();
  uint64_t alone = run_hash(m, blob, 42);
  std::vector<std::thread> others;
  std::vector<double> scores(6);
  for (int k = 0; k < 3; ++k) {
    others.emplace_back([&, k] {
      for (int j = 0; j < 2; ++j) {
        scores[k * 2 + j] = evaluate(m, blob.data(), blob.size(), 100 + k * 2 + j).score;
      }
    });
  }
  uint64_t together = run_hash(m, blob, 42);
  for (auto& t : others) t.join();
  EXPECT_EQ(alone, together);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(scores[k], evaluate(m, blob.data(), blob.size(), 100 + k).score);
  }
}

TEST(Evaluate, LazyPerceptionChangesNothing) {
  // mixed_fov and Random-Walk test no floor: their runs drop the ground window too.
  for (const auto& blob :
       {samples::four_state_pheromone(), samples::mixed_fov(), samples::random_walk()}) {
    for (const char* name : {"decision_making", "stop", "rendezvous_point_gate"}) {
      auto m = test::builtin(name);
      for (uint64_t seed : {1, 2, 3}) {
        EXPECT_EQ(run_hash(m, blob, seed, EvalOptions{true, true}),
                  run_hash(m, blob, seed, EvalOptions{true, false}))
            << name << " seed " << seed << " blob of " << blob.size() << " bytes";
      }
    }
  }
}

TEST(Evaluate, TheGroundWindowIsKeptExactlyForFloorConditions) {
  const auto tests_floor_of = [](const std::vector<uint8_t>& blob) {
    pfsm::Controller c{};
    EXPECT_EQ(pfsm::decode(blob.data(), blob.size(), c).status, pfsm::DecodeStatus::kOk);
    return tests_floor(c.pfsm);
  };
  EXPECT_TRUE(tests_floor_of(samples::four_state_pheromone()));  // white floor in state 3
  EXPECT_FALSE(tests_floor_of(samples::mixed_fov()));
  EXPECT_FALSE(tests_floor_of(samples::random_walk()));
  // Each floor condition alone, on the last transition of the last state, is found.
  for (auto condition :
       {pfsm::Condition::kBlackFloor, pfsm::Condition::kGrayFloor, pfsm::Condition::kWhiteFloor}) {
    pfsm::Controller c{};
    EXPECT_EQ(pfsm::decode(samples::mixed_fov().data(), samples::mixed_fov().size(), c).status,
              pfsm::DecodeStatus::kOk);
    pfsm::State& last = c.pfsm.states[c.pfsm.state_count - 1];
    last.transitions[last.transition_count - 1].condition = condition;
    EXPECT_TRUE(tests_floor(c.pfsm)) << static_cast<int>(condition);
  }
}

TEST(Evaluate, SeedsDifferAndBadBlobsAreRefused) {
  auto m = test::builtin("decision_making");
  auto blob = samples::random_walk();
  EXPECT_NE(run_hash(m, blob, 1), run_hash(m, blob, 2));
  std::vector<uint8_t> bad = blob;
  bad[bad.size() - 1] ^= 0xFF;
  Result r = evaluate(m, bad.data(), bad.size(), 1);
  EXPECT_EQ(r.status, Status::kBadBlob);
  EXPECT_NE(r.decode.status, pfsm::DecodeStatus::kOk);
  Result empty = evaluate(m, nullptr, 0, 1);
  EXPECT_EQ(empty.status, Status::kBadBlob);
  EXPECT_EQ(empty.decode.status, pfsm::DecodeStatus::kTruncated);
}

TEST(Evaluate, StartFailureIsAStatus) {
  // 200 robots in a 0.2 x 0.2 m square cannot be placed without overlaps.
  Mission m = parse_mission(
      "{\"name\": \"jam\", \"description\": \"d\", \"arena\": \"habanero\", \"robots\": 200, "
      "\"duration_s\": 1, \"goal\": \"minimise\", \"start\": {\"formula\": \"uniform_rect\", "
      "\"x\": [-0.1, 0.1], \"y\": [-0.1, 0.1]}, \"objective\": {\"name\": \"aggregation\"}}",
      "jam.json");
  auto blob = samples::random_walk();
  EXPECT_EQ(evaluate(m, blob.data(), blob.size(), 1).status, Status::kStartFailed);
}

TEST(Evaluate, TraceHoldsTheRun) {
  auto m = test::builtin("decision_making");
  auto blob = samples::four_state_pheromone();
  Trace t;
  Result r = evaluate(m, blob.data(), blob.size(), 5, &t);
  ASSERT_EQ(t.steps, 1800);
  EXPECT_EQ(t.poses.size(), 1801u * 8);
  EXPECT_EQ(t.controller.size(), 1800u * 8);
  EXPECT_EQ(t.score.back(), r.score);
  EXPECT_EQ(t.score.front(), 0.0);
  double total = 0;
  for (double s : t.behaviour_share()) total += s;
  EXPECT_NEAR(total, 1.0, 1e-12);
  // Lights: blue on at the start, off at the end (DECISION MAKING switches at 850..900).
  EXPECT_EQ(t.block_light(0, 3), Light::kBlue);
  EXPECT_EQ(t.block_light(1800, 3), Light::kOff);
  // A robot moving from one step to the next never jumps more than 1.2 cm plus contact pushes.
  for (int s = 1; s <= t.steps; ++s) {
    for (int i = 0; i < 8; ++i) {
      EXPECT_LT(
          std::hypot(t.pose(s, i).x - t.pose(s - 1, i).x, t.pose(s, i).y - t.pose(s - 1, i).y),
          0.05);
    }
  }
}

}  // namespace
}  // namespace phormica::sim
