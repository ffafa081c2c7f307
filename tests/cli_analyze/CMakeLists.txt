# Golden tests of `polycone analyze`: every bad scene in bad/expected.tsv gives its exit code
# and a message naming the file and the JSON path (or line and column); the example scenes
# give the paper's and the classical answers (check_reports.py).
#
# Rows whose file starts with "generated/" name inputs too large to commit (10^6 nested
# brackets, a number of 10^6 digits): make_generated.cmake writes them at test time, as the
# fixture analyze_generated_inputs, into this build folder.
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_test(NAME analyze_generated_inputs
  COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${generated_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/make_generated.cmake)
set_tests_properties(analyze_generated_inputs PROPERTIES FIXTURES_SETUP analyze_generated)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/bad/expected.tsv lines)
foreach(line IN LISTS lines)
  if(line MATCHES "^#")
    continue()
  endif()
  string(REPLACE "\t" ";" fields "${line}")
  list(GET fields 0 file)
  list(GET fields 1 code)
  list(GET fields 2 regex)
  set(workdir ${CMAKE_CURRENT_SOURCE_DIR}/bad)
  if(file MATCHES "^generated/(.*)$")
    set(file ${CMAKE_MATCH_1})
    set(workdir ${generated_dir})
  endif()
  add_test(NAME analyze_bad_${file}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:polycone_cli>;analyze;${file}"
      -DEXPECT_CODE=${code} "-DEXPECT_REGEX=${regex}" -DWORKDIR=${workdir}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
  if(workdir STREQUAL generated_dir)
    set_tests_properties(analyze_bad_${file} PROPERTIES FIXTURES_REQUIRED analyze_generated)
  endif()
endforeach()

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME analyze_example_reports
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reports.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR}/examples/scenes)

add_test(NAME analyze_unions
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_unions.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR}/examples/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/unions)
set_tests_properties(analyze_unions PROPERTIES TIMEOUT 600)
