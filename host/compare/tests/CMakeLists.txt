# The comparison's tests run on fast fake missions (fake_scenario.h), on hand-made results
# (hand_results.h), and on the real simulator (sim_scenario_test.cpp).
find_program(PHORMICA_XMLLINT xmllint)
phormica_test(NAME phormica_compare_test
  SOURCES
    analysis_test.cpp
    compare_test.cpp
    fake_scenario.cpp
    plot_test.cpp
    report_test.cpp
    sim_scenario_test.cpp
  LIBS phormica::compare fmt::fmt ${PHORMICA_COMPARE_OPENCV_LIBS})
if(TARGET phormica_compare_test)
  target_include_directories(phormica_compare_test SYSTEM PRIVATE ${PHORMICA_COMPARE_OPENCV_INCLUDE})
  if(PHORMICA_XMLLINT)
    target_compile_definitions(phormica_compare_test PRIVATE PHORMICA_XMLLINT="${PHORMICA_XMLLINT}")
  endif()
endif()

# `phormica compare` end to end on a tiny mission, on threads and MPI ranks.
if(PHORMICA_TESTS AND PHORMICA_PLATFORM STREQUAL "host")  # the CLI is built in host builds
  set(_compare_cli_args -DPHORMICA=$<TARGET_FILE:phormica>
      -DMISSION=${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_aggregation.json
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compare_cli)
  if(TARGET phormica_design_mpi AND MPIEXEC_EXECUTABLE)
    list(APPEND _compare_cli_args -DMPIEXEC=${MPIEXEC_EXECUTABLE})
  endif()
  add_test(NAME phormica_compare_cli
    COMMAND ${CMAKE_COMMAND} ${_compare_cli_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli.cmake)
  set_tests_properties(phormica_compare_cli PROPERTIES LABELS "unit;cli" TIMEOUT 900)
endif()
