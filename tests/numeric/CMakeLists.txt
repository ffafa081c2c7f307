polycone_add_test(test_integer test_integer.cpp)
# The exact arithmetic of the fixture poses: a tower of quadratic fields (an internal header).
polycone_add_test(test_quadratic_tower test_quadratic_tower.cpp)
target_include_directories(test_quadratic_tower PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The GMP block cache (its own main(): installed before any number, as the CLI does).
polycone_add_test(test_gmp_memory test_gmp_memory.cpp)
