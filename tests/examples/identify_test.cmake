# The identification example (examples/identify) end to end: runs the built binary
# (-DIDENTIFY=<path>) and checks what its output claims (docs/identification.md):
#   - exit status 0, and the same output on a second run (everything is seeded);
#   - every base parameter identified with the complete model lies within 4 standard
#     deviations of its true value K pi;
#   - the usual (diagonal-armature) model's estimates do not: some lie beyond 4;
#   - on the validation trajectory the usual model's RMS prediction error is larger than
#     the complete model's, overall and relative to each joint's torque;
#   - bad command lines exit 2 and a model that does not load exits 1, with a message.
#   cmake -DIDENTIFY=build-id/examples/geardyn-identify -P tests/examples/identify_test.cmake
cmake_minimum_required(VERSION 3.16)
if(NOT IDENTIFY)
  message(FATAL_ERROR "identify_test.cmake: pass -DIDENTIFY=<path of geardyn-identify>")
endif()

include("${CMAKE_CURRENT_LIST_DIR}/run_program.cmake")

function(absolute value out)
  string(REGEX REPLACE "^-" "" magnitude "${value}")
  set(${out} "${magnitude}" PARENT_SCOPE)
endfunction()

run_program("${IDENTIFY}" rc out err)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "geardyn-identify exited with ${rc}:\n${err}")
endif()
run_program("${IDENTIFY}" rc_again out_again err_again)
if(NOT out STREQUAL out_again)
  message(FATAL_ERROR "geardyn-identify printed different output on a second run")
endif()

# The table rows: b<k> name true, then estimate, std dev, err/sd for the complete and
# the usual model (one table for both when their base parameters coincide).
string(REGEX MATCHALL "\nb[0-9]+ +[^\n]+" rows "${out}")
list(LENGTH rows row_count)
if(row_count EQUAL 0)
  message(FATAL_ERROR "no base-parameter rows in the output:\n${out}")
endif()
string(REGEX MATCH "\n  base parameters +([0-9]+) +([0-9]+)" counts "${out}")
set(complete_count "${CMAKE_MATCH_1}")
set(usual_count "${CMAKE_MATCH_2}")
if(NOT complete_count EQUAL usual_count)
  message(FATAL_ERROR "the models have ${complete_count} and ${usual_count} base parameters; "
    "this test reads the PUMA's single table of both")
endif()
if(NOT row_count EQUAL complete_count)
  message(FATAL_ERROR "${row_count} table rows for ${complete_count} base parameters:\n${out}")
endif()
set(usual_worst 0)
foreach(row IN LISTS rows)
  string(STRIP "${row}" row)
  string(REGEX REPLACE " +" ";" fields "${row}")
  list(LENGTH fields field_count)
  if(NOT field_count EQUAL 9)
    message(FATAL_ERROR "a table row without 9 fields: '${row}'")
  endif()
  list(GET fields 5 complete_error)
  list(GET fields 8 usual_error)
  absolute("${complete_error}" complete_error)
  absolute("${usual_error}" usual_error)
  if(NOT complete_error LESS 4)
    message(FATAL_ERROR "complete model: estimate beyond 4 standard deviations of the truth: '${row}'")
  endif()
  if(usual_error GREATER usual_worst)
    set(usual_worst "${usual_error}")
  endif()
endforeach()
if(NOT usual_worst GREATER 4)
  message(FATAL_ERROR "usual model: no estimate beyond 4 standard deviations (largest ${usual_worst}); "
    "the bias the example demonstrates is gone")
endif()

# Validation: "all <RMS tau> <complete> <usual> <ratio>" and "all, rel. <complete>% <usual>% <ratio>".
string(REGEX MATCH "\nall +([0-9.e+-]+) +([0-9.e+-]+) +([0-9.e+-]+)" all_line "${out}")
set(complete_rms "${CMAKE_MATCH_2}")
set(usual_rms "${CMAKE_MATCH_3}")
string(REGEX MATCH "\nall, rel\\. +([0-9.e+-]+)% +([0-9.e+-]+)%" relative_line "${out}")
set(complete_relative "${CMAKE_MATCH_1}")
set(usual_relative "${CMAKE_MATCH_2}")
if(NOT all_line OR NOT relative_line)
  message(FATAL_ERROR "no validation summary in the output:\n${out}")
endif()
if(NOT usual_rms GREATER complete_rms OR NOT usual_relative GREATER complete_relative)
  message(FATAL_ERROR "validation: the usual model predicts no worse than the complete one "
    "(RMS ${usual_rms} vs ${complete_rms} N m, relative ${usual_relative}% vs ${complete_relative}%)")
endif()

# Bad command lines: exit status 2 and a message naming the problem.
foreach(case "--noise;abc;needs a number" "--noise;0;must be > 0" "--seed;-3;needs an integer"
    "--frobnicate;;unknown argument" "--model;;needs a value")
  list(GET case 0 option)
  list(GET case 1 value)
  list(GET case 2 expected)
  if(value STREQUAL "")
    run_program("${IDENTIFY}" rc out err "${option}")
  else()
    run_program("${IDENTIFY}" rc out err "${option}" "${value}")
  endif()
  if(NOT rc STREQUAL "2" OR NOT err MATCHES "${expected}")
    message(FATAL_ERROR "geardyn-identify ${option} ${value}: exit ${rc}, expected 2 and '${expected}'; stderr:\n${err}")
  endif()
endforeach()
run_program("${IDENTIFY}" rc out err --model "${CMAKE_CURRENT_LIST_DIR}/no_such_model.urdf")
if(NOT rc STREQUAL "1" OR NOT err MATCHES "no_such_model\\.urdf")
  message(FATAL_ERROR "geardyn-identify --model <missing file>: exit ${rc}, expected 1 and the path; stderr:\n${err}")
endif()
message(STATUS "geardyn-identify: ${row_count} base parameters, complete model within 4 sd, "
  "usual model up to ${usual_worst} sd off; validation RMS ${complete_rms} vs ${usual_rms} N m")
