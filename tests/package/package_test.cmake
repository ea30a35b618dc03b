# Drives the packaging tests (registered in tests/CMakeLists.txt); run with
# cmake -P. Every action starts from empty directories, so results never
# depend on an earlier run.
#
#   -DACTION=install  -DBUILD_DIR=<geardyn build> -DPREFIX=<dir> -DINCLUDEDIR=<rel>
#                     -DCMAKEDIR=<rel> [-DCONFIG=<cfg>]
#       cmake --install <geardyn build> into a fresh <dir>; check that the
#       headers and package files landed in <dir>/<rel>.
#   -DACTION=consume  (-DPREFIX=<dir> | -DPACKAGE_DIR=<dir>) -DSOURCE_DIR=<project>
#                     -DBINARY_DIR=<dir> [-DRUN=<executable>] <outer build settings>
#       Configure <project> against geardyn installed in PREFIX (found through
#       CMAKE_PREFIX_PATH) or exported in PACKAGE_DIR (given as geardyn_DIR),
#       check that this is the geardyn it found, build <executable> (or, without
#       RUN, every target) and run it.
#   -DACTION=reject   same arguments as consume plus -DEXPECT_REGEX=<regex>
#       Configuring <project> must fail, with output matching <regex>.
#
# Outer build settings, so the project is built like geardyn's own build:
#   -DGENERATOR -DGENERATOR_PLATFORM -DGENERATOR_TOOLSET -DMAKE_PROGRAM
#   -DCXX_COMPILER -DCXX_FLAGS -DEIGEN3_DIR -DCONFIG

cmake_minimum_required(VERSION 3.16)

function(require)
  foreach(var IN LISTS ARGN)
    if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
      message(FATAL_ERROR "package_test.cmake: -D${var}=... is required for ACTION=${ACTION}")
    endif()
  endforeach()
endfunction()

# run(<description> <command>...): run a command, fail with its output if it fails.
function(run description)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${description} failed (${result}):\n  ${ARGN}\n${out}")
  endif()
  message(STATUS "${description}: ok\n${out}")
endfunction()

# Installing must not land somewhere else because of the caller's environment.
unset(ENV{DESTDIR})

if(ACTION STREQUAL "install")
  require(BUILD_DIR PREFIX INCLUDEDIR CMAKEDIR)
  file(REMOVE_RECURSE "${PREFIX}")
  set(config_args "")
  if(CONFIG)
    set(config_args --config "${CONFIG}")
  endif()
  run("install ${BUILD_DIR} into ${PREFIX}"
    "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${config_args})
  foreach(expected "${INCLUDEDIR}/geardyn/version.hpp" "${CMAKEDIR}/geardynConfig.cmake"
                   "${CMAKEDIR}/geardynConfigVersion.cmake" "${CMAKEDIR}/geardynTargets.cmake")
    if(NOT EXISTS "${PREFIX}/${expected}")
      message(FATAL_ERROR "install into ${PREFIX} did not produce ${expected}")
    endif()
  endforeach()
  return()
endif()

if(NOT ACTION STREQUAL "consume" AND NOT ACTION STREQUAL "reject")
  message(FATAL_ERROR "package_test.cmake: unknown ACTION '${ACTION}' (install, consume or reject)")
endif()

require(SOURCE_DIR BINARY_DIR GENERATOR CXX_COMPILER)
if(ACTION STREQUAL "reject")
  require(EXPECT_REGEX)
endif()

set(configure_args -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
  # Only the package under test: no user or system package registry.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if(GENERATOR_PLATFORM)
  list(APPEND configure_args -A "${GENERATOR_PLATFORM}")
endif()
if(GENERATOR_TOOLSET)
  list(APPEND configure_args -T "${GENERATOR_TOOLSET}")
endif()
if(MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(CONFIG)
  list(APPEND configure_args "-DCMAKE_BUILD_TYPE=${CONFIG}")
endif()
if(EIGEN3_DIR)
  list(APPEND configure_args "-DEigen3_DIR=${EIGEN3_DIR}")
endif()
if(PACKAGE_DIR)
  list(APPEND configure_args "-Dgeardyn_DIR=${PACKAGE_DIR}")
  set(expected_package_dir "${PACKAGE_DIR}")
else()
  require(PREFIX)
  list(APPEND configure_args "-DCMAKE_PREFIX_PATH=${PREFIX}")
  set(expected_package_dir "${PREFIX}/")
endif()

file(REMOVE_RECURSE "${BINARY_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" ${configure_args}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)

if(ACTION STREQUAL "reject")
  if(result EQUAL 0)
    message(FATAL_ERROR "configuring ${SOURCE_DIR} succeeded but must fail:\n${out}")
  endif()
  # CMake wraps its messages; match against the output on one line.
  string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}")
  if(NOT flat MATCHES "${EXPECT_REGEX}")
    message(FATAL_ERROR "configuring ${SOURCE_DIR} failed, but not with output matching\n  ${EXPECT_REGEX}\n${out}")
  endif()
  message(STATUS "configuring ${SOURCE_DIR} failed as expected:\n${out}")
  return()
endif()

if(NOT result EQUAL 0)
  message(FATAL_ERROR "configuring ${SOURCE_DIR} failed (${result}):\n${out}")
endif()

# Make sure the geardyn that was found is the one under test.
file(STRINGS "${BINARY_DIR}/CMakeCache.txt" found_dir REGEX "^geardyn_DIR:")
string(REGEX REPLACE "^geardyn_DIR:[A-Z]+=" "" found_dir "${found_dir}")
string(FIND "${found_dir}/" "${expected_package_dir}" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "${SOURCE_DIR} found geardyn in '${found_dir}', not in ${expected_package_dir}")
endif()
message(STATUS "found geardyn in ${found_dir}")

# Only <executable> is built when one is named: the whole project is configured, and one
# target is enough to show that the package links (the examples' other programs are
# built by geardyn's own build).
set(build_args "")
if(CONFIG)
  set(build_args --config "${CONFIG}")
endif()
if(RUN)
  list(APPEND build_args --target "${RUN}")
endif()
run("build ${SOURCE_DIR}" "${CMAKE_COMMAND}" --build "${BINARY_DIR}" ${build_args})

if(RUN)
  set(executable "")
  foreach(candidate "${BINARY_DIR}/${RUN}" "${BINARY_DIR}/${RUN}.exe"
                    "${BINARY_DIR}/${CONFIG}/${RUN}" "${BINARY_DIR}/${CONFIG}/${RUN}.exe")
    if(NOT executable AND EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
      set(executable "${candidate}")
    endif()
  endforeach()
  if(NOT executable)
    message(FATAL_ERROR "building ${SOURCE_DIR} did not produce an executable ${RUN} in ${BINARY_DIR}")
  endif()
  run("run ${RUN}" "${executable}")
endif()
