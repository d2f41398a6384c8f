#include "backend_run.h"

#include <utility>

#include "commands.h"
#ifdef PHORMICA_HAVE_MPI
#include "phormica/design/mpi_backend.h"
#endif

namespace phormica::cli {

void with_backend(design::Evaluator evaluator, bool mpi, unsigned threads,
                  const std::function<void(design::Backend&)>& coordinate) {
  if (!mpi) {
    design::ThreadPoolBackend backend(std::move(evaluator), threads);
    coordinate(backend);
    return;
  }
#ifdef PHORMICA_HAVE_MPI
  design::MpiSession session(nullptr, nullptr);
  design::MpiBackend backend(std::move(evaluator), threads);
  if (!backend.coordinator()) {
    backend.serve();
    return;
  }
  coordinate(backend);
  backend.finish();
#else
  (void)evaluator;
  (void)threads;
  (void)coordinate;
  throw BadInput("--mpi: this phormica was built without MPI (install libopenmpi-dev)");
#endif
}

}  // namespace phormica::cli
