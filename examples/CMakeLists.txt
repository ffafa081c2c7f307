# Numbered examples; each is built and run as a test, so CI keeps them working.
foreach(example 01_fig5_piece 02_polytope_vertices 03_form_closure 04_contacts_from_geometry
                05_contact_modes)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE polycone::polycone)
  target_compile_options(example_${example} PRIVATE ${POLYCONE_WARNINGS})
endforeach()
if(POLYCONE_BUILD_TESTS)
  add_test(NAME example_01_fig5_piece COMMAND example_01_fig5_piece)
  add_test(NAME example_03_form_closure COMMAND example_03_form_closure)
  add_test(NAME example_04_contacts_from_geometry COMMAND example_04_contacts_from_geometry)
  add_test(NAME example_05_contact_modes COMMAND example_05_contact_modes)
  add_test(NAME example_02_polytope_vertices
           COMMAND example_02_polytope_vertices ${CMAKE_CURRENT_SOURCE_DIR}/data/cube3.ine)
endif()

# The example cone files through the CLI, each checked for the answer its header states.
if(POLYCONE_BUILD_TESTS)
  function(polycone_example_file name file regex)
    add_test(NAME example_file_${name} COMMAND polycone_cli convert ${CMAKE_CURRENT_SOURCE_DIR}/data/${file})
    set_tests_properties(example_file_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  endfunction()
  polycone_example_file(cube3 cube3.ine "begin\n 8 4 integer\n")
  polycone_example_file(fig5_A1 fig5_A1.ine "V-representation\nbegin\n 1 4 integer\n 0 1 0 0\nend")
  polycone_example_file(fig5_force_set fig5_force_set.ext "H-representation\nbegin\n 1 4 integer\n 0 -1 0 0\nend")
  polycone_example_file(octahedron octahedron.ext "begin\n 8 4 integer\n")
  polycone_example_file(halfplane_strip halfplane_strip.ine "linearity 1 2\nbegin\n 2 4 integer\n")
endif()
