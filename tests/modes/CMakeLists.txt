polycone_add_test(test_modes test_modes.cpp)
target_compile_definitions(test_modes PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
