# geardyn-bench (issue 4, bench/README.md): geardyn's rnea timed with Google Benchmark,
# side by side with Pinocchio and KDL on the same robots, when they are found here.
# bench/run configures a build of its own (build-bench/, Release) and runs it.
#
# Each peer is one translation unit of its own, an OBJECT library that alone sees that
# peer's headers: pinocchio_peer.cpp the pin wheel's include directory (which also holds
# the wheel's urdfdom, TinyXML2 and Boost) and interop/ (the extended tree, shared with
# the tests' Pinocchio cross-check), kdl_peer.cpp Debian's KDL. None of them
# includes geardyn: the peers get a plain RobotDescription (description.hpp), so every
# library builds and owns its data. All are compiled with this build's flags.

find_package(benchmark REQUIRED)

add_executable(geardyn-bench main.cpp geardyn_bench.cpp robots.cpp allocations.cpp)
target_compile_features(geardyn-bench PRIVATE cxx_std_17)
target_link_libraries(geardyn-bench PRIVATE geardyn::geardyn benchmark::benchmark)

# The flags every library here is compiled with, recorded in the JSON context.
string(TOUPPER "${CMAKE_BUILD_TYPE}" bench_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bench_build_type}}" bench_flags)
if(bench_flags MATCHES "-march=native|-mtune=native")
  message(WARNING "geardyn-bench: ${bench_flags} contains -march=native: Eigen then aligns to 32 or 64 bytes, "
    "the pin wheel's and Debian's shared libraries to 16; do not pass Eigen objects across (bench/README.md)")
endif()
target_compile_definitions(geardyn-bench PRIVATE
  "GEARDYN_BENCH_CXX_FLAGS=\"${bench_flags} (CMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})\"")

