cmake_minimum_required(VERSION 3.21)
project(polycone VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A build of its own defaults to Release; inside another project (add_subdirectory,
# FetchContent, colcon) the parent's build type stands.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests, benchmarks and examples (which need cddlib, GoogleTest, Google Benchmark) are built
# by default only when polycone is the top-level project; a parent project gets the
# library and the CLI unless it asks for more.
option(POLYCONE_BUILD_TESTS "Build the tests (need cddlib and GoogleTest)" ${PROJECT_IS_TOP_LEVEL})
option(POLYCONE_BUILD_BENCH "Build the benchmarks (need cddlib)" ${PROJECT_IS_TOP_LEVEL})
option(POLYCONE_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(POLYCONE_WERROR "Treat warnings as errors" OFF)
option(POLYCONE_SANITIZE "Build with ASan and UBSan (every report is fatal)" OFF)
option(POLYCONE_TSAN "Build with ThreadSanitizer" OFF)
option(POLYCONE_FUZZ "Build the libFuzzer targets (fuzz/; needs Clang)" OFF)
# The x86 fast paths (the POPCNT copies of the double description's bit counts, chosen at
# run time) off: the portable code that every other CPU runs, built and tested on x86.
option(POLYCONE_PORTABLE "Build without the x86-only fast paths" OFF)

# The Python module (python/): on by default where pybind11 and Python's headers are found
# (Debian: pybind11-dev, python3-dev), and not in a sanitizer build (the interpreter is not
# instrumented). Debian's /usr/bin/python3 is preferred to an interpreter earlier on PATH
# (pyenv, conda), whose headers and packages may not match; -DPython3_EXECUTABLE=... picks
# another. Found here, before any folder looks for Python, so that every test runs it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter (module and tests)")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
if(PROJECT_IS_TOP_LEVEL AND Python3_Development.Module_FOUND AND pybind11_FOUND AND NOT POLYCONE_SANITIZE
   AND NOT POLYCONE_TSAN AND NOT POLYCONE_FUZZ)
  set(python_default ON)
else()
  set(python_default OFF)
  if(NOT DEFINED POLYCONE_BUILD_PYTHON AND (POLYCONE_SANITIZE OR POLYCONE_TSAN OR POLYCONE_FUZZ))
    message(STATUS "polycone: no Python module in a sanitizer build")
  elseif(NOT DEFINED POLYCONE_BUILD_PYTHON AND PROJECT_IS_TOP_LEVEL)
    message(STATUS "polycone: no Python module: it needs pybind11-dev and python3-dev "
                   "(scripts/bootstrap.sh installs them)")
  endif()
endif()
option(POLYCONE_BUILD_PYTHON "Build the Python module (needs pybind11 and Python's headers)" ${python_default})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(polyconeGMP)
# Before the targets: src/ uses CMAKE_INSTALL_INCLUDEDIR in its install interface.
include(GNUInstallDirs)

set(POLYCONE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports -Wrestrict on ordinary std::string concatenation inlined from libstdc++
# (GCC bug 105329, fixed in GCC 13): a false positive that -Werror would turn into a failure.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND POLYCONE_WARNINGS -Wno-restrict)
endif()
if(POLYCONE_WERROR)
  list(APPEND POLYCONE_WARNINGS -Werror)
endif()
if(POLYCONE_SANITIZE AND POLYCONE_TSAN)
  message(FATAL_ERROR "POLYCONE_SANITIZE (ASan) and POLYCONE_TSAN cannot be combined")
endif()
if(POLYCONE_SANITIZE OR POLYCONE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(POLYCONE_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(POLYCONE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLYCONE_FUZZ needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(POLYCONE_PORTABLE)
  add_compile_definitions(POLYCONE_PORTABLE)
endif()

if(POLYCONE_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(src)
add_subdirectory(apps/polycone)

if(POLYCONE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(POLYCONE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(POLYCONE_BUILD_TESTS OR POLYCONE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(POLYCONE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(POLYCONE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- install / export: find_package(polycone) gives polycone::polycone ----
include(CMakePackageConfigHelpers)
install(DIRECTORY include/polycone DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS polycone EXPORT polyconeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS polycone_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT polyconeTargets NAMESPACE polycone::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/polycone)
configure_package_config_file(cmake/polyconeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/polyconeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/polycone)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/polyconeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/polyconeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/polyconeConfigVersion.cmake
              cmake/polyconeGMP.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/polycone)
# ---- install: polycone.pc for pkg-config, beside the CMake package ----
include(polyconePkgConfig)
