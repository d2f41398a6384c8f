cmake_minimum_required(VERSION 3.25)
project(phormica VERSION 0.1.0 DESCRIPTION "Toolchain and firmware for pheromone-based robot swarms"
        LANGUAGES C)
# XC16 has no C++ compiler; every other platform builds the C++ shared code too.
if(NOT PHORMICA_PLATFORM STREQUAL "xc16")
  enable_language(CXX)
endif()

# Which machine the build is for. The toolchain files under boards/ set it; a plain build is the host.
#   host   everything: shared code, firmware host builds with their fakes, simulator, design, CLI
#   overo  the robot runtime and the shared code for the Overo (armel), tests run under qemu-arm
#   avr16  compile-only check of the portable robot code with 16-bit int (avr-gcc; XC16 widths)
#   xc16   the dsPIC30F6014A firmware with XC16 (not available in Debian; see docs/dspic.md)
set(PHORMICA_PLATFORM "host" CACHE STRING "host, overo, avr16 or xc16")
set_property(CACHE PHORMICA_PLATFORM PROPERTY STRINGS host overo avr16 xc16)
set(PHORMICA_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

include(CTest)
set(_tests_default OFF)
if(PHORMICA_PLATFORM STREQUAL "host" OR PHORMICA_PLATFORM STREQUAL "overo")
  set(_tests_default ${BUILD_TESTING})
endif()
option(PHORMICA_TESTS "Build and register the tests" ${_tests_default})
option(PHORMICA_FUZZ "Build libFuzzer targets (clang, the fuzz preset)" OFF)
option(PHORMICA_BENCH "Build the Google Benchmark programs (host only)" ON)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Phormica)

# Test framework first, without our warning flags.
if(PHORMICA_TESTS)
  if(PHORMICA_PLATFORM STREQUAL "host")
    find_package(GTest REQUIRED)
  else()
    # Cross builds compile GoogleTest from Debian's sources (libgtest-dev ships /usr/src/googletest).
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  endif()
endif()

# Warnings are errors everywhere.
add_compile_options(-Wall -Wextra -Werror)

# Host code for x86-64-v3 (AVX2, BMI2, ...) without FMA, so that every operation rounds as in the
# baseline build and a seed gives the same bits either way (docs/performance.md, "Simulator").
# AUTO: when the building machine runs such code (the usual case: the tools run where they are
# built). The asan preset keeps the baseline, so the whole suite also runs the baseline code.
set(PHORMICA_X86_64_V3 AUTO CACHE STRING
    "Build host code for x86-64-v3 without FMA: AUTO (if this machine runs it), ON or OFF")
set_property(CACHE PHORMICA_X86_64_V3 PROPERTY STRINGS AUTO ON OFF)
if(PHORMICA_PLATFORM STREQUAL "host" AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(_x86_64_v3 ${PHORMICA_X86_64_V3})
  if(_x86_64_v3 STREQUAL "AUTO")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3 -mno-fma")
    check_cxx_source_runs([=[
      #include <immintrin.h>
      int main() {
        volatile int a = 3;
        volatile unsigned long long m = 0xF0;
        __m256i v = _mm256_add_epi32(_mm256_set1_epi32(a), _mm256_set1_epi32(a));
        __builtin_cpu_init();
        return _mm256_extract_epi32(v, 7) == 6 && _pdep_u64(5, m) == 0x50 &&
               __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2") ? 0 : 1;
      }]=] PHORMICA_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    set(_x86_64_v3 ${PHORMICA_RUNS_X86_64_V3})
  endif()
  if(_x86_64_v3)
    add_compile_options(-march=x86-64-v3 -mno-fma)
    message(STATUS "Host code for x86-64-v3 (AVX2, no FMA)")
  else()
    message(STATUS "Host code for the x86-64 baseline")
  endif()
endif()

# Portable robot code: every platform.
add_subdirectory(shared/rm41)
add_subdirectory(shared/pfsm)
add_subdirectory(shared/link)

if(PHORMICA_PLATFORM STREQUAL "host" OR PHORMICA_PLATFORM STREQUAL "avr16"
   OR PHORMICA_PLATFORM STREQUAL "xc16")
  add_subdirectory(firmware/dspic)
endif()
if(PHORMICA_PLATFORM STREQUAL "host" OR PHORMICA_PLATFORM STREQUAL "overo")
  add_subdirectory(firmware/overo)
endif()
if(PHORMICA_PLATFORM STREQUAL "overo")
  add_subdirectory(host/hil)  # the replay core is robot code: fixtures replay under qemu-arm too
endif()
if(PHORMICA_PLATFORM STREQUAL "host")
  add_subdirectory(host/sim)
  add_subdirectory(host/design)
  add_subdirectory(host/compare)
  add_subdirectory(host/flash)
  add_subdirectory(host/hil)
  add_subdirectory(host/remote)
  add_subdirectory(host/cli)
  add_subdirectory(tests)
  if(PHORMICA_BENCH AND NOT PHORMICA_FUZZ)
    add_subdirectory(bench)
  endif()
endif()
