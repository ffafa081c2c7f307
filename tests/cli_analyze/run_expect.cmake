# Runs one command and checks its exit code and that stderr matches a regex.
#   cmake -DCMD="a;b;c" -DEXPECT_CODE=2 -DEXPECT_REGEX=... -DWORKDIR=... -P run_expect.cmake
execute_process(COMMAND ${CMD} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err)
if(NOT rc STREQUAL EXPECT_CODE)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_CODE}; stderr: ${err}")
endif()
if(NOT err MATCHES "^polycone: ${EXPECT_REGEX}$")
  message(FATAL_ERROR "stderr '${err}' does not match 'polycone: ${EXPECT_REGEX}'")
endif()
if(NOT EXPECT_CODE STREQUAL "0" AND NOT out STREQUAL "")
  message(FATAL_ERROR "an error must leave stdout empty, got: ${out}")
endif()
