# host/design: the Habanero design space (grammar), iterated racing, statistics and the
# evaluation backends. Two targets: phormica_design (everything but MPI) and
# phormica_design_mpi (the MPI backend, only when an MPI implementation is found).
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

add_library(phormica_design STATIC
  src/backend.cpp
  src/design.cpp
  src/evopheromone.cpp
  src/grammar.cpp
  src/habanero.cpp
  src/irace.cpp
  src/method.cpp
  src/race.cpp
  src/random_walk.cpp
  src/rng.cpp
  src/sampling.cpp
  src/stats.cpp)
add_library(phormica::design ALIAS phormica_design)
target_include_directories(phormica_design PUBLIC include)
target_compile_features(phormica_design PUBLIC cxx_std_20)
target_link_libraries(phormica_design PUBLIC phormica::pfsm Threads::Threads PRIVATE Boost::headers)
# Same floating-point rules as the robot code: the design's arithmetic must not depend on
# whether the compiler fuses multiply-adds.
target_compile_options(phormica_design PRIVATE -ffp-contract=off)

find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  add_library(phormica_design_mpi STATIC src/mpi_backend.cpp)
  add_library(phormica::design_mpi ALIAS phormica_design_mpi)
  target_link_libraries(phormica_design_mpi PUBLIC phormica::design MPI::MPI_C)
  # Lets a consumer (the CLI's --mpi) know the backend exists.
  target_compile_definitions(phormica_design_mpi INTERFACE PHORMICA_HAVE_MPI=1)
  target_compile_options(phormica_design_mpi PRIVATE -ffp-contract=off)
else()
  message(STATUS "host/design: no MPI found, the MPI backend is not built")
endif()

list(APPEND PHORMICA_CLI_LIBS phormica::design)
if(TARGET phormica_design_mpi)
  list(APPEND PHORMICA_CLI_LIBS phormica::design_mpi)
endif()
set(PHORMICA_CLI_LIBS ${PHORMICA_CLI_LIBS} PARENT_SCOPE)

add_subdirectory(tests)
