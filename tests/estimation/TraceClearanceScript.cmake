# scripts/trace_clearance.py on a trace written here with known answers (the geometry below), and on a trace
# without the position columns (bad input: exit 2).
file(WRITE ${OUT}/room.map "type octile\nheight 4\nwidth 5\nmap\n@@@@@\n@...@\n@...@\n@@@@@\n")
# Robot 0 at (1.5, 1.5): 0.5 from the walls beside it (clearance 0.1 with radius 0.4). Robot 1 at (2.1, 1.9): 0.9
# from the nearest wall, 0.7211 from robot 0 (below delta_min 0.8); at step 1 at (3.0, 2.0), 1.0 from the walls and
# 1.5811 from robot 0. With radius 0.55 robot 0 overlaps a wall at both steps (clearance -0.05), robot 1 never.
file(WRITE ${OUT}/two.csv "step,time,robot,x,y\n0,0,0,1.5,1.5\n0,0,1,2.1,1.9\n1,0.1,0,1.5,1.5\n1,0.1,1,3.0,2.0\n")
file(WRITE ${OUT}/nopos.csv "step,time,robot,theta\n0,0,0,0\n")
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${OUT}/room.map ${OUT}/two.csv RESULT_VARIABLE rc OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "trace_clearance.py two.csv: exit code ${rc}\n${out}${err}")
endif()
foreach(expected "clearance 0.1000 cells (step 0, robot 0); 0 robot-steps overlapping one"
        "0.7211 cells apart (step 0, robots 0 and 1); 1 robot-pair steps below delta_min 0.8")
    string(FIND "${out}" "${expected}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "trace_clearance.py two.csv: output lacks '${expected}'\n${out}")
    endif()
endforeach()
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${OUT}/room.map ${OUT}/two.csv --radius 0.55 OUTPUT_VARIABLE out)
string(FIND "${out}" "clearance -0.0500 cells (step 0, robot 0); 2 robot-steps overlapping one" at)
if(at EQUAL -1)
    message(FATAL_ERROR "trace_clearance.py --radius 0.55: expected every robot-step to overlap a wall\n${out}")
endif()
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${OUT}/room.map ${OUT}/nopos.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "nopos.csv:1: no column 'x'")
    message(FATAL_ERROR "trace_clearance.py nopos.csv: exit code ${rc}, expected 2 naming the column\n${err}")
endif()
