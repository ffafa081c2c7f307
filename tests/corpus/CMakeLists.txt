# The corpus of issue 28 (scripts/make-corpus.py): each item's answer through
# `polycone assembly --json` against the one worked out in check_corpus.py, every step checked
# by corpus_oracle (the separating axis theorem over geometry::convex_pieces, the pieces'
# volumes checked against the mesh's); rotated by rational rotations (the same verdicts, the
# directions rotated); bad meshes (exit 2 naming the file and the first bad face or edge).
# The 1024-segment pegs, the boxes of 10^5 triangles and the timings are bench/assembly's.
add_executable(corpus_oracle corpus_oracle.cpp)
target_link_libraries(corpus_oracle PRIVATE polycone::polycone)
target_include_directories(corpus_oracle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(corpus_oracle PRIVATE ${POLYCONE_WARNINGS})

find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(corpus_cases peg-blind-48 peg-through-48 peg-blind-256 peg-through-256 shaft-bearing gears
    burr3 burr6 bracket sphere
    rotated:peg-blind-48 rotated:peg-through-48 rotated:shaft-bearing rotated:gears
    rotated:burr3 rotated:burr6 rotated:bracket
    bad:open bad:nonmanifold bad:inverted bad:selfintersecting)
foreach(case IN LISTS corpus_cases)
  string(REPLACE ":" "_" id "${case}")
  add_test(NAME corpus_${id}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.py
            $<TARGET_FILE:polycone_cli> $<TARGET_FILE:corpus_oracle> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/work/${id} ${case})
  # The large items (seconds to a minute each in Release) are labelled heavy too: the
  # sanitizer presets leave them out, the release test run has them.
  set(labels corpus)
  if(case MATCHES "256|gears|sphere")
    list(APPEND labels heavy)
  endif()
  set_tests_properties(corpus_${id} PROPERTIES LABELS "${labels}")
endforeach()
