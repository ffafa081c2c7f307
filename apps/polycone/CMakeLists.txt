# The polycone command-line tool. One file per subcommand (*_command.cpp), registered in
# main.cpp; CLI11 from Debian's libcli11-dev.
find_package(CLI11 CONFIG REQUIRED)

add_executable(polycone_cli
  main.cpp
  process_memory.cpp
  progress_line.cpp
  convert_command.cpp
  analyze_command.cpp
  cwc_command.cpp
  contacts_command.cpp
  modes_command.cpp
  assembly_command.cpp
  synth_command.cpp
  batch_command.cpp
  mpi_share.cpp
  mpi_fixture.cpp
  mpi_convert.cpp
  benchmark.cpp
  cone_io.cpp
  output_file.cpp
  pictures.cpp
  cone_commands.cpp
  decide_command.cpp
  resists_command.cpp
  quality_command.cpp
  plot_command.cpp
)
# Options and printing only: every report is written by the library's io module.
target_link_libraries(polycone_cli PRIVATE polycone::polycone CLI11::CLI11)
target_compile_definitions(polycone_cli PRIVATE POLYCONE_VERSION="${PROJECT_VERSION}")
target_compile_options(polycone_cli PRIVATE ${POLYCONE_WARNINGS})
# The binary is build/polycone, the path the benchmark README points POLYCONE at.
set_target_properties(polycone_cli PROPERTIES
  OUTPUT_NAME polycone
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# MPI (Debian's OpenMPI, libopenmpi-dev): `mpirun -n P polycone synth grasp ...` splits the
# candidate space among the ranks (mpi_share.cpp). Optional: without it there is one rank.
# AUTO leaves it out of the sanitizer builds (OpenMPI's own allocations would be reported).
set(POLYCONE_MPI AUTO CACHE STRING "Build the CLI with MPI (ON, OFF, or AUTO: when found)")
if(POLYCONE_MPI STREQUAL "ON" OR (POLYCONE_MPI STREQUAL "AUTO" AND NOT POLYCONE_SANITIZE
                                   AND NOT POLYCONE_TSAN))
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(polycone_cli PRIVATE MPI::MPI_CXX)
    target_compile_definitions(polycone_cli PRIVATE POLYCONE_HAVE_MPI)
    set(POLYCONE_HAVE_MPI ON PARENT_SCOPE)
    message(STATUS "polycone: MPI found (${MPIEXEC_EXECUTABLE}): synth grasp runs under mpirun")
  elseif(POLYCONE_MPI STREQUAL "ON")
    message(FATAL_ERROR "polycone: POLYCONE_MPI=ON but MPI was not found (libopenmpi-dev)")
  endif()
endif()
