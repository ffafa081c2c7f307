# find_package(polycone) from an installed tree: install this build into a scratch prefix,
# then configure, build and run a tiny consumer project against it.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 300)

# pkg-config from an installed tree (cmake/polyconePkgConfig.cmake): the same consumer built
# with `c++ $(pkg-config --cflags --libs polycone)` alone.
find_program(POLYCONE_PKG_CONFIG pkg-config)
if(POLYCONE_PKG_CONFIG)
  add_test(NAME consumer_pkg_config
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work_pkg_config
      -DCXX=${CMAKE_CXX_COMPILER}
      -DPKG_CONFIG=${POLYCONE_PKG_CONFIG}
      -DVERSION=${PROJECT_VERSION}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_pkg_config.cmake)
  set_tests_properties(consumer_pkg_config PROPERTIES TIMEOUT 300)
endif()
