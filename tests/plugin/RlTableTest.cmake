# cmake -P script: `fleet train-rl` with its defaults writes the shipped table data/rl/q_table_default.txt byte
# for byte (training is deterministic, and the table is retrained whenever the simulator changes what it sees).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${FLEET_EXE} train-rl --output ${WORK}/q_table.txt
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "train-rl failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/q_table.txt
    ${FLEET_SOURCE_DIR}/data/rl/q_table_default.txt RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
    message(FATAL_ERROR "fleet train-rl with the defaults no longer writes data/rl/q_table_default.txt "
        "(see ${WORK}/q_table.txt); retrain: fleet train-rl --output data/rl/q_table_default.txt")
endif()
message(STATUS "train-rl with the defaults reproduces data/rl/q_table_default.txt byte for byte")
