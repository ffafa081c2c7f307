# core/: the Budget (deadline, stop request, limits by option key, progress), parallel_for
# (labelled threads: the ThreadSanitizer preset runs it), and errors carrying option keys.
polycone_add_test(test_budget test_budget.cpp)
polycone_add_test(test_parallel test_parallel.cpp LABELS threads)
polycone_add_test(test_option_keys test_option_keys.cpp)
# the CLI's spelling of the keys (apps/polycone/option_spelling.hpp, header-only)
target_include_directories(test_option_keys PRIVATE ${PROJECT_SOURCE_DIR})
# the CLI's progress line on a pseudo-terminal, --quiet, stdout unchanged
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli_progress_line
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_progress_line.py
          $<TARGET_FILE:polycone_cli> ${CMAKE_CURRENT_BINARY_DIR}/progress_line)
