polycone_add_test(test_modes test_modes.cpp)
target_compile_definitions(test_modes PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `polycone modes` on the examples (counts by hand, witnesses checked in Python), and its
# errors: bad input is exit code 2 naming the file and JSON path, a limit is exit code 3.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME modes_cli_examples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_modes_cli.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR}/examples/modes)
set(run_expect ${PROJECT_SOURCE_DIR}/tests/cli_analyze/run_expect.cmake)
add_test(NAME modes_bad_zero_normal
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:polycone_cli>;modes;zero_normal.json"
    -DEXPECT_CODE=2 "-DEXPECT_REGEX=zero_normal\\.json: contacts\\[0\\]\\.normal: the normal is zero"
    -DWORKDIR=${PROJECT_SOURCE_DIR}/tests/cli_analyze/bad -P ${run_expect})
add_test(NAME modes_bad_typo_key
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:polycone_cli>;modes;typo_key.json;--friction"
    -DEXPECT_CODE=2 "-DEXPECT_REGEX=typo_key\\.json: .*"
    -DWORKDIR=${PROJECT_SOURCE_DIR}/tests/cli_analyze/bad -P ${run_expect})
add_test(NAME modes_limit
  COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:polycone_cli>;modes;box_on_table.json;--friction;--max-modes;9"
    -DEXPECT_CODE=3 "-DEXPECT_REGEX=the contact modes: more than 9 modes; raise the limit \\(--max-modes\\) to go on"
    -DWORKDIR=${PROJECT_SOURCE_DIR}/examples/modes -P ${run_expect})
