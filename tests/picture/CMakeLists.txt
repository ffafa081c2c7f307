# SVG pictures (issue 5): the writers of polycone/picture/svg.hpp (test_svg.cpp), and the pictures
# of the CLI checked by check_svg.py: as XML (well-formed, one group per contact, arrows
# counted against the JSON report, contacts at their scene coordinates), rendered to PNG by
# rsvg-convert (Debian librsvg2-bin, see scripts/bootstrap.sh) and found not blank, and
# docs/*.svg (fig5.svg for the README) up to date with the command that makes them.
polycone_add_test(test_svg test_svg.cpp)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_program(POLYCONE_RSVG_CONVERT rsvg-convert)
if(NOT POLYCONE_RSVG_CONVERT)
  message(WARNING "rsvg-convert not found (Debian librsvg2-bin): svg_render will fail")
endif()

set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_svg.py
    --polycone $<TARGET_FILE:polycone_cli> --source ${PROJECT_SOURCE_DIR})
add_test(NAME svg_structure COMMAND ${check} --out ${CMAKE_CURRENT_BINARY_DIR}/structure structure)
add_test(NAME svg_render COMMAND ${check} --out ${CMAKE_CURRENT_BINARY_DIR}/render
         --rsvg "${POLYCONE_RSVG_CONVERT}" render)
add_test(NAME svg_docs COMMAND ${check} --out ${CMAKE_CURRENT_BINARY_DIR}/docs docs)
# Label overlap (issue 31): every planar picture of the examples and the README, and docs/*.svg:
# no two text boxes meet, no arrowhead or glyph covers a label, labels inside their frames.
add_test(NAME svg_labels COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.py
         --polycone $<TARGET_FILE:polycone_cli> --source ${PROJECT_SOURCE_DIR}
         --out ${CMAKE_CURRENT_BINARY_DIR}/labels)