function(geardyn_bench_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
endfunction()
geardyn_bench_warnings(geardyn-bench)

# geardyn-instructions: one algorithm on one of the same robots, called N times, for
# bench/count_instructions (instructions per call under callgrind: no timing noise).
add_executable(geardyn-instructions instructions.cpp robots.cpp)
target_compile_features(geardyn-instructions PRIVATE cxx_std_17)
target_link_libraries(geardyn-instructions PRIVATE geardyn::geardyn)
geardyn_bench_warnings(geardyn-instructions)

if(TARGET geardyn::urdf)
  foreach(target geardyn-bench geardyn-instructions)
    target_link_libraries(${target} PRIVATE geardyn::urdf)
    target_compile_definitions(${target} PRIVATE GEARDYN_BENCH_WITH_URDF
      "GEARDYN_BENCH_MODELS_DIR=\"${PROJECT_SOURCE_DIR}/examples/models\"")
  endforeach()
endif()

# ---- Where python3 sees the pin wheel and example-robot-data --------------------------

option(GEARDYN_BENCH_PINOCCHIO "geardyn-bench: time Pinocchio too, when the pin wheel is found" ON)
option(GEARDYN_BENCH_KDL "geardyn-bench: time KDL too, when orocos_kdl is found" ON)
set(GEARDYN_BENCH_PINOCCHIO_PREFIX "" CACHE PATH
  "geardyn-bench: the pin wheel's cmeel prefix (.../site-packages/cmeel.prefix); empty: ask python3")
find_program(GEARDYN_BENCH_PYTHON3 NAMES python3 DOC "python3, to find the pin wheel and example-robot-data")

set(pinocchio_prefix "${GEARDYN_BENCH_PINOCCHIO_PREFIX}")
set(robots_dir "")
if(GEARDYN_BENCH_PYTHON3)
  # As cmeel looks them up: every sys.path entry may hold a cmeel.prefix.
  execute_process(
    COMMAND "${GEARDYN_BENCH_PYTHON3}" -c [[
import os, sys
pinocchio, robots = "", ""
for entry in sys.path:
    prefix = os.path.join(entry or ".", "cmeel.prefix")
    if not pinocchio and os.path.isfile(os.path.join(prefix, "lib", "cmake", "pinocchio", "pinocchioConfig.cmake")):
        pinocchio = prefix
    if not robots and os.path.isdir(os.path.join(prefix, "share", "example-robot-data", "robots")):
        robots = os.path.join(prefix, "share", "example-robot-data", "robots")
print(pinocchio.replace(os.sep, "/") + "|" + robots.replace(os.sep, "/"))
]]
    OUTPUT_VARIABLE python_answer
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE python_result
    ERROR_QUIET)
  if(python_result EQUAL 0 AND python_answer MATCHES "^([^|]*)\\|(.*)$")
    if(NOT pinocchio_prefix)
      set(pinocchio_prefix "${CMAKE_MATCH_1}")
    endif()
    set(robots_dir "${CMAKE_MATCH_2}")
  endif()
endif()

set(panda_urdf "")
if(robots_dir AND EXISTS "${robots_dir}/panda_description/urdf/panda.urdf")
  set(panda_urdf "${robots_dir}/panda_description/urdf/panda.urdf")
  message(STATUS "geardyn-bench: Panda from ${panda_urdf}")
else()
  message(STATUS "geardyn-bench: example-robot-data not found: Panda's parameters typed in (robots.cpp)")
endif()
target_compile_definitions(geardyn-bench PRIVATE "GEARDYN_BENCH_PANDA_URDF=\"${panda_urdf}\"")

# ---- Pinocchio, header-only ----------------------------------------------------------
# pinocchio::pinocchio (and pinocchio_default) define PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION:
# rnea and crba are then declared extern and run the wheel's precompiled code, whatever
# our flags. pinocchio::pinocchio_headers does not: every call is compiled here. Its
# include directories and definitions are taken, but not its link to the wheel's
# Boost.Serialization, which nothing here calls: linking it would put the wheel's lib/
# on the binary's RPATH, where Debian's urdfdom (geardyn::urdf) would then find the
# wheel's console_bridge instead of its own.

set(bench_peers "geardyn")
# Another wheel than last time (bench/run's venv instead of a system-wide pip install):
# forget every package directory CMake cached from the old one (pinocchio_DIR, coal_DIR,
# Boost_DIR, ...), or find_package would quietly keep using it.
if(pinocchio_DIR AND pinocchio_prefix AND pinocchio_DIR MATCHES "^(.*)/lib/cmake/pinocchio/?$")
  set(old_prefix "${CMAKE_MATCH_1}")
  if(NOT old_prefix STREQUAL pinocchio_prefix)
    get_cmake_property(cache_variables CACHE_VARIABLES)
    foreach(variable IN LISTS cache_variables)
      string(FIND "${${variable}}" "${old_prefix}/" at)
      if(at EQUAL 0)
        unset(${variable} CACHE)
      endif()
    endforeach()
    message(STATUS "geardyn-bench: the pin wheel is now ${pinocchio_prefix}, no longer ${old_prefix}: "
      "its cached package directories were reset")
  endif()
endif()
if(GEARDYN_BENCH_PINOCCHIO AND pinocchio_prefix)
  list(APPEND CMAKE_PREFIX_PATH "${pinocchio_prefix}")  # this directory only: the wheel's coal, Boost, ...
  set(Boost_NO_WARN_NEW_VERSIONS ON)  # CMake's FindBoost warns about every Boost newer than it knows
  find_package(pinocchio CONFIG QUIET)
  if(pinocchio_FOUND AND TARGET pinocchio::pinocchio_headers AND TARGET Boost::boost)
    add_library(geardyn_bench_pinocchio OBJECT pinocchio_peer.cpp)
    target_compile_features(geardyn_bench_pinocchio PRIVATE cxx_std_17)
    target_include_directories(geardyn_bench_pinocchio SYSTEM PRIVATE
      "$<TARGET_PROPERTY:pinocchio::pinocchio_headers,INTERFACE_INCLUDE_DIRECTORIES>")
    # geardyn_pinocchio/extended_tree.hpp, the extended tree the Pinocchio cross-check of
    # the tests builds too (Pinocchio only, no geardyn header).
    target_include_directories(geardyn_bench_pinocchio PRIVATE "${PROJECT_SOURCE_DIR}/interop")
    target_compile_definitions(geardyn_bench_pinocchio PRIVATE
      "$<TARGET_PROPERTY:pinocchio::pinocchio_headers,INTERFACE_COMPILE_DEFINITIONS>")
    target_link_libraries(geardyn_bench_pinocchio PRIVATE Boost::boost Eigen3::Eigen benchmark::benchmark)
    target_compile_definitions(geardyn_bench_pinocchio PRIVATE GEARDYN_BENCH_WITH_PINOCCHIO)
    geardyn_bench_warnings(geardyn_bench_pinocchio)
    target_link_libraries(geardyn-bench PRIVATE geardyn_bench_pinocchio)
    target_compile_definitions(geardyn-bench PRIVATE GEARDYN_BENCH_WITH_PINOCCHIO)
    list(APPEND bench_peers "Pinocchio ${pinocchio_VERSION} (header-only, ${pinocchio_prefix})")
  else()
    message(STATUS "geardyn-bench: ${pinocchio_prefix} has no usable pinocchio::pinocchio_headers: Pinocchio not timed")
  endif()
elseif(GEARDYN_BENCH_PINOCCHIO)
  message(STATUS "geardyn-bench: the pin wheel not found (pip install pin): Pinocchio not timed")
endif()

# ---- KDL (Debian's liborocos-kdl-dev) -------------------------------------------------

if(GEARDYN_BENCH_KDL)
  find_package(orocos_kdl CONFIG QUIET)
  find_library(GEARDYN_BENCH_KDL_LIBRARY NAMES orocos-kdl DOC "KDL's library (liborocos-kdl)")
  find_path(GEARDYN_BENCH_KDL_INCLUDE_DIR kdl/chainidsolver_recursive_newton_euler.hpp DOC "KDL's headers")
  if(orocos_kdl_FOUND AND GEARDYN_BENCH_KDL_LIBRARY AND GEARDYN_BENCH_KDL_INCLUDE_DIR)
    add_library(geardyn_bench_kdl OBJECT kdl_peer.cpp)
    target_compile_features(geardyn_bench_kdl PRIVATE cxx_std_17)
    target_include_directories(geardyn_bench_kdl SYSTEM PRIVATE "${GEARDYN_BENCH_KDL_INCLUDE_DIR}")
    target_link_libraries(geardyn_bench_kdl PRIVATE Eigen3::Eigen benchmark::benchmark)
    target_compile_definitions(geardyn_bench_kdl PRIVATE GEARDYN_BENCH_WITH_KDL
      "GEARDYN_BENCH_KDL_VERSION=\"${orocos_kdl_VERSION}\"")
    geardyn_bench_warnings(geardyn_bench_kdl)
    target_link_libraries(geardyn-bench PRIVATE geardyn_bench_kdl "${GEARDYN_BENCH_KDL_LIBRARY}")
    target_compile_definitions(geardyn-bench PRIVATE GEARDYN_BENCH_WITH_KDL)
    list(APPEND bench_peers "KDL ${orocos_kdl_VERSION}")
  else()
    message(STATUS "geardyn-bench: orocos_kdl not found (apt-get install liborocos-kdl-dev): KDL not timed")
  endif()
endif()

list(JOIN bench_peers ", " bench_peers)
message(STATUS "geardyn-bench: times ${bench_peers}")

if(GEARDYN_INSTALL)
  install(TARGETS geardyn-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# The start-up cross-check alone (extended tree = complete, armature = approximate,
# KDL = rigid, to 1e-9) as a test of the main build.
if(GEARDYN_BUILD_TESTS)
  add_test(NAME bench_crosscheck COMMAND geardyn-bench --check-only)
  set_tests_properties(bench_crosscheck PROPERTIES TIMEOUT 300 LABELS bench)
endif()
