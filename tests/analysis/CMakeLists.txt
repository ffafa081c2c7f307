polycone_add_test(test_analysis test_analysis.cpp)
target_compile_definitions(test_analysis PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
polycone_add_test(test_analysis_cddlib test_analysis_cddlib.cpp LIBS polycone_test_support)
polycone_add_test(test_form_closure_test test_form_closure_test.cpp)
target_compile_definitions(test_form_closure_test PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
polycone_add_test(test_any_contacts test_any_contacts.cpp LIBS polycone_test_support)
target_compile_definitions(test_any_contacts PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
polycone_add_test(test_coulomb test_coulomb.cpp LIBS polycone_test_support)
polycone_add_test(test_planar test_planar.cpp)
polycone_add_test(test_analyze_one_pass test_analyze_one_pass.cpp)
target_compile_definitions(test_analyze_one_pass PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# white-box: each analysis validates its scene once (src/contact/validation_count.hpp)
polycone_add_test(test_validate_once test_validate_once.cpp)
target_include_directories(test_validate_once PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Contact modes (analysis/modes.hpp)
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

# Grasp quality (the Ferrari-Canny epsilon), the resistance test and soft-finger contacts.
polycone_add_test(test_quality test_quality.cpp)
polycone_add_test(test_resists test_resists.cpp LIBS polycone_test_support)
polycone_add_test(test_soft_fingers test_soft_fingers.cpp)
find_package(nlohmann_json 3 CONFIG REQUIRED)
polycone_add_test(test_quality_cli test_quality_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_quality_cli polycone_cli)
target_compile_definitions(test_quality_cli PRIVATE
  POLYCONE_CLI_PATH="$<TARGET_FILE:polycone_cli>"
  POLYCONE_CLI_DATA="${CMAKE_CURRENT_SOURCE_DIR}/quality_data"
  POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
