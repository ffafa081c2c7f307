# bench_decomposition (issue 28): convex pieces and seconds against triangles, beside CGAL's
# convex_decomposition_3 (cgal_decomposition, its own program: CGAL is GPL and is never
# linked with polycone). Built only when CGAL (Debian libcgal-dev) is found.
find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "polycone: CGAL (Debian libcgal-dev) not found, bench/decomposition is skipped")
  return()
endif()
add_executable(bench_decomposition bench_decomposition.cpp)
target_include_directories(bench_decomposition PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_decomposition PRIVATE polycone::polycone)
target_compile_options(bench_decomposition PRIVATE ${POLYCONE_WARNINGS})
add_executable(cgal_decomposition cgal_decomposition.cpp)
target_link_libraries(cgal_decomposition PRIVATE CGAL::CGAL)
