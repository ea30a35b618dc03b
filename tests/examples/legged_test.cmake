# The legged example (examples/legged) end to end: runs the built binary (-DLEGGED=<path>)
# on the bundled Mini Cheetah (-DMODEL=<urdf>), writing into -DOUTPUT=<dir>, and checks what
# its output claims:
#   - exit status 0, and the same output on a second run (nothing is random);
#   - the 4 thigh inertias' triangle-inequality warnings are counted, not printed;
#   - the usual model's trunk orientation at touch-down is more than 0.2 deg off the
#     complete model's (0.35 measured), its joint angles more than 0.5 deg (0.84);
#   - each model keeps its own angular momentum about the centre of mass to 1e-9 relative
#     (RK4 at 1 ms: about 1.3e-10), and the rotors' spin is more than 10% of it (23%);
#   - T + U - (the joint torques' work) stays constant to 1e-8 J in both models (2.6e-10);
#   - the usual model's hip torques are more than 30% off (58%: the knee rotor's reaction);
#   - the CSV has a row per millisecond of flight and the SVG is complete;
#   - a model that does not load exits 1, naming the file.
#   cmake -DLEGGED=build/examples/geardyn-legged -DMODEL=examples/models/mini_cheetah.urdf \
#         -DOUTPUT=/tmp/legged -P tests/examples/legged_test.cmake
cmake_minimum_required(VERSION 3.16)
foreach(variable LEGGED MODEL OUTPUT)
  if(NOT ${variable})
    message(FATAL_ERROR "legged_test.cmake: pass -DLEGGED=<geardyn-legged> -DMODEL=<urdf> -DOUTPUT=<dir>")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUTPUT}")

include("${CMAKE_CURRENT_LIST_DIR}/run_program.cmake")

# match(<regex> <names...>): the regex's groups 1.. in the output into the names, or fail.
function(match regex)
  string(REGEX MATCH "${regex}" matched "${out}")
  if(NOT matched)
    message(FATAL_ERROR "no line matching '${regex}' in the output:\n${out}")
  endif()
  set(group 0)
  foreach(name IN LISTS ARGN)
    math(EXPR group "${group} + 1")
    set(${name} "${CMAKE_MATCH_${group}}" PARENT_SCOPE)
  endforeach()
endfunction()

# CMake compares numbers in any printf notation (2.6e-10 too) as doubles.
function(below value bound what)
  if(NOT value LESS bound)
    message(FATAL_ERROR "${what}: ${value}, expected below ${bound}")
  endif()
endfunction()
function(above value bound what)
  if(NOT value GREATER bound)
    message(FATAL_ERROR "${what}: ${value}, expected above ${bound}")
  endif()
endfunction()

run_program("${LEGGED}" rc out err "${MODEL}" "${OUTPUT}/legged")
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "geardyn-legged exited with ${rc}:\n${err}")
endif()
if(NOT err STREQUAL "")
  message(FATAL_ERROR "geardyn-legged wrote to stderr (the load warnings belong in its LoadReport):\n${err}")
endif()
set(first "${out}")
run_program("${LEGGED}" rc out err "${MODEL}" "${OUTPUT}/legged")
if(NOT out STREQUAL first)
  message(FATAL_ERROR "geardyn-legged printed different output on a second run")
endif()

match("12 joints, 12 rotors, nq = 19, nv = 18; ([0-9]+) load warnings, ([0-9]+) of them an inertia violating"
  warnings triangle)
if(NOT warnings EQUAL 4 OR NOT triangle EQUAL 4)
  message(FATAL_ERROR "expected 4 load warnings, all 4 the thigh inertias; got ${warnings}, ${triangle} of them")
endif()
match("\n  trunk orientation ([0-9.]+) deg" orientation)
above("${orientation}" 0.2 "trunk orientation, usual vs complete model at touch-down (deg)")
match("\n  joint angles up to ([0-9.]+) deg" joints)
above("${joints}" 0.5 "joint angles, usual vs complete model at touch-down (deg)")
foreach(model complete usual)
  match("\n  ${model} +[0-9.]+ kg m\\^2/s, largest change ([0-9.e+-]+) relative" drift)
  below("${drift}" 1e-09 "${model} model: change of its angular momentum about the centre of mass")
  match("\n  ${model} +constant to ([0-9.e+-]+) J" bookkeeping)
  below("${bookkeeping}" 1e-08 "${model} model: change of T + U - work (J)")
endforeach()
match("rotors' spin in the complete model's flight: up to [0-9.]+ kg m\\^2/s, ([0-9.]+)% of the total" spin)
above("${spin}" 10 "rotor spin momentum, percent of the angular momentum")
match("\n  hip +[0-9.]+ N m of [0-9.]+ N m \\(([0-9.]+)%\\)" hip)
above("${hip}" 30 "hip torque difference, percent of the peak hip torque")

file(STRINGS "${OUTPUT}/legged.csv" rows)
list(LENGTH rows row_count)
list(GET rows 0 header)
if(NOT row_count EQUAL 302 OR NOT header MATCHES "^t,roll_complete,.*,orientation_difference_deg$")
  message(FATAL_ERROR "legged.csv: ${row_count} lines (expected a header and 301 rows), header '${header}'")
endif()
file(READ "${OUTPUT}/legged.svg" svg)
if(NOT svg MATCHES "^<svg .*<polyline.*</svg>\n$")
  message(FATAL_ERROR "legged.svg is not a complete SVG with polylines")
endif()

run_program("${LEGGED}" rc out err "${OUTPUT}/no_such_model.urdf" "${OUTPUT}/unused")
if(NOT rc STREQUAL "1" OR NOT err MATCHES "no_such_model\\.urdf")
  message(FATAL_ERROR "geardyn-legged <missing file>: exit ${rc}, expected 1 and the path; stderr:\n${err}")
endif()
message(STATUS "geardyn-legged: trunk ${orientation} deg and joints ${joints} deg off at touch-down; rotor spin "
  "${spin}% of the angular momentum; hip torques ${hip}% off")
