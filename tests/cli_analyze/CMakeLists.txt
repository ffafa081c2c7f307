# Golden tests of `polycone analyze`: every bad scene in bad/expected.tsv gives its exit code
# and a message naming the file and the JSON path; the example scenes give the paper's and
# the classical answers (check_reports.py).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/bad/expected.tsv lines)
foreach(line IN LISTS lines)
  if(line MATCHES "^#")
    continue()
  endif()
  string(REPLACE "\t" ";" fields "${line}")
  list(GET fields 0 file)
  list(GET fields 1 code)
  list(GET fields 2 regex)
  add_test(NAME analyze_bad_${file}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:polycone_cli>;analyze;${file}"
      -DEXPECT_CODE=${code} "-DEXPECT_REGEX=${regex}" -DWORKDIR=${CMAKE_CURRENT_SOURCE_DIR}/bad
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
endforeach()

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME analyze_example_reports
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reports.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR}/examples/scenes)
