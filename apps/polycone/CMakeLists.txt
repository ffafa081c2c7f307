# The polycone command-line tool. One file per subcommand (*_command.cpp), registered in
# main.cpp; CLI11 from Debian's libcli11-dev.
find_package(CLI11 CONFIG REQUIRED)

add_executable(polycone_cli
  main.cpp
  convert_command.cpp
  analyze_command.cpp
  benchmark.cpp
)
target_link_libraries(polycone_cli PRIVATE polycone::polycone CLI11::CLI11)
target_compile_definitions(polycone_cli PRIVATE POLYCONE_VERSION="${PROJECT_VERSION}")
target_compile_options(polycone_cli PRIVATE ${POLYCONE_WARNINGS})
# The binary is build/polycone, the path the benchmark README points POLYCONE at.
set_target_properties(polycone_cli PROPERTIES
  OUTPUT_NAME polycone
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
