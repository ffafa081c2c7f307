add_library(polycone
  core/errors.cpp
  core/time_limit.cpp
  numeric/integer.cpp
  numeric/sqrt.cpp
  linalg/elimination.cpp
  lp/simplex.cpp
  lp/float_simplex.cpp
  lp/verified.cpp
  lp/cone_membership.cpp
  cone/forms.cpp
  cone/double_description.cpp
  cone/conversion.cpp
  cone/preprocess.cpp
  cone/reverse_search.cpp
  cone/float_verification.cpp
  cone/cone.cpp
  cone/operations.cpp
  cone/decisions.cpp
  cone/cone_union.cpp
  contact/scene.cpp
  contact/friction.cpp
  geometry/polygon.cpp
  geometry/triangulate.cpp
  geometry/polyhedron.cpp
  geometry/pose.cpp
  geometry/locate.cpp
  geometry/contacts.cpp
  geometry/planar_touch.cpp
  geometry/spatial_touch.cpp
  geometry/factories.cpp
  analysis/displacements.cpp
  analysis/forces.cpp
  analysis/analyze.cpp
  analysis/form_closure_test.cpp
  analysis/modes.cpp
  analysis/sliding.cpp
  analysis/planar.cpp
  analysis/quality.cpp
  analysis/resists.cpp
  assembly/assembly.cpp
  assembly/directions.cpp
  assembly/blocking.cpp
  geometry/convex_pieces.cpp
  assembly/ndbg.cpp
  assembly/motions.cpp
  assembly/sequence.cpp
  assembly/plan.cpp
  synthesis/candidates.cpp
  synthesis/grasp.cpp
  synthesis/fixture.cpp
  numeric/quadratic_tower.cpp
  io/cdd_format.cpp
  io/cdd_cone.cpp
  io/json_value.cpp
  io/json_text.cpp
  io/scene_json.cpp
  io/scene_geometry_json.cpp
  io/scene_json_write.cpp
  io/mesh_file.cpp
  io/mesh_obj.cpp
  io/mesh_text.cpp
  io/mesh_stl.cpp
  io/report_json.cpp
  io/report_text.cpp
  io/modes_report.cpp
  io/assembly_json.cpp
  io/assembly_report.cpp
  io/synthesis_json.cpp
  io/fixture_json.cpp
  picture/svg_writer.cpp
  picture/scene_picture.cpp
  picture/scene_panel.cpp
  picture/cone_picture.cpp
  picture/assembly_picture.cpp
  picture/fixture_picture.cpp
)
add_library(polycone::polycone ALIAS polycone)
target_include_directories(polycone PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Internal headers are named from src/ ("numeric/quadratic_tower.hpp") when another module
# uses them.
target_include_directories(polycone PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(polycone PUBLIC cxx_std_20)
target_compile_options(polycone PRIVATE ${POLYCONE_WARNINGS})
target_link_libraries(polycone PUBLIC polycone_gmp::gmpxx)
# std::thread: ConversionOptions::threads splits a conversion's adjacency tests
find_package(Threads REQUIRED)
target_link_libraries(polycone PUBLIC Threads::Threads)
# nlohmann-json is header-only and used inside the library only, to write JSON (reports);
# scene files are read by our own parser (io/json_value.cpp, which says why).
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(polycone PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(polycone PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Mesh files (io/mesh_*.cpp): OBJ, STL and OFF are read by our own small exact readers (OBJ
# was read by tinyobjloader until its 8-bit face sizes corrupted faces of 256 vertices).
