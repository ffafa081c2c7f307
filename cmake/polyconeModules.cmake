# polycone_module(NAME [USES MODULE...] SOURCES FILE...): one module of the library as an
# object library polycone_NAME, compiled with the library's flags. Its sources live in
# src/NAME/ and its public headers in include/polycone/NAME/. Before it compiles,
# cmake/check_module_includes.cmake reads every file of the module and fails the build when
# one includes a header of a module not listed in USES: the dependency arrows of
# docs/ARCHITECTURE.md cannot be broken by accident. The objects of every module make up
# the one library, polycone (src/CMakeLists.txt).
function(polycone_module name)
  cmake_parse_arguments(PARSE_ARGV 1 M "" "" "USES;SOURCES")
  if(M_UNPARSED_ARGUMENTS OR NOT M_SOURCES)
    message(FATAL_ERROR "polycone_module(${name}): expected USES MODULE... SOURCES FILE...")
  endif()
  set(target polycone_${name})
  add_library(${target} OBJECT ${M_SOURCES})
  target_include_directories(${target}
    PUBLIC ${PROJECT_SOURCE_DIR}/include
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${POLYCONE_WARNINGS})
  target_link_libraries(${target} PUBLIC polycone_gmp::gmpxx Threads::Threads)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)

  file(GLOB_RECURSE files CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp ${PROJECT_SOURCE_DIR}/src/${name}/*.hpp
    ${PROJECT_SOURCE_DIR}/include/polycone/${name}/*.hpp)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}_includes.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} "-DMODULE=${name}" "-DALLOWED=${M_USES}" "-DFILES=${files}"
            "-DSTAMP=${stamp}" -P ${PROJECT_SOURCE_DIR}/cmake/check_module_includes.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/check_module_includes.cmake
    COMMENT "Checking the includes of module ${name}"
    VERBATIM)
  add_custom_target(${target}_includes DEPENDS ${stamp})
  add_dependencies(${target} ${target}_includes)
  set_property(GLOBAL APPEND PROPERTY POLYCONE_MODULES ${name})
endfunction()
