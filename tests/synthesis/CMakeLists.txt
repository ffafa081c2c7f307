# Grasp synthesis (issue 15): --all against a brute force by conversion, classical results,
# threads and shares against one walk.
polycone_add_test(test_grasp_synthesis test_grasp_synthesis.cpp)
target_compile_definitions(test_grasp_synthesis PRIVATE
  POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# Planar modular fixtures (issue 15, item 3; issue 26, items 1, 2, 7): against a brute force,
# the conversion, motions and scales; the report's contacts as a scene.
find_package(nlohmann_json 3 CONFIG REQUIRED)
polycone_add_test(test_fixture_synthesis test_fixture_synthesis.cpp
  LIBS nlohmann_json::nlohmann_json)
# The float filter of grasp synthesis (issue 29): against the exact tests.
polycone_add_test(test_grasp_filter test_grasp_filter.cpp)
# The objects of examples/synthesis/objects (issue 29, item 9) against classical results, and
# the committed files are what scripts/make-grasp-objects.py writes.
polycone_add_test(test_grasp_objects test_grasp_objects.cpp)
target_compile_definitions(test_grasp_objects PRIVATE
  POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME grasp_objects_regenerate
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_grasp_objects.py
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/grasp_objects)
endif()
# Independent contact regions (issue 29, item 6): corners and random choices close, a region
# grown by one step fails, Nguyen's intervals.
polycone_add_test(test_grasp_regions test_grasp_regions.cpp)
# The Coulomb model of grasp synthesis (issue 29, item 2): Nguyen's pairs on a box by hand,
# conversions of finer pyramids, a brute force by the analysis's Coulomb test.
polycone_add_test(test_grasp_coulomb test_grasp_coulomb.cpp)
