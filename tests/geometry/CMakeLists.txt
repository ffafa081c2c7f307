# The geometry module (issue 13): shapes, poses, local forms, contacts, meshes, invariance.
foreach(t test_shapes test_contacts test_invariance test_hull_centroid
        test_kernel)
  polycone_add_test(${t} ${t}.cpp)
  target_compile_definitions(${t} PRIVATE POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endforeach()
polycone_add_test(test_convex_pieces test_convex_pieces.cpp)
# The contacts of large meshes, saddles and overlaps (issue 28); test_bvh reads internal
# headers (src/geometry/bvh.hpp, self_intersection.hpp).
polycone_add_test(test_overlap test_overlap.cpp)
polycone_add_test(test_saddle test_saddle.cpp)
polycone_add_test(test_bvh test_bvh.cpp)
target_include_directories(test_bvh PRIVATE ${PROJECT_SOURCE_DIR}/src)
# make_polyhedron() in integers against rationals (reads src/geometry/self_intersection.hpp).
polycone_add_test(test_mesh_grid test_mesh_grid.cpp)
target_include_directories(test_mesh_grid PRIVATE ${PROJECT_SOURCE_DIR}/src)
