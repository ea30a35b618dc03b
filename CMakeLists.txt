cmake_minimum_required(VERSION 3.16)

project(geardyn
  VERSION 0.1.0
  DESCRIPTION "Dynamics of gear-driven robot manipulators"
  LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

include(GNUInstallDirs)
include(geardynVersionCheck)

# Tests and examples are built by default only when geardyn is the top-level
# project, not when a parent project pulls it in with add_subdirectory() or
# FetchContent (PROJECT_IS_TOP_LEVEL needs CMake 3.21, hence the comparison).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GEARDYN_IS_TOP_LEVEL ON)
else()
  set(GEARDYN_IS_TOP_LEVEL OFF)
endif()

option(GEARDYN_BUILD_TESTS "Build the geardyn tests" ${GEARDYN_IS_TOP_LEVEL})
option(GEARDYN_BUILD_EXAMPLES "Build the geardyn examples" ${GEARDYN_IS_TOP_LEVEL})
option(GEARDYN_INSTALL "Generate the install rules and the package files" ${GEARDYN_IS_TOP_LEVEL})
option(GEARDYN_BUILD_URDF "Build the URDF loader geardyn::urdf and the geardyn tool (needs urdfdom, TinyXML2)" ON)

geardyn_check_version_header("${PROJECT_SOURCE_DIR}/include/geardyn/version.hpp")

# ---- Core library: header-only, depends on Eigen only -----------------------

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(geardyn INTERFACE)
add_library(geardyn::geardyn ALIAS geardyn)
target_compile_features(geardyn INTERFACE cxx_std_17)
target_include_directories(geardyn INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(geardyn INTERFACE Eigen3::Eigen)

# ---- Compiled components ----------------------------------------------------
# Each compiled component (src/urdf -> geardyn::urdf, src/cli -> the `geardyn`
# tool) lives in its own directory, added here behind its own option. A
# component library installs its export set as geardyn_<name>Targets.cmake into
# GEARDYN_INSTALL_CMAKEDIR, which is what `find_package(geardyn COMPONENTS
# <name>)` looks for (see cmake/geardynConfig.cmake.in).

if(GEARDYN_INSTALL)
  include(geardynPackaging)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/geardyn)  # BSD-3-Clause
endif()

if(GEARDYN_BUILD_URDF)
  add_subdirectory(src)
endif()

# ---- Tests and examples -----------------------------------------------------

if(GEARDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GEARDYN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# ---- Benchmarks (bench/README.md) -------------------------------------------
# geardyn-bench, by default when geardyn is the top-level project and Google Benchmark
# (Debian's libbenchmark-dev) is found; `bench/run` builds and runs it.

if(GEARDYN_IS_TOP_LEVEL)
  find_package(benchmark QUIET)
endif()
option(GEARDYN_BUILD_BENCH "Build the benchmark geardyn-bench (needs Google Benchmark)" ${benchmark_FOUND})
if(GEARDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
