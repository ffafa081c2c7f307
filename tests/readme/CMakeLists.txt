# Every command the README shows runs as written (tests/readme/check_readme.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME readme_commands
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR})

# The documents stand alone: links resolve inside the repository, and every citation of
# CONVENTIONS.md names one of docs/CONVENTIONS.md's sections (tests/readme/check_docs.py).
add_test(NAME docs_stand_alone
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
