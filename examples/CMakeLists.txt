# The examples build in two ways:
#   - as part of geardyn's build (GEARDYN_BUILD_EXAMPLES), using the in-tree
#     geardyn::geardyn target;
#   - on their own against an installed geardyn:
#       cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<geardyn prefix>
cmake_minimum_required(VERSION 3.16)
project(geardyn_examples LANGUAGES CXX)

if(NOT TARGET geardyn::geardyn)
  find_package(geardyn CONFIG REQUIRED OPTIONAL_COMPONENTS urdf)
endif()

function(geardyn_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE geardyn::geardyn)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
  # In geardyn's own build with tests on, every example must also run cleanly.
  if(GEARDYN_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name})
    set_tests_properties(example.${name} PROPERTIES TIMEOUT 120)
  endif()
endfunction()

geardyn_add_example(geardyn-elbow elbow/main.cpp)

# Need the URDF component for the bundled PUMA 560 and Mini Cheetah.
if(TARGET geardyn::urdf)
  geardyn_add_example(geardyn-simulate simulate/main.cpp)
  target_link_libraries(geardyn-simulate PRIVATE geardyn::urdf)
  target_compile_definitions(geardyn-simulate PRIVATE GEARDYN_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  geardyn_add_example(geardyn-identify identify/main.cpp)
  target_link_libraries(geardyn-identify PRIVATE geardyn::urdf)
  target_compile_definitions(geardyn-identify PRIVATE GEARDYN_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  geardyn_add_example(geardyn-legged legged/main.cpp)
  target_link_libraries(geardyn-legged PRIVATE geardyn::urdf)
  target_compile_definitions(geardyn-legged PRIVATE GEARDYN_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
