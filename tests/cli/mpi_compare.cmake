# Runs `polycone synth grasp` once as one process and once under mpirun with 2 ranks, and
# fails unless the reports are byte-identical (CLI, MPIEXEC, SCENE, FINGERS, MODE: --all or
# "--best N", OUT: a scratch prefix).
separate_arguments(mode UNIX_COMMAND "${MODE}")
execute_process(COMMAND ${CLI} synth grasp ${SCENE} -k ${FINGERS} ${mode} --json --threads 1
                OUTPUT_FILE ${OUT}.serial RESULT_VARIABLE serial_code)
if(NOT serial_code EQUAL 0)
  message(FATAL_ERROR "the serial run failed: ${serial_code}")
endif()
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 2 ${CLI} synth grasp ${SCENE} -k ${FINGERS}
                        ${mode} --json --threads 1
                OUTPUT_FILE ${OUT}.mpi RESULT_VARIABLE mpi_code ERROR_VARIABLE mpi_err)
if(NOT mpi_code EQUAL 0)
  message(FATAL_ERROR "mpirun -n 2 failed: ${mpi_code}: ${mpi_err}")
endif()
file(READ ${OUT}.serial serial)
file(READ ${OUT}.mpi mpi)
# --all and --best N alike: the whole report, every count included (each first index is
# walked on its own, whichever rank takes it).
if(NOT serial STREQUAL mpi)
  message(FATAL_ERROR "2 MPI ranks and 1 process wrote different reports:\n${mpi}\n---\n${serial}")
endif()
string(JSON closed GET "${serial}" subsets closed)
message(STATUS "the same report from 2 ranks and 1 process (${closed} closed subsets)")
