// Where the simulation runs of a command go: the threads of this machine, or MPI ranks.
#pragma once

#include <functional>

#include "phormica/design/backend.h"

namespace phormica::cli {

// Calls `coordinate` with a thread-pool backend of `threads` threads (0: all cores) or, with
// `mpi`, on rank 0 of the MPI job with a backend that spreads the runs over the ranks while the
// other ranks serve them (each with `threads` threads); the workers return once rank 0 is done.
// Throws BadInput for `mpi` in a build without MPI.
void with_backend(design::Evaluator evaluator, bool mpi, unsigned threads,
                  const std::function<void(design::Backend&)>& coordinate);

}  // namespace phormica::cli
