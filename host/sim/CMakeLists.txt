# The simulator: world, e-puck model, sensors, walls and lights, pheromone, missions, objectives
# (phormica_sim), and its OpenCV renderer (phormica_sim_render). Docs: docs/simulator.md,
# docs/missions.md.
find_package(nlohmann_json REQUIRED)

# missions/*.json and missions/arenas/*.json compiled into the library.
set(PHORMICA_MISSIONS_DIR ${PHORMICA_SOURCE_DIR}/missions)
file(GLOB PHORMICA_MISSION_FILES CONFIGURE_DEPENDS
  ${PHORMICA_MISSIONS_DIR}/*.json ${PHORMICA_MISSIONS_DIR}/arenas/*.json)
set(PHORMICA_MISSIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/missions_embedded.cpp)
add_custom_command(
  OUTPUT ${PHORMICA_MISSIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DMISSIONS_DIR=${PHORMICA_MISSIONS_DIR} -DOUT=${PHORMICA_MISSIONS_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_missions.cmake
  DEPENDS ${PHORMICA_MISSION_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_missions.cmake
  COMMENT "Embedding mission files"
  VERBATIM)

add_library(phormica_sim STATIC
  src/camera.cpp
  src/compile.cpp
  src/evaluate.cpp
  src/lights.cpp
  src/mission_json.cpp
  src/objective.cpp
  src/pheromone.cpp
  src/physics.cpp
  src/rng.cpp
  src/sensors.cpp
  src/world.cpp
  ${PHORMICA_MISSIONS_CPP}
)
add_library(phormica::sim ALIAS phormica_sim)
target_include_directories(phormica_sim PUBLIC include PRIVATE src)
target_link_libraries(phormica_sim PUBLIC phormica::rm41 phormica::pfsm PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(phormica_sim PUBLIC cxx_std_20)
# Same floating-point results whatever the optimiser does with a * b + c.
target_compile_options(phormica_sim PRIVATE -ffp-contract=off)
# Small fixed-size zeroings (a robot's colour summaries, the camera's lane sums) as vector stores:
# GCC's generic tuning makes them `rep stos`, whose start-up costs more than the stores.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(phormica_sim PRIVATE
    -mmemset-strategy=vector_loop:1024:noalign,libcall:-1:noalign)
endif()

# Rendering (top view PNG, video) with OpenCV core, imgproc, imgcodecs, videoio. Debian 12's
# split -dev packages ship no CMake config, so the libraries are found one by one.
find_path(PHORMICA_OPENCV_INCLUDE opencv2/core.hpp PATHS /usr/include/opencv4 REQUIRED)
foreach(mod core imgproc imgcodecs videoio)
  find_library(PHORMICA_OPENCV_${mod} opencv_${mod} REQUIRED)
  list(APPEND PHORMICA_OPENCV_LIBS ${PHORMICA_OPENCV_${mod}})
endforeach()
add_library(phormica_sim_render STATIC src/render.cpp)
add_library(phormica::sim_render ALIAS phormica_sim_render)
target_include_directories(phormica_sim_render PUBLIC include PRIVATE src)
# System include: OpenCV 4.6's headers warn under C++20 (enum arithmetic), not our code.
target_include_directories(phormica_sim_render SYSTEM PRIVATE ${PHORMICA_OPENCV_INCLUDE})
target_link_libraries(phormica_sim_render PUBLIC phormica::sim PRIVATE ${PHORMICA_OPENCV_LIBS})

phormica_test(NAME phormica_sim_test
  SOURCES
    tests/mission_test.cpp
    tests/physics_test.cpp
    tests/sensors_test.cpp
    tests/camera_test.cpp
    tests/pheromone_test.cpp
    tests/objective_test.cpp
    tests/evaluate_test.cpp
    tests/render_test.cpp
  LIBS phormica::sim phormica::sim_render)
if(TARGET phormica_sim_test)
  target_include_directories(phormica_sim_test PRIVATE src tests)
  target_compile_definitions(phormica_sim_test PRIVATE
    PHORMICA_MISSIONS_DIR="${PHORMICA_MISSIONS_DIR}")
endif()

# The checked-in mission files are exactly what missions/generate.py writes.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(PHORMICA_TESTS AND Python3_Interpreter_FOUND)
  add_test(NAME phormica_missions_generated
           COMMAND ${Python3_EXECUTABLE} ${PHORMICA_MISSIONS_DIR}/generate.py --check)
  set_tests_properties(phormica_missions_generated PROPERTIES LABELS "unit")
endif()
