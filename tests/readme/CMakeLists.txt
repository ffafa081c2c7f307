# Every command the README shows runs as written (tests/readme/check_readme.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME readme_commands
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR})
