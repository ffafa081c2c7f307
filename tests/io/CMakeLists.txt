polycone_add_test(test_cdd_format test_cdd_format.cpp)
polycone_add_test(test_scene_json test_scene_json.cpp)
target_compile_definitions(test_scene_json PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# white-box: the library's JSON reader, against nlohmann's as an oracle
find_package(nlohmann_json 3 CONFIG REQUIRED)
polycone_add_test(test_json_value test_json_value.cpp LIBS nlohmann_json::nlohmann_json)
target_include_directories(test_json_value PRIVATE ${PROJECT_SOURCE_DIR}/src)
# white-box: the one JSON writer (escapes, exact numbers, layouts), against nlohmann's reader
polycone_add_test(test_json_writer test_json_writer.cpp LIBS nlohmann_json::nlohmann_json)
target_include_directories(test_json_writer PRIVATE ${PROJECT_SOURCE_DIR}/src)
# batch's questions answer as the commands' reports do, on the examples
polycone_add_test(test_questions test_questions.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_questions PRIVATE
  POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# the cddlib, cdd+ and lrs options; LPs against cddlib's vertex enumeration
polycone_add_test(test_cdd_options test_cdd_options.cpp LIBS polycone_test_support)
# The mesh readers (OBJ, STL, OFF), on the examples' meshes and hostile files.
polycone_add_test(test_mesh_file test_mesh_file.cpp)
target_compile_definitions(test_mesh_file PRIVATE POLYCONE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
