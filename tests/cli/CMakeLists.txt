# Golden tests of the CLI: test_cli runs the built `polycone` on the files in bad/ (one
# test per line of bad/expected.tsv: exit code and message) and good/ (outputs checked by
# reading them back with read_cdd).
polycone_add_test(test_cli test_cli.cpp)
add_dependencies(test_cli polycone_cli)
target_compile_definitions(test_cli PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  POLYCONE_VERSION="${PROJECT_VERSION}")

# test_cli_ops: the cone subcommands (dual, intersect, sum, project, info, test) on the
# cones in cones/, with their JSON certificates checked exactly.
find_package(nlohmann_json 3 CONFIG REQUIRED)
polycone_add_test(test_cli_ops test_cli_ops.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_ops polycone_cli)
target_compile_definitions(test_cli_ops PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}")

# test_cli_io: what every command shares ('-' as stdin, output paths, --time-limit, usage
# messages); it reads the example scenes and tests/cli_analyze/bad too.
polycone_add_test(test_cli_io test_cli_io.cpp)
add_dependencies(test_cli_io polycone_cli)
target_compile_definitions(test_cli_io PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}")

# test_cli_limits: every limit hit through the CLI and the C++ API, and Ctrl-C / SIGTERM
polycone_add_test(test_cli_limits test_cli_limits.cpp)
add_dependencies(test_cli_limits polycone_cli)
target_compile_definitions(test_cli_limits PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# test_cli_assembly: `polycone assembly` on the examples (JSON keys, SVG frames, stdin) and
# on the bad files of assembly_bad/ (exit code 2, the message naming the JSON path).
polycone_add_test(test_cli_assembly test_cli_assembly.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_assembly polycone_cli)
target_compile_definitions(test_cli_assembly PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# test_cli_synth: `polycone synth grasp` and `polycone batch` as a user runs them: the
# examples' reports, threads against one thread, batch lines against the single commands,
# and the bad files of synth_bad/.
polycone_add_test(test_cli_synth test_cli_synth.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_synth polycone_cli)
target_compile_definitions(test_cli_synth PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Synthesis under MPI: 2 ranks (oversubscribed on any machine) give the serial report.
if(POLYCONE_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  foreach(case "hexagon_friction.json;3;--all" "l_part.json;7;--all" "l_part.json;7;--best 3")
    list(GET case 0 scene)
    list(GET case 1 k)
    list(GET case 2 mode)
    string(MAKE_C_IDENTIFIER "${scene}_${mode}" id)
    add_test(NAME synth_mpi_two_ranks_${id}
             COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:polycone_cli>
                     -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                     -DSCENE=${PROJECT_SOURCE_DIR}/examples/synthesis/${scene} -DFINGERS=${k}
                     "-DMODE=${mode}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mpi_${id}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.cmake)
    set_tests_properties(synth_mpi_two_ranks_${id} PROPERTIES LABELS mpi)
  endforeach()
endif()

# test_output_file: the CLI's outputs appear whole or not at all (a stop while writing
# leaves OUT as it was); built from the CLI's own source.
polycone_add_test(test_output_file test_output_file.cpp
                  ${PROJECT_SOURCE_DIR}/apps/polycone/output_file.cpp)
target_include_directories(test_output_file PRIVATE ${PROJECT_SOURCE_DIR})
