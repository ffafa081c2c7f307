find_package(GTest REQUIRED)
include(GoogleTest)

# polycone_add_test(NAME SOURCE... [LIBS lib...]): one GoogleTest binary, registered with CTest.
# polycone_add_test(name sources... [LIBS libs...] [DEFINES defs...] [PREFIX prefix]):
# PREFIX names the CTest tests "prefix<Suite.Test>" (a suite built twice, other DEFINES).
function(polycone_add_test name)
  cmake_parse_arguments(T "" "PREFIX" "LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE polycone::polycone GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${T_DEFINES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(${name} PRIVATE ${POLYCONE_WARNINGS})
  if("polycone_test_support" IN_LIST T_LIBS)
    # only the cddlib-linked tests get LeakSanitizer suppressions (cddlib leaks)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_PREFIX}" PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/lsan.supp")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_PREFIX}")
  endif()
endfunction()

# cddlib is GPL: it is linked into tests and benchmarks only, never into the library.
find_library(POLYCONE_CDDGMP_LIBRARY cddgmp REQUIRED)
add_library(polycone_test_cddgmp INTERFACE)
target_link_libraries(polycone_test_cddgmp INTERFACE ${POLYCONE_CDDGMP_LIBRARY} polycone_gmp::gmpxx)
target_include_directories(polycone_test_cddgmp INTERFACE /usr/include/cdd)
target_compile_definitions(polycone_test_cddgmp INTERFACE GMPRATIONAL)

add_subdirectory(numeric)
add_subdirectory(linalg)
add_subdirectory(lp)
add_subdirectory(cone)
add_subdirectory(io)
add_subdirectory(cli)
if(NOT POLYCONE_SANITIZE)  # the consumer project is built without the sanitizers
  add_subdirectory(consumer)
endif()
add_subdirectory(scdd)
add_subdirectory(analysis)
add_subdirectory(modes)
add_subdirectory(cli_analyze)
add_subdirectory(cli_geometry)
add_subdirectory(geometry)
add_subdirectory(svg)
add_subdirectory(readme)
