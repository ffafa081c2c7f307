# Assembly planning (issue 16): direction cells, blocking, NDBG, sequences, examples.
foreach(t test_directions test_blocking test_sequence test_big_meshes test_boundary_cells)
  polycone_add_test(${t} ${t}.cpp)
  target_compile_definitions(${t} PRIVATE POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endforeach()
