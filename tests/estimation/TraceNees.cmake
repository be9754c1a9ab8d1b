# Filter consistency in real episodes: `fleet run --trace` on the default scenario (gated EKF, greedy) for
# development seeds FIRST..LAST, then scripts/trace_nees.py, which reads only the trace files: the averaged NEES
# must lie inside the 95 % band on at least 90 % of the steps after the first 20.
file(MAKE_DIRECTORY ${OUT})
set(traces)
foreach(seed RANGE ${FIRST} ${LAST})
    set(trace ${OUT}/seed${seed}.csv)
    execute_process(COMMAND ${FLEET_EXE} run --seed ${seed} --estimation gated --trace ${trace}
        RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "fleet run --seed ${seed}: exit code ${rc}\n${err}")
    endif()
    list(APPEND traces ${trace})
endforeach()
execute_process(COMMAND ${PYTHON} ${SCRIPT} --skip 20 --min-fraction 0.9 ${traces} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "trace_nees.py: exit code ${rc}")
endif()
