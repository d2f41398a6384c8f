# Google Benchmark programs (host Release builds only). One executable per topic; results and the
# commands that produced them are in docs/performance.md. Add new programs to the list below.
find_package(benchmark REQUIRED)

add_executable(phormica_bench_codec codec_bench.cpp)
target_link_libraries(phormica_bench_codec PRIVATE phormica::pfsm benchmark::benchmark)

add_executable(phormica_bench_design design_bench.cpp)
target_link_libraries(phormica_bench_design PRIVATE phormica::design phormica::sim benchmark::benchmark)

add_executable(phormica_bench_interpreter interpreter_bench.cpp)
target_link_libraries(phormica_bench_interpreter PRIVATE phormica::pfsm benchmark::benchmark)

add_executable(phormica_bench_sim sim_bench.cpp)
target_link_libraries(phormica_bench_sim PRIVATE phormica::sim benchmark::benchmark)
target_include_directories(phormica_bench_sim PRIVATE ${PHORMICA_SOURCE_DIR}/host/sim/tests)

add_executable(phormica_bench_segment segment_bench.cpp)
target_link_libraries(phormica_bench_segment PRIVATE phormica_overo_fakes benchmark::benchmark)
target_include_directories(phormica_bench_segment PRIVATE ${PHORMICA_SOURCE_DIR}/firmware/overo/tests)
