# Commands under mpirun (apps/polycone/mpi_*.cpp): 2 ranks, oversubscribed on any machine,
# give one process's bytes (mpi_compare.cmake): `batch` (lines shared among the ranks),
# `synth fixture` (edge triples shared), `convert --method rs` (the reverse-search tree
# shared), their errors included. Label mpi; only where the CLI was built with MPI.
# test_fixture_shares: the fixture search's shares merged in one process, always.
# The shares' merge in one process (no MPI needed).
polycone_add_test(test_fixture_shares test_fixture_shares.cpp)

if(NOT POLYCONE_HAVE_MPI OR NOT MPIEXEC_EXECUTABLE)
  return()
endif()

set(examples ${PROJECT_SOURCE_DIR}/examples)
function(one_line path out)
  file(READ ${path} text)
  string(REPLACE "\n" " " text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# A batch of every question kind, blank lines and bad lines, over two chunks of the
# command's 1024 lines (the second one short), so that the ranks' shares cross a chunk.
one_line(${examples}/scenes/fig5.json fig5)
one_line(${examples}/synthesis/hexagon.json hexagon)
one_line(${examples}/assembly/peg_in_hole.json peg)
one_line(${examples}/synthesis/fixture_l_plate.json plate)
set(real
    "${fig5}\n"
    "\n"
    "{\"question\":\"grasp\",\"fingers\":4,\"best\":3,\"scene\":${hexagon}}\n"
    "{\"question\":\"assembly\",\"assembly\":${peg}}\n"
    "not json\n"
    "{\"question\":\"quality\",\"scene\":${fig5}}\n"
    "{\"question\":\"fixture\",\"lattice\":1,\"locator_radius\":\"1/4\",\"scene\":${plate}}\n"
    "{\"question\":\"form_closure\",\"scene\":${fig5}}\n")
string(REPLACE ";" "" real "${real}")
set(batch "${real}")
foreach(i RANGE 1 530)
  string(APPEND batch "not json ${i}\n{\"question\":\"nonsense\"}\n")
endforeach()
string(APPEND batch "   \n${real}${real}")
set(batch_file ${CMAKE_CURRENT_BINARY_DIR}/questions.jsonl)
file(WRITE ${batch_file} "${batch}")

# mpi_test(NAME [RANKS n] [STDIN file] [CODE c] [WANT text] ARGS arg...)
function(mpi_test name)
  cmake_parse_arguments(T "" "RANKS;STDIN;CODE;WANT" "ARGS" ${ARGN})
  set(defs -DCLI=$<TARGET_FILE:polycone_cli> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name})
  foreach(key RANKS STDIN CODE WANT)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  string(REPLACE ";" "|" args "${T_ARGS}")  # mpi_compare.cmake splits at |
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} "-DARGS=${args}"
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.cmake)
  set_tests_properties(${name} PROPERTIES LABELS mpi)
endfunction()

# batch: the file, the standard input (it reaches rank 0 only), -o, 3 ranks; exit 2 (bad
# lines); the fixture line's report shows the lines were answered.
mpi_test(mpi_batch_two_ranks CODE 2 WANT "\"clamp_segment\"" ARGS batch ${batch_file} --threads 1)
mpi_test(mpi_batch_stdin CODE 2 STDIN ${batch_file} WANT "\"line\":1078,"
         ARGS batch - --threads 1)
mpi_test(mpi_batch_three_ranks RANKS 3 CODE 2 WANT "\"closed\":"
         ARGS batch ${batch_file} --threads 1 -o %OUT%)
mpi_test(mpi_batch_no_file CODE 2 ARGS batch ${CMAKE_CURRENT_BINARY_DIR}/no_such.jsonl)

# synth fixture: the JSON and text reports and the picture; the standard input; a limit
# and bad input (one message, one process's exit code). The shares' merge and its limits:
# test_fixture_shares.
set(plate_file ${examples}/synthesis/fixture_l_plate.json)
mpi_test(mpi_fixture_json WANT "\"clamp_segment\"" ARGS synth fixture ${plate_file} --lattice 1
         --locator-radius 1/4 --json)
mpi_test(mpi_fixture_text_svg WANT "<svg" ARGS synth fixture ${plate_file} --lattice 1
         --svg %OUT%)
mpi_test(mpi_fixture_stdin STDIN ${plate_file} WANT "\"fixtures\"" ARGS synth fixture - --lattice 1
         --json)
mpi_test(mpi_fixture_max_fixtures CODE 3 ARGS synth fixture ${plate_file} --lattice 1
         --max-fixtures 3)
mpi_test(mpi_fixture_bad_file CODE 2 ARGS synth fixture
         ${PROJECT_SOURCE_DIR}/tests/cli/fixture_bad/typo.json --lattice 1)

# convert --method rs: the tree shared (1440 bases of the 6-cube's cone, V -> H: its 12
# facets; 619 of the cyclic polytope C(16, 4), H -> V: its 16 vertices), from a file and
# the standard input, 3 ranks, and a limit (one message, exit 3).
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
mpi_test(mpi_convert_rs_cube WANT " 12 8 integer" ARGS convert ${data}/cube_d06.ext --method rs)
mpi_test(mpi_convert_rs_cyclic_stdin STDIN ${data}/cyclic_d4_n016.ine WANT " 16 6 integer"
         ARGS convert - --method rs)
mpi_test(mpi_convert_rs_three_ranks RANKS 3 WANT " 12 8 integer"
         ARGS convert ${data}/cube_d06.ext --method rs -o %OUT%)
mpi_test(mpi_convert_rs_max_rays CODE 3 ARGS convert ${data}/cyclic_d4_n016.ine --method rs
         --max-rays 10)
# Up to 4 ranks the walks give work away (stealing), past 4 the budgets (5 ranks); a tree of
# one basis (the cone {x1 = x2 = 0, x0 >= 0}: its one ray); a limit hit mid-walk while
# the other walks run (the 6-cube's 12 facets, a limit of 5: one message, exit 3).
mpi_test(mpi_convert_rs_four_ranks RANKS 4 WANT " 12 8 integer"
         ARGS convert ${data}/cube_d06.ext --method rs)
mpi_test(mpi_convert_rs_five_ranks RANKS 5 WANT " 16 6 integer"
         ARGS convert ${data}/cyclic_d4_n016.ine --method rs)
mpi_test(mpi_convert_rs_one_basis WANT " 1 3 integer" ARGS convert ${data}/one_ray.ine --method rs)
mpi_test(mpi_convert_rs_limit_mid_walk CODE 3 ARGS convert ${data}/cube_d06.ext --method rs
         --max-rays 5)
