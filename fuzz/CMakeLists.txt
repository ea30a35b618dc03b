# The libFuzzer targets (docs/fuzzing.md): a project of its own that builds geardyn's
# sources (the parent directory, without its tests, examples and install rules) with
# clang, AddressSanitizer and UndefinedBehaviorSanitizer. `fuzz/run` configures it in
# build-fuzz/:
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.16)
project(geardyn_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzers need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Every geardyn object instrumented for coverage and the sanitizers; libFuzzer's main is
# linked only into the fuzzers. Assertions stay on (-UNDEBUG), so Eigen's checks fire.
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(${sanitize} -fsanitize=fuzzer-no-link -UNDEBUG)
add_link_options(${sanitize})

set(GEARDYN_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(GEARDYN_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
set(GEARDYN_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(GEARDYN_INSTALL OFF CACHE BOOL "" FORCE)
set(GEARDYN_BUILD_URDF ON CACHE BOOL "" FORCE)
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/.." geardyn EXCLUDE_FROM_ALL)

foreach(target urdf_fuzzer csv_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE geardyn::urdf geardyn_cli_csv)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
