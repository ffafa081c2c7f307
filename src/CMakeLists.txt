# The library, one object library per module, lowest first (docs/ARCHITECTURE.md). Each
# module names the modules it may use; an #include of any other module's header fails the
# build (cmake/check_module_includes.cmake, run before the module compiles). To add a
# source file, list it in its module's block.
# std::thread: ConversionOptions::threads splits a conversion's adjacency tests
find_package(Threads REQUIRED)
include(polyconeModules)

polycone_module(core
  SOURCES
    core/errors.cpp
    core/budget.cpp
    core/parallel.cpp
)
polycone_module(numeric
  USES core
  SOURCES
    numeric/integer.cpp
    numeric/sqrt.cpp
    numeric/quadratic_tower.cpp
    numeric/gmp_memory.cpp
)
polycone_module(linalg
  USES core numeric
  SOURCES
    linalg/elimination.cpp
)
polycone_module(lp
  USES core numeric
  SOURCES
    lp/simplex.cpp
    lp/float_simplex.cpp
    lp/verified.cpp
    lp/cone_membership.cpp
    lp/cone_lp.cpp
)
polycone_module(cone
  USES core numeric linalg lp
  SOURCES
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
)
polycone_module(contact
  USES core numeric linalg lp cone
  SOURCES
    contact/scene.cpp
    contact/friction.cpp
)
polycone_module(geometry
  USES core numeric linalg lp cone contact
  SOURCES
    geometry/polygon.cpp
    geometry/triangulate.cpp
    geometry/polyhedron.cpp
    geometry/pose.cpp
    geometry/locate.cpp
    geometry/contacts.cpp
    geometry/planar_touch.cpp
    geometry/spatial_touch.cpp
    geometry/bvh.cpp
    geometry/self_intersection.cpp
    geometry/overlap.cpp
    geometry/factories.cpp
    geometry/convex_pieces.cpp
)
polycone_module(analysis
  USES core numeric linalg lp cone contact geometry
  SOURCES
    analysis/displacements.cpp
    analysis/forces.cpp
    analysis/analyze.cpp
    analysis/form_closure_test.cpp
    analysis/modes.cpp
    analysis/sliding.cpp
    analysis/planar.cpp
    analysis/quality.cpp
    analysis/resists.cpp
)
polycone_module(assembly
  USES core numeric linalg lp cone contact geometry analysis
  SOURCES
    assembly/assembly.cpp
    assembly/directions.cpp
    assembly/boundary_cells.cpp
    assembly/blocking.cpp
    assembly/ndbg.cpp
    assembly/motions.cpp
    assembly/sequence.cpp
    assembly/plan.cpp
)
polycone_module(synthesis
  USES core numeric linalg lp cone contact geometry analysis
  SOURCES
    synthesis/candidates.cpp
    synthesis/grasp.cpp
    synthesis/grasp_filter.cpp
    synthesis/grasp_regions.cpp
    synthesis/fixture.cpp
)
polycone_module(io
  USES core numeric linalg lp cone contact geometry analysis assembly synthesis
  SOURCES
    io/json_value.cpp
    io/json_writer.cpp
    io/json_text.cpp
    io/cdd_file.cpp
    io/cdd_cone.cpp
    io/mesh_file.cpp
    io/mesh_obj.cpp
    io/mesh_text.cpp
    io/mesh_stl.cpp
    io/scene_json.cpp
    io/scene_geometry_json.cpp
    io/scene_json_write.cpp
    io/assembly_file.cpp
    io/synthesis_scene_file.cpp
    io/fixture_scene_file.cpp
    io/analysis_report.cpp
    io/modes_report.cpp
    io/quality_report.cpp
    io/resists_report.cpp
    io/decisions_report.cpp
    io/info_report.cpp
    io/grasps_report.cpp
    io/fixtures_report.cpp
    io/assembly_report.cpp
    io/questions.cpp
)
# nlohmann-json is header-only and used inside io only, to hold the documents the one JSON
# writer writes (io/json_writer.hpp); JSON is read by our own parser (io/json_value.cpp, which
# says why).
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(polycone_io PRIVATE nlohmann_json::nlohmann_json)
polycone_module(picture
  USES core numeric linalg lp cone contact geometry analysis assembly synthesis io
  SOURCES
    picture/svg_writer.cpp
    picture/scene_picture.cpp
    picture/scene_panel.cpp
    picture/cone_picture.cpp
    picture/polytope_picture.cpp
    picture/spatial_picture.cpp
    picture/grasp_picture.cpp
    picture/assembly_picture.cpp
    picture/fixture_picture.cpp
    picture/html_viewer.cpp
)
# The 3-D viewer of `--html` (src/picture/html_viewer.cpp): three.js, vendored in web/ by
# scripts/bootstrap.sh (npm ci), and the viewer's own script and style, embedded into a
# generated source (cmake/embed_viewer.cmake). Without them the library still builds and
# `--html` exits 2 naming what is missing.
set(polycone_web ${PROJECT_SOURCE_DIR}/web)
set(polycone_viewer_files ${polycone_web}/node_modules/three/build/three.module.min.js
    ${polycone_web}/node_modules/three/LICENSE ${polycone_web}/viewer.js ${polycone_web}/viewer.css)
