# Scenes with geometry through the CLI (issue 13): every bad scene in bad/expected.tsv gives
# exit code 2 and its golden message from `polycone contacts` (and the same from `analyze`);
# the examples in examples/geometry give the verdicts that check_geometry_examples.py states.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/bad/expected.tsv lines)
foreach(line IN LISTS lines)
  if(line MATCHES "^#")
    continue()
  endif()
  string(REPLACE "\t" ";" fields "${line}")
  list(GET fields 0 file)
  list(GET fields 1 code)
  list(GET fields 2 regex)
  foreach(command contacts analyze)
    add_test(NAME geometry_bad_${command}_${file}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:polycone_cli>;${command};${file}"
        -DEXPECT_CODE=${code} "-DEXPECT_REGEX=${regex}" -DWORKDIR=${CMAKE_CURRENT_SOURCE_DIR}/bad
        -P ${PROJECT_SOURCE_DIR}/tests/cli_analyze/run_expect.cmake)
  endforeach()
endforeach()

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME geometry_examples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_geometry_examples.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/work)

# Scale invariance (issue 26): the examples with every length times 1e200 and 1e-200 give the
# same contacts (scaled), verdicts, plans and grasps through contacts, analyze, assembly and
# synth grasp.
add_test(NAME geometry_scale_invariance
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scale_invariance.py
          $<TARGET_FILE:polycone_cli> ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/scale_work)

# The time limit, SIGTERM and SIGINT on a box of 101,568 triangles (issue 26): `assembly` and
# `contacts` stop promptly with exit 3, 143 and 130.
add_test(NAME geometry_mesh_limits
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_limits.py
          $<TARGET_FILE:polycone_cli> ${CMAKE_CURRENT_BINARY_DIR}/limits_work)
