// Simulator benchmarks (docs/performance.md, "Simulator"):
//   one DECISION MAKING run (8 robots, 1800 steps) with a 4-state controller that lays pheromone,
//   single-threaded; the same with the Random-Walk baseline; runs per second on 1 and 2 threads;
//   the cost per robot-step in the scalability arenas (8, 22, 56 robots).
#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>
#include <vector>

#include "phormica/sim/evaluate.h"
#include "phormica/sim/mission_io.h"
#include "sample_controllers.h"

namespace {

using namespace phormica::sim;

void run_mission(benchmark::State& state, const char* mission, const std::vector<uint8_t>& blob) {
  auto m = compile(load_mission(mission));
  uint64_t seed = 1;
  double robot_steps = 0;
  for (auto _ : state) {
    Result r = evaluate(m, blob.data(), blob.size(), seed++);
    if (r.status != Status::kOk) {
      state.SkipWithError(describe(r.status));
      return;
    }
    benchmark::DoNotOptimize(r.score);
    robot_steps += static_cast<double>(mission_of(*m).robots) * mission_of(*m).steps;
  }
  // Robot-steps per second of CPU time; 1e9 / this = ns per robot-step.
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(robot_steps, benchmark::Counter::kIsRate);
}

void BM_DecisionMaking4State(benchmark::State& state) {
  run_mission(state, "decision_making", samples::four_state_pheromone());
}
BENCHMARK(BM_DecisionMaking4State)->Unit(benchmark::kMillisecond);

void BM_DecisionMakingRandomWalk(benchmark::State& state) {
  run_mission(state, "decision_making", samples::random_walk());
}
BENCHMARK(BM_DecisionMakingRandomWalk)->Unit(benchmark::kMillisecond);

// A 4-state controller from a real design: `phormica compare --missions decision_making
// --methods habanero,random-walk --designs 3 --budget 100000 --seed 1`, design 2 (design seed
// 10137329052684432620; docs/design.md section 10). It lays thin and thick pheromone and reads it
// (go-to-pheromone, avoid-pheromone, pheromone-detected):
//   --nstates 4 --s0 5 --fov0 1 --phe0 0 --n0 3 --n0x0 2 --c0x0 0 --p0x0 0.76 --n0x1 0 --c0x1 5
//   --p0x1 0.2 --f0x1 1 --l0x1 3 --n0x2 1 --c0x2 0 --p0x2 0.45 --s1 4 --phe1 1 --n1 2 --n1x0 1
//   --c1x0 5 --p1x0 0.7 --f1x0 0 --l1x0 3 --n1x1 0 --c1x1 0 --p1x1 0.39 --s2 3 --fov2 0 --clr2 2
//   --phe2 2 --n2 1 --n2x0 1 --c2x0 3 --p2x0 0.33 --s3 6 --fov3 0 --phe3 2 --n3 4 --n3x0 0
//   --c3x0 5 --p3x0 0.84 --f3x0 1 --l3x0 3 --n3x1 2 --c3x1 3 --p3x1 0.53 --n3x2 0 --c3x2 1
//   --p3x2 0.98 --n3x3 1 --c3x3 6 --p3x3 0.91 --f3x3 1
const std::vector<uint8_t> kDesigned4State = {
    0x50, 0x68, 0x01, 0x00, 0x01, 0x16, 0x00, 0x77, 0xc8, 0x94, 0xbc, 0x4c, 0x61, 0x4a, 0x82, 0xd8,
    0xaa, 0x46, 0x20, 0x27, 0x70, 0x95, 0xa1, 0xd2, 0x12, 0xa5, 0x4d, 0xa8, 0x71, 0x36, 0xdc};

void BM_DecisionMakingDesigned4State(benchmark::State& state) {
  run_mission(state, "decision_making", kDesigned4State);
}
BENCHMARK(BM_DecisionMakingDesigned4State)->Unit(benchmark::kMillisecond);

// Runs per second with T threads each evaluating its own seeds, as the design loop does.
void BM_RunsPerSecond(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  auto m = compile(load_mission("decision_making"));
  auto blob = samples::four_state_pheromone();
  const int runs_per_thread = 8;
  for (auto _ : state) {
    std::atomic<uint64_t> next{1};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&] {
        for (int k = 0; k < runs_per_thread; ++k) {
          Result r = evaluate(m, blob.data(), blob.size(), next++);
          benchmark::DoNotOptimize(r.score);
        }
      });
    }
    for (auto& t : pool) t.join();
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(threads * runs_per_thread) * state.iterations(),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RunsPerSecond)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Scalability(benchmark::State& state, const char* mission) {
  run_mission(state, mission, samples::four_state_pheromone());
}
BENCHMARK_CAPTURE(BM_Scalability, dm_s_8, "scal_decision_making_s_8")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scalability, dm_m_22, "scal_decision_making_m_22")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scalability, dm_l_56, "scal_decision_making_l_56")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scalability, dm_s_56, "scal_decision_making_s_56")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scalability, agg_l_56, "scal_aggregation_l_56")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
