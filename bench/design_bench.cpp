// What a design costs besides simulation: sampling, encoding, racing statistics and bookkeeping
// for a full 100 000-run Habanero design, with a trivial evaluator (a few hundred nanoseconds:
// decode the blob, score a handful of controller features, add seed noise) standing in for the
// simulator. Results and the command: docs/performance.md, "Design overhead". And what the
// simulation part costs: DECISION MAKING runs of controllers sampled as a design's first iteration
// samples them (uniformly from the grammar), the mix the design's speed depends on.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "phormica/design/design.h"
#include "phormica/design/habanero.h"
#include "phormica/design/rng.h"
#include "phormica/design/sampling.h"
#include "phormica/design/stats.h"
#include "phormica/pfsm/codec.h"
#include "phormica/sim/evaluate.h"
#include "phormica/sim/mission_io.h"

namespace {

using namespace phormica;
using namespace phormica::design;

// A landscape with structure (so that races eliminate as with a real mission): prefers two
// states, an exploration state with rwm near 50 and thin pheromone; plus seed noise.
double trivial_score(std::span<const uint8_t> blob, uint64_t seed) {
  pfsm::Controller c{};
  if (pfsm::decode(blob.data(), blob.size(), c).status != pfsm::DecodeStatus::kOk) return -100;
  double score = -std::fabs(c.pfsm.state_count - 2.0);
  const pfsm::State& s0 = c.pfsm.states[0];
  if (s0.behaviour == pfsm::Behaviour::kExploration) score += 1 - std::fabs(s0.rwm - 50) / 50.0;
  if (s0.pheromone == rm41::Pheromone::kThin) score += 0.5;
  Rng noise(seed ^ blob.size());
  return score + 0.3 * noise.uniform();
}

Encoder habanero_encoder(const Grammar& g) {
  const habanero::Layout layout = habanero::Layout::of(g);
  return [&g, layout](const Configuration& config) {
    return habanero::encode(habanero::to_controller(g, layout, config));
  };
}

// `count` controllers sampled uniformly from the Habanero grammar with sampling seed `seed`,
// encoded.
std::vector<std::vector<uint8_t>> sampled_blobs(uint64_t seed, int count) {
  const Grammar g = habanero::grammar();
  const Encoder encoder = habanero_encoder(g);
  Rng rng(seed);
  std::vector<std::vector<uint8_t>> blobs;
  for (int i = 0; i < count; ++i) blobs.push_back(encoder(sample_uniform(g, rng)));
  return blobs;
}

void BM_DesignOverhead(benchmark::State& state) {
  const Grammar g = habanero::grammar();
  const Encoder encoder = habanero_encoder(g);
  ThreadPoolBackend backend(trivial_score, 1);
  DesignOptions o;
  o.budget = static_cast<uint64_t>(state.range(0));
  o.seed = 1;
  uint64_t runs = 0;
  for (auto _ : state) {
    const DesignResult r = run_design(g, encoder, backend, o);
    runs = r.runs;
    benchmark::DoNotOptimize(r.best.mean_score);
  }
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["us_per_run"] = benchmark::Counter(
      static_cast<double>(runs) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_DesignOverhead)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);

// The trivial evaluator alone, to subtract from the design time.
void BM_TrivialEvaluator(benchmark::State& state) {
  const std::vector<std::vector<uint8_t>> blobs = sampled_blobs(2, 256);
  uint64_t seed = 0;
  for (auto _ : state) {
    const auto& blob = blobs[seed % blobs.size()];
    benchmark::DoNotOptimize(trivial_score(blob, ++seed));
  }
}
BENCHMARK(BM_TrivialEvaluator);

void BM_SampleAndEncodeHabanero(benchmark::State& state) {
  const Grammar g = habanero::grammar();
  const Encoder encoder = habanero_encoder(g);
  Rng rng(3);
  const Configuration parent = sample_uniform(g, rng);
  const EliteModel model = initial_model(g, parent);
  for (auto _ : state) benchmark::DoNotOptimize(encoder(sample_from_model(g, model, parent, rng)));
}
BENCHMARK(BM_SampleAndEncodeHabanero);

// One Friedman test + Conover difference as in a race: b instances x k candidates.
void BM_FriedmanConover(benchmark::State& state) {
  const size_t b = static_cast<size_t>(state.range(0)), k = static_cast<size_t>(state.range(1));
  Rng rng(4);
  std::vector<double> data(b * k);
  for (double& v : data) v = rng.uniform();
  for (auto _ : state) {
    const stats::FriedmanResult f = stats::friedman(data, b, k);
    benchmark::DoNotOptimize(stats::conover_critical_difference(f, 0.05));
  }
}
BENCHMARK(BM_FriedmanConover)->Args({5, 100})->Args({20, 20})->Args({100, 8});

// One DECISION MAKING run each of 64 controllers sampled uniformly (design seed 5), each on its own
// seed, twice over: the time per iteration is the mean over that fixed mix.
void BM_SampledControllerRuns(benchmark::State& state) {
  const std::vector<std::vector<uint8_t>> blobs = sampled_blobs(5, 64);
  const auto mission = sim::compile(sim::load_mission("decision_making"));
  size_t k = 0;
  for (auto _ : state) {
    const auto& blob = blobs[k % blobs.size()];
    const sim::Result r = sim::evaluate(mission, blob.data(), blob.size(), k % blobs.size() + 1);
    if (r.status != sim::Status::kOk) {
      state.SkipWithError(sim::describe(r.status));
      return;
    }
    benchmark::DoNotOptimize(r.score);
    ++k;
  }
}
BENCHMARK(BM_SampledControllerRuns)->Unit(benchmark::kMillisecond)->Iterations(128);

}  // namespace

BENCHMARK_MAIN();
