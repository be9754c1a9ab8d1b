# Writes a two-episode benchmark log with FLEET_EXE, edits it (EDIT=nan: the fifth value of each policy's first
# run, its distance, becomes nan; EDIT=count: every "2 runs" count becomes 99999999999999999999), and checks that
# `fleet bench --from-logs` refuses the edited log with exit code 2 and one line containing EXPECT_TEXT.
execute_process(COMMAND ${FLEET_EXE} bench --episodes 2 --policies greedy --log ${LOG} --quiet
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fleet bench --log: exit code ${rc}\n${err}")
endif()
file(READ ${LOG} text)
if(EDIT STREQUAL "nan")
    string(REGEX REPLACE "runs\n([^;]*; [^;]*; [^;]*; [^;]*; )[^;]*;" "runs\n\\1nan;" edited "${text}")
else()
    string(REPLACE "\n2 runs\n" "\n99999999999999999999 runs\n" edited "${text}")
endif()
if(edited STREQUAL text)
    message(FATAL_ERROR "${LOG}: nothing to edit for EDIT=${EDIT}")
endif()
file(WRITE ${LOG}.edited "${edited}")
execute_process(COMMAND ${CMAKE_COMMAND} -DFLEET_EXE=${FLEET_EXE} "-DARGS=bench|--from-logs|${LOG}.edited|--table|-"
    -DEXPECT_RC=2 "-DEXPECT_TEXT=${EXPECT_TEXT}" -P ${CMAKE_CURRENT_LIST_DIR}/CliCase.cmake RESULT_VARIABLE check)
if(NOT check EQUAL 0)
    message(FATAL_ERROR "the edited log was not refused as expected")
endif()
