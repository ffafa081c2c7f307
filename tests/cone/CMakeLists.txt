add_library(polycone_test_support STATIC ../support/cdd_oracle.cpp)
target_link_libraries(polycone_test_support PUBLIC polycone::polycone polycone_test_cddgmp)
target_include_directories(polycone_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)

polycone_add_test(test_conversion_families test_conversion_families.cpp)
polycone_add_test(test_conversion_properties test_conversion_properties.cpp)
polycone_add_test(test_conversion_cddlib test_conversion_cddlib.cpp LIBS polycone_test_support)
# the same two suites with each other method (support/method_under_test.hpp)
foreach(method double_description reverse_search)
  polycone_add_test(test_conversion_properties_${method} test_conversion_properties.cpp
                    DEFINES POLYCONE_TEST_METHOD=${method} PREFIX "${method}.")
  polycone_add_test(test_conversion_cddlib_${method} test_conversion_cddlib.cpp
                    LIBS polycone_test_support DEFINES POLYCONE_TEST_METHOD=${method}
                    PREFIX "${method}.")
endforeach()
# and the double description with the rows by norm (automatic's second order)
polycone_add_test(test_conversion_properties_min_norm test_conversion_properties.cpp
                  DEFINES POLYCONE_TEST_METHOD=double_description POLYCONE_TEST_ORDER=min_norm
                  PREFIX "min_norm.")
polycone_add_test(test_conversion_cddlib_min_norm test_conversion_cddlib.cpp
                  LIBS polycone_test_support
                  DEFINES POLYCONE_TEST_METHOD=double_description POLYCONE_TEST_ORDER=min_norm
                  PREFIX "min_norm.")
# the pair search on packed zero sets and the norm order, against cddlib (issue 32)
polycone_add_test(test_conversion_orders test_conversion_orders.cpp LIBS polycone_test_support)
# white-box: automatic's race of two row orders (src/cone/exact_rows.hpp, RivalOrder)
target_include_directories(test_conversion_orders PRIVATE ${PROJECT_SOURCE_DIR}/src)
polycone_add_test(test_cone test_cone.cpp)
polycone_add_test(test_decisions test_decisions.cpp)
polycone_add_test(test_operations test_operations.cpp)
polycone_add_test(test_cone_union test_cone_union.cpp)
polycone_add_test(test_arithmetic_kernels test_arithmetic_kernels.cpp)
# white-box: the library's internal kernels
target_include_directories(test_arithmetic_kernels PRIVATE ${PROJECT_SOURCE_DIR}/src)
polycone_add_test(test_float_verification test_float_verification.cpp)
polycone_add_test(test_conversion_lineality test_conversion_lineality.cpp LIBS polycone_test_support)
polycone_add_test(test_conversion_methods test_conversion_methods.cpp LIBS polycone_test_support)
# the GMP tier's signs proved in doubles, against the machine tiers and closed forms (issue 32)
polycone_add_test(test_conversion_gmp_signs test_conversion_gmp_signs.cpp)
# the double description over threads: closed forms, the same bytes, the loops run (issue 32)
polycone_add_test(test_conversion_threads test_conversion_threads.cpp LIBS polycone_test_support
                  LABELS threads)
# white-box: the size checks' estimate (src/cone/reverse_search.hpp)
polycone_add_test(test_conversion_size_checks test_conversion_size_checks.cpp
                  LIBS polycone_test_support)
target_include_directories(test_conversion_size_checks PRIVATE ${PROJECT_SOURCE_DIR}/src)
# white-box: reverse search in pieces (src/cone/reverse_search.hpp, subtree_search.hpp)
polycone_add_test(test_reverse_search test_reverse_search.cpp)
target_include_directories(test_reverse_search PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The double description is compiled once: nm over every object of the library.
set(library_objects)
get_property(polycone_modules GLOBAL PROPERTY POLYCONE_MODULES)
foreach(module IN LISTS polycone_modules)
  list(APPEND library_objects $<TARGET_OBJECTS:polycone_${module}>)
endforeach()
add_test(NAME dd_compiled_once
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=${library_objects}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compiled_once.cmake)
# The benchmarks' homogenizing script (bench/examples/homogenize.py) on hand-worked cases: a V
# row [t, v] with t > 0 is the point v / t, so the cone over it is spanned by [t, v].
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME bench_homogenize_self_test
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/examples/homogenize.py --self-test)
