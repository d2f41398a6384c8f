// Runs a small synthetic design on the thread pool or on MPI and writes its result (best
// configuration, every iteration's elites with their mean scores as exact hexadecimal floats)
// to a file, so that mpi_determinism.cmake can compare runs byte for byte.
//   phormica_design_mpi_probe --backend threads|mpi --threads T --out FILE
// Exit status: 0 ok, 2 bad arguments, 1 failure (probe_main.h).
#include <cstdio>
#include <fstream>
#include <string>

#include "phormica/design/design.h"
#include "probe_main.h"
#include "synthetic.h"

namespace {

using namespace phormica::design;

std::string hex(const std::vector<uint8_t>& bytes) {
  std::string s;
  char b[3];
  for (uint8_t v : bytes) std::snprintf(b, sizeof b, "%02x", v), s += b;
  return s;
}

std::string exact(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

void write(const DesignResult& r, const Grammar& g, const std::string& path) {
  std::ofstream out(path);
  out << "runs " << r.runs << "\ninstances " << r.instances << "\nbest " << r.best.id << ' '
      << exact(r.best.mean_score) << ' ' << g.command_line(r.best.config) << '\n';
  for (const IterationRecord& it : r.iterations) {
    out << "iteration " << it.iteration << " runs " << it.runs << " candidates " << it.candidates
        << '\n';
    for (const CandidateRecord& e : it.elites)
      out << "  elite " << e.id << ' ' << exact(e.mean_score) << ' ' << hex(e.blob) << '\n';
  }
}

DesignOptions options() {
  DesignOptions o;
  o.budget = 1200;
  o.seed = 2024;
  o.sense = Sense::kMinimise;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Grammar g = testing::synthetic_grammar();
  return testing::probe_main(
      argc, argv, testing::synthetic_cost, [&g](Backend& backend, const std::string& out) {
        const DesignResult r = run_design(g, testing::synthetic_encode, backend, options());
        write(r, g, out);
        return "best mean cost " + std::to_string(r.best.mean_score);
      });
}
