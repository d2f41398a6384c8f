// Runs a small EvoPheromone design on the thread pool or on MPI and writes its result (every
// generation's best, median and worst fitness as exact hexadecimal floats, and the best blob's
// bytes) to a file, so that mpi_determinism.cmake can compare runs byte for byte.
//   phormica_design_evo_mpi_probe --backend threads|mpi --threads T --out FILE
// Exit status: 0 ok, 2 bad arguments, 1 failure (probe_main.h).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "phormica/design/evopheromone.h"
#include "phormica/design/rng.h"
#include "phormica/pfsm/codec.h"
#include "probe_main.h"

namespace {

using namespace phormica::design;
namespace pfsm = phormica::pfsm;

// Minus the distance of the first eight weights to (1, -1, 2, -2, 3, -3, 4, -4), plus noise
// from the seed: a pure function of (blob, seed).
double score(std::span<const uint8_t> blob, uint64_t seed) {
  pfsm::Controller c{};
  if (pfsm::decode(blob.data(), blob.size(), c).status != pfsm::DecodeStatus::kOk)
    throw std::runtime_error("probe: bad blob");
  static constexpr double kTarget[8] = {1, -1, 2, -2, 3, -3, 4, -4};
  double sum = 0;
  for (int i = 0; i < 8; ++i)
    sum += (c.perceptron.weights[i] - kTarget[i]) * (c.perceptron.weights[i] - kTarget[i]);
  return -std::sqrt(sum) + Rng(seed).uniform(-0.1, 0.1);
}

std::string exact(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

void write(const EvoResult& r, const std::string& path) {
  std::ofstream out(path);
  out << "runs " << r.runs << " unused " << r.unused_runs << "\n";
  for (const EvoGeneration& g : r.generations)
    out << "generation " << g.generation << " individuals " << g.evaluated << " best "
        << exact(g.best) << " median " << exact(g.median) << " worst " << exact(g.worst) << '\n';
  out << "blob";
  char b[3];
  for (uint8_t v : r.blob) std::snprintf(b, sizeof b, "%02x", v), out << b;
  out << '\n';
}

EvoOptions options() {
  EvoOptions o;
  o.budget = 2570;  // two generations and 57 individuals of a third
  o.seed = 77;
  o.sense = Sense::kMaximise;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return testing::probe_main(argc, argv, score, [](Backend& backend, const std::string& out) {
    const EvoResult r = run_evopheromone(backend, options());
    write(r, out);
    return "best " + std::to_string(r.best_mean_score);
  });
}
