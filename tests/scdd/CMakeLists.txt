# polycone convert agrees with cddlib's scdd_gmp (Debian libcdd-tools, test-only).
find_program(POLYCONE_SCDD_GMP scdd_gmp)
find_package(Python3 COMPONENTS Interpreter)
if(POLYCONE_SCDD_GMP AND Python3_FOUND)
  add_test(NAME scdd_gmp_agreement
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_scdd.py
                   $<TARGET_FILE:polycone_cli> ${POLYCONE_SCDD_GMP}
                   ${PROJECT_SOURCE_DIR}/examples/data)
  # cones with a lineality space of dimension close to the ambient one (issue 10): the
  # answers, not the times, against scdd_gmp (which takes seconds on the half-space in
  # R^1999)
  add_test(NAME scdd_gmp_high_lineality
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_scdd.py
                   --high-lineality $<TARGET_FILE:polycone_cli> ${POLYCONE_SCDD_GMP})
  # convert --float prints only answers verified exactly
  add_test(NAME float_verified_cli
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_float.py
                   $<TARGET_FILE:polycone_cli> ${POLYCONE_SCDD_GMP}
                   ${PROJECT_SOURCE_DIR}/examples/data)
  # the options polycone honours (issue 26): maximize/minimize as exact LPs, lrs's
  # nonnegative, against scdd_gmp
  add_test(NAME scdd_gmp_lp_and_nonnegative
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_scdd_lp.py
                   $<TARGET_FILE:polycone_cli> ${POLYCONE_SCDD_GMP})
else()
  message(WARNING "scdd_gmp or python3 not found: the scdd agreement test is skipped "
                  "(scripts/bootstrap.sh installs libcdd-tools)")
endif()
