# polycone convert agrees with cddlib's scdd_gmp (Debian libcdd-tools, test-only).
find_program(POLYCONE_SCDD_GMP scdd_gmp)
find_package(Python3 COMPONENTS Interpreter)
if(POLYCONE_SCDD_GMP AND Python3_FOUND)
  add_test(NAME scdd_gmp_agreement
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_scdd.py
                   $<TARGET_FILE:polycone_cli> ${POLYCONE_SCDD_GMP}
                   ${PROJECT_SOURCE_DIR}/examples/data)
else()
  message(WARNING "scdd_gmp or python3 not found: the scdd agreement test is skipped "
                  "(scripts/bootstrap.sh installs libcdd-tools)")
endif()
