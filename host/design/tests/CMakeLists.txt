# host/design tests. The R script under r/ regenerates the statistics reference values.
phormica_test(NAME phormica_design_test
  SOURCES
    backend_test.cpp
    design_test.cpp
    grammar_test.cpp
    habanero_test.cpp
    irace_test.cpp
    race_test.cpp
    sampling_test.cpp
    stats_test.cpp
    synthetic.cpp
  LIBS phormica::design)

# The same small design under mpirun with 1, 2 and 3 ranks and with the thread pool at 1 and 2
# threads must give byte-identical results (best configuration, its scores, every elite).
if(PHORMICA_TESTS AND TARGET phormica_design_mpi AND MPIEXEC_EXECUTABLE)
  add_executable(phormica_design_mpi_probe mpi_probe.cpp synthetic.cpp)
  target_link_libraries(phormica_design_mpi_probe PRIVATE phormica::design_mpi)
  add_test(NAME phormica_design_mpi_determinism
    COMMAND ${CMAKE_COMMAND}
      -DMPIEXEC=${MPIEXEC_EXECUTABLE}
      -DPROBE=$<TARGET_FILE:phormica_design_mpi_probe>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mpi_determinism
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_determinism.cmake)
  set_tests_properties(phormica_design_mpi_determinism PROPERTIES LABELS "unit;mpi" TIMEOUT 300)
endif()

# irace 3.5 (Debian r-cran-irace) reads the parameters file generated from the Habanero grammar.
find_program(PHORMICA_RSCRIPT Rscript)
if(PHORMICA_TESTS AND PHORMICA_RSCRIPT)
  add_executable(phormica_design_irace_dump irace_dump.cpp)
  target_link_libraries(phormica_design_irace_dump PRIVATE phormica::design)
  add_test(NAME phormica_design_irace_parameters
    COMMAND ${CMAKE_COMMAND} -DDUMP=$<TARGET_FILE:phormica_design_irace_dump>
      -DRSCRIPT=${PHORMICA_RSCRIPT} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/habanero_parameters.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/irace_read.cmake)
  set_tests_properties(phormica_design_irace_parameters PROPERTIES LABELS "unit;irace")
endif()

# `phormica design` end to end on a tiny mission (the CLI is built in host builds).
if(PHORMICA_TESTS AND PHORMICA_PLATFORM STREQUAL "host")
  find_program(PHORMICA_DOT dot)
  set(_design_cli_args -DPHORMICA=$<TARGET_FILE:phormica>
      -DMISSION=${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_decision.json
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/design_cli)
  if(TARGET phormica_design_mpi AND MPIEXEC_EXECUTABLE)
    list(APPEND _design_cli_args -DMPIEXEC=${MPIEXEC_EXECUTABLE})
  endif()
  if(PHORMICA_DOT)
    list(APPEND _design_cli_args -DDOT=${PHORMICA_DOT})
  endif()
  add_test(NAME phormica_design_cli
    COMMAND ${CMAKE_COMMAND} ${_design_cli_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/design_cli.cmake)
  set_tests_properties(phormica_design_cli PROPERTIES LABELS "unit;cli" TIMEOUT 600)
endif()

# `phormica irace-export` against the real irace 3.5: the target runner's cost and sign, irace's
# minimum budget, and a small tuning whose best configuration becomes a blob (docs/design.md,
# "irace interop"). Skipped, saying why, when R or the irace package is missing.
if(PHORMICA_TESTS AND PHORMICA_PLATFORM STREQUAL "host")
  set(_irace_cli_args -DPHORMICA=$<TARGET_FILE:phormica>
      -DMISSION=${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_decision.json
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/irace_cli)
  if(PHORMICA_RSCRIPT)
    list(APPEND _irace_cli_args -DRSCRIPT=${PHORMICA_RSCRIPT})
  endif()
  add_test(NAME phormica_irace_cli
    COMMAND ${CMAKE_COMMAND} ${_irace_cli_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/irace_cli.cmake)
  set_tests_properties(phormica_irace_cli PROPERTIES LABELS "unit;cli;irace" TIMEOUT 600
    RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

# EvoPheromone, Random-Walk and the method dispatch (docs/compare.md).
phormica_test(NAME phormica_design_methods_test
  SOURCES evopheromone_test.cpp method_test.cpp
  LIBS phormica::design)

# EvoPheromone on the thread pool (1, 2 threads) and under mpirun (1, 2, 3 ranks): byte-identical.
if(PHORMICA_TESTS AND TARGET phormica_design_mpi AND MPIEXEC_EXECUTABLE)
  add_executable(phormica_design_evo_mpi_probe evo_mpi_probe.cpp)
  target_link_libraries(phormica_design_evo_mpi_probe PRIVATE phormica::design_mpi)
  add_test(NAME phormica_design_evo_mpi_determinism
    COMMAND ${CMAKE_COMMAND}
      -DMPIEXEC=${MPIEXEC_EXECUTABLE}
      -DPROBE=$<TARGET_FILE:phormica_design_evo_mpi_probe>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/evo_mpi_determinism
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_determinism.cmake)
  set_tests_properties(phormica_design_evo_mpi_determinism PROPERTIES LABELS "unit;mpi"
    TIMEOUT 300)
endif()
