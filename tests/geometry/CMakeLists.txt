# The geometry module (issue 13): shapes, poses, local forms, contacts, meshes, invariance.
foreach(t test_shapes test_contacts test_invariance test_hull_centroid
        test_kernel)
  polycone_add_test(${t} ${t}.cpp)
  target_compile_definitions(${t} PRIVATE POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endforeach()
