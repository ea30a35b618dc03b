# Tests of the `geardyn` tool (src/cli/): its CSV unit, and the built binary end to end.

geardyn_add_test(cli_csv_test csv_test.cpp)
target_link_libraries(cli_csv_test PRIVATE geardyn_cli_csv)

# Runs the binary (through the shell, or fork and exec with pipes, so POSIX only) on the
# bundled models and on files it writes, and compares with the library's rnea on the model
# loadFile gives. The streaming test reads the tool's output on a thread of its own.
if(UNIX)
  find_package(Threads REQUIRED)
  geardyn_add_test(cli_test cli_test.cpp)
  target_link_libraries(cli_test PRIVATE geardyn::urdf Threads::Threads)
  target_compile_definitions(cli_test PRIVATE
    "GEARDYN_CLI=\"$<TARGET_FILE:geardyn-cli>\""
    "GEARDYN_EXAMPLES_DIR=\"${PROJECT_SOURCE_DIR}/examples\"")
  add_dependencies(cli_test geardyn-cli)
endif()
