// The command line and backend set-up of the MPI determinism probes (mpi_determinism.cmake):
//   <probe> --backend threads|mpi --threads T --out FILE
// Exit status: 0 ok, 2 bad arguments, 1 failure.
#pragma once

#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <string>

#include "phormica/design/backend.h"
#include "phormica/design/mpi_backend.h"

namespace phormica::design::testing {

// `design(backend, out)` runs the probe's design on `backend`, writes its result to the file
// `out` and returns a line for stdout; under MPI it is called on rank 0 only.
using ProbeDesign = std::function<std::string(Backend& backend, const std::string& out)>;

inline int probe_run(int argc, char** argv, const Evaluator& evaluator, const ProbeDesign& design) {
  std::string backend, out;
  unsigned threads = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--backend"))
      backend = argv[i + 1];
    else if (!std::strcmp(argv[i], "--threads"))
      threads = static_cast<unsigned>(std::stoul(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--out"))
      out = argv[i + 1];
  }
  if ((backend != "threads" && backend != "mpi") || out.empty()) {
    std::fprintf(stderr, "usage: %s --backend threads|mpi --threads T --out FILE\n", argv[0]);
    return 2;
  }
  if (backend == "threads") {
    ThreadPoolBackend pool(evaluator, threads);
    design(pool, out);
    return 0;
  }
  MpiSession session(&argc, &argv);
  MpiBackend mpi(evaluator, threads);
  if (!mpi.coordinator()) {
    mpi.serve();
    return 0;
  }
  const std::string line = design(mpi, out);
  mpi.finish();
  std::printf("%s: %s\n", mpi.describe().c_str(), line.c_str());
  return 0;
}

inline int probe_main(int argc, char** argv, const Evaluator& evaluator,
                      const ProbeDesign& design) {
  try {
    return probe_run(argc, argv, evaluator, design);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "probe: %s\n", e.what());
    return 1;
  }
}

}  // namespace phormica::design::testing