set(polycone_viewer_missing "")
foreach(f IN LISTS polycone_viewer_files)
  if(NOT EXISTS ${f})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
    list(APPEND polycone_viewer_missing ${rel})
  endif()
endforeach()
set(polycone_three_version "")
if(EXISTS ${polycone_web}/node_modules/three/package.json)
  file(READ ${polycone_web}/node_modules/three/package.json three_package)
  string(JSON polycone_three_version GET "${three_package}" version)
endif()
if(polycone_viewer_missing)
  string(REPLACE ";" ", " polycone_viewer_missing "${polycone_viewer_missing}")
  set(polycone_viewer_missing
      "this polycone was built without the 3-D viewer's files (${polycone_viewer_missing}): run scripts/bootstrap.sh, which vendors three.js with npm ci, and build again")
  message(WARNING "polycone: --html is disabled: ${polycone_viewer_missing}")
endif()
set(polycone_viewer_depends ${polycone_viewer_files})
if(polycone_viewer_missing)
  set(polycone_viewer_depends "")
endif()
set(polycone_viewer_source ${CMAKE_CURRENT_BINARY_DIR}/generated/html_assets.cpp)
list(GET polycone_viewer_files 0 polycone_three_file)
list(GET polycone_viewer_files 1 polycone_three_license)
add_custom_command(OUTPUT ${polycone_viewer_source}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${polycone_viewer_source}" "-DTHREE=${polycone_three_file}"
          "-DLICENSE=${polycone_three_license}" "-DVERSION=${polycone_three_version}"
          "-DSCRIPT=${polycone_web}/viewer.js" "-DSTYLE=${polycone_web}/viewer.css"
          "-DMISSING=${polycone_viewer_missing}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_viewer.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_viewer.cmake ${polycone_viewer_depends}
  COMMENT "Embedding the 3-D viewer (three.js ${polycone_three_version})"
  VERBATIM)
target_sources(polycone_picture PRIVATE ${polycone_viewer_source})
target_link_libraries(polycone_picture PRIVATE nlohmann_json::nlohmann_json)

add_library(polycone)
get_property(polycone_modules GLOBAL PROPERTY POLYCONE_MODULES)
foreach(module IN LISTS polycone_modules)
  target_sources(polycone PRIVATE $<TARGET_OBJECTS:polycone_${module}>)
endforeach()
add_library(polycone::polycone ALIAS polycone)
target_include_directories(polycone PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(polycone PUBLIC cxx_std_20)
target_link_libraries(polycone PUBLIC polycone_gmp::gmpxx Threads::Threads)
set_target_properties(polycone PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Mesh files (io/mesh_*.cpp): OBJ, STL and OFF are read by our own small exact readers (OBJ
# was read by tinyobjloader until its 8-bit face sizes corrupted faces of 256 vertices).
