cmake_minimum_required(VERSION 3.25)
# C is enabled only because PCL 1.13 pulls in VTK 9.1, whose MPI target needs FindMPI C.
project(ingress VERSION 0.1.0 LANGUAGES C CXX)

# Everything that is not the perception library needs the simulator stack; a robot that links only
# perception configures with -DINGRESS_BUILD_HARNESS=OFF and needs Eigen, PCL and yaml-cpp alone.
option(INGRESS_BUILD_HARNESS "Build the harness layers, the ingress command and the tests" ON)
option(INGRESS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(INGRESS_UNITY_BUILD "Compile each library's sources in batches (the ci and asan presets)" OFF)
set(INGRESS_SANITIZERS "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(INGRESS_BUILD_FUZZERS "Build the libFuzzer programs (clang; the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(IngressTargets)

# Programs are linked with LLVM's lld (tools/deps/debian-packages.txt), else binutils' gold, where
# the compiler takes it: GNU ld took 35.6 s to link tests/tools_slurm_submit_test here, gold 0.7 s
# and lld 0.4 s, and the test programs' links were 101 of a fresh ci build's 514 CPU-s (130 of the
# asan build's 807). gold warns on every ASan program (it cannot export the runtime's local
# symbols); lld does not.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld INGRESS_LINKER_LLD)
if(INGRESS_LINKER_LLD)
  add_link_options(-fuse-ld=lld)
else()
  check_linker_flag(CXX -fuse-ld=gold INGRESS_LINKER_GOLD)
  if(INGRESS_LINKER_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

if(INGRESS_BUILD_FUZZERS)
  add_compile_options(
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/robustness/fuzz/coverage_ignorelist.txt)
endif()

add_subdirectory(core)
add_subdirectory(spatial)
add_subdirectory(perception)

if(INGRESS_BUILD_HARNESS)
  add_subdirectory(models)
  add_subdirectory(sim)
  add_subdirectory(sensors_sim)
  add_subdirectory(scenarios)
  add_subdirectory(tools)
  enable_testing()
  add_subdirectory(tests)
endif()

include(IngressPackage)
