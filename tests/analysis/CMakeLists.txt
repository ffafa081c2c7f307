polycone_add_test(test_analysis test_analysis.cpp)
target_compile_definitions(test_analysis PRIVATE POLYCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
