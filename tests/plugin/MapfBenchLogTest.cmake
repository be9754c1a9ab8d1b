# cmake -P script: a fleet mapf-bench suite (two agent counts) with every built-in joint planner is one log that
# converts with ompl_benchmark_statistics; the database holds the version with its commit, the map and scenario
# hashes, and per run its agent count, sum_of_costs, makespan, expansions and peak memory; the summary table and
# plot are written, and re-made from the log (--from-logs); a suite stopped part-way (--max-runs, as an interrupt)
# writes a log that holds the runs done and says so; logs of other suites are not pooled.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(movingai ${FLEET_SOURCE_DIR}/data/movingai)
execute_process(COMMAND ${FLEET_EXE} mapf-bench --map ${movingai}/maps/empty-8-8.map
    --scen ${movingai}/scen/empty-8-8-even-10.scen --agents 2 4 --runs 2 --time-limit 5 --table ${WORK}/summary.md
    --plot ${WORK}/summary.svg
    --planner PrioritizedPlanning --planner PMCBS --planner PMCBS:w=1.5 --planner CBS --planner ECBS
    --planner LaCAM --output-dir ${WORK}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mapf-bench failed (${rc}): ${out}${err}")
endif()
set(log ${WORK}/empty-8-8-even-10.log)
file(STRINGS ${log} first LIMIT_COUNT 1)
if(NOT first MATCHES "^fleet version [0-9]+\\.[0-9]+\\.[0-9]+\\+[0-9A-Za-z.-]+$")
    message(FATAL_ERROR "line 1 is not a version line: ${first}")
endif()
execute_process(COMMAND ${CONVERTER} ${log} -d ${WORK}/bench.db RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR err MATCHES "Error|Traceback")
    message(FATAL_ERROR "ompl_benchmark_statistics failed (${rc}): ${out}${err}")
endif()
set(check "
import sqlite3, sys
c = sqlite3.connect(sys.argv[1])
exps = c.execute('select version, agent_counts, map_hash, scen_hash, runcount from experiments').fetchall()
assert len(exps) == 1, exps
version, counts, map_hash, scen_hash, runcount = exps[0]
assert version.startswith('fleet ') and '+' in version, version
assert counts == '2,4' and runcount == 4, (counts, runcount)
assert map_hash.startswith('fnv1a64:') and scen_hash.startswith('fnv1a64:'), (map_hash, scen_hash)
rows = c.execute('select p.name, r.sum_of_costs, r.makespan, r.valid_plan, r.low_level_expanded from runs r join plannerConfigs p on r.plannerid = p.id').fetchall()
assert len(rows) == 24, rows
per = c.execute('select agents, count(*), min(soc_lower_bound), min(peak_rss) from runs group by agents').fetchall()
assert [(a, n) for a, n, _, _ in per] == [(2, 12), (4, 12)], per
assert all(lb > 0 and rss > 0 for _, _, lb, rss in per), per
names = sorted(set(r[0] for r in rows))
assert names == ['geometric_CBS', 'geometric_ECBS', 'geometric_LaCAM', 'geometric_PMCBS', 'geometric_PMCBS_w1p5', 'geometric_PrioritizedPlanning'], names
for name, soc, makespan, valid, low in rows:
    assert valid == 1 and soc is not None and soc > 0 and makespan > 0 and low is not None, (name, soc, makespan, valid, low)
print('ok', rows)
")
execute_process(COMMAND ${PYTHON} -c "${check}" ${WORK}/bench.db RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "database check failed: ${out}${err}")
endif()
message(STATUS "${out}")
file(READ ${WORK}/summary.md table)
foreach(row "| CBS | 2 | 2 | 1.00 (2/2) |" "| LaCAM | 4 | 2 |" "| PMCBS_w1p5 | 4 | 2 |")
    string(FIND "${table}" "${row}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "summary table lacks '${row}':\n${table}")
    endif()
endforeach()
file(READ ${WORK}/summary.svg svg LIMIT 200)
if(NOT svg MATCHES "<svg")
    message(FATAL_ERROR "--plot summary.svg is not SVG")
endif()

# --from-logs re-makes the summary from the log: the same rows as the table the suite wrote.
function(table_rows file out)
    file(STRINGS ${file} lines REGEX "^\\| [A-Za-z]")
    set(${out} "${lines}" PARENT_SCOPE)
endfunction()
execute_process(COMMAND ${FLEET_EXE} mapf-bench --from-logs ${log} --table ${WORK}/from-logs.md
    --plot ${WORK}/from-logs.png RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mapf-bench --from-logs failed (${rc}): ${out}${err}")
endif()
table_rows(${WORK}/summary.md live)
table_rows(${WORK}/from-logs.md again)
if(NOT live STREQUAL again OR NOT out MATCHES "24 runs from 1 log, time limit 5 s")
    message(FATAL_ERROR "--from-logs table differs from the suite's:\n${live}\n---\n${again}\n${out}")
endif()
file(READ ${WORK}/from-logs.png png LIMIT 4 HEX)
if(NOT png STREQUAL "89504e47")
    message(FATAL_ERROR "--from-logs --plot from-logs.png is not PNG")
endif()

# A suite stopped part-way (--max-runs takes the path an interrupt takes): the log holds the runs done, says so,
# and converts; its runcount is the most runs any planner holds. Order of runs: agent count, then planner, then run.
set(stopped ${WORK}/stopped)
execute_process(COMMAND ${FLEET_EXE} mapf-bench --map ${movingai}/maps/empty-8-8.map
    --scen ${movingai}/scen/empty-8-8-even-10.scen --agents 2 4 --runs 2 --time-limit 5 --planner CBS
    --planner PrioritizedPlanning --max-runs 5 --output-dir ${stopped} --quiet
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "stopped \\(--max-runs 5\\) after 5 of 8 runs")
    message(FATAL_ERROR "stopped mapf-bench (${rc}): ${out}${err}")
endif()
file(READ ${stopped}/empty-8-8-even-10.log text)
if(NOT text MATCHES "complete BOOLEAN = 0\n" OR NOT text MATCHES "\n3 runs per planner\n"
        OR NOT text MATCHES "STOPPED \\(--max-runs 5\\): 5 of 8 runs recorded")
    message(FATAL_ERROR "the stopped suite's log does not say what it holds:\n${text}")
endif()
execute_process(COMMAND ${CONVERTER} ${stopped}/empty-8-8-even-10.log -d ${stopped}/bench.db RESULT_VARIABLE rc
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR err MATCHES "Error|Traceback")
    message(FATAL_ERROR "ompl_benchmark_statistics failed on the stopped log (${rc}): ${out}${err}")
endif()
set(check "
import sqlite3, sys
c = sqlite3.connect(sys.argv[1])
assert c.execute('select runcount from experiments').fetchall() == [(3,)]
per = c.execute('select p.name, r.agents, count(*) from runs r join plannerConfigs p on r.plannerid = p.id group by p.name, r.agents order by p.name, r.agents').fetchall()
assert per == [('geometric_CBS', 2, 2), ('geometric_CBS', 4, 1), ('geometric_PrioritizedPlanning', 2, 2)], per
")
execute_process(COMMAND ${PYTHON} -c "${check}" ${stopped}/bench.db RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "stopped database check failed: ${out}${err}")
endif()

# Parts of one suite (other agent counts) pool; a log of another suite is refused with exit code 2, and so are
# run options given with --from-logs.
execute_process(COMMAND ${FLEET_EXE} mapf-bench --from-logs ${log} ${stopped}/empty-8-8-even-10.log
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "29 runs from 2 logs" OR NOT err MATCHES "stopped before its end")
    message(FATAL_ERROR "pooling two logs of one suite (${rc}): ${out}${err}")
endif()
set(other ${WORK}/other)
execute_process(COMMAND ${FLEET_EXE} mapf-bench --map ${movingai}/maps/empty-16-16.map
    --scen ${movingai}/scen/empty-16-16-even-10.scen --agents 2 --time-limit 5 --output-dir ${other} --quiet
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mapf-bench on empty-16-16 failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND ${FLEET_EXE} mapf-bench --from-logs ${log} ${other}/empty-16-16-even-10.log
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "empty-16-16-even-10.log:2: .*not pooled")
    message(FATAL_ERROR "a log of another suite was not refused (${rc}): ${out}${err}")
endif()
execute_process(COMMAND ${FLEET_EXE} mapf-bench --from-logs ${log} --agents 2 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--agents")
    message(FATAL_ERROR "--from-logs with --agents was not refused (${rc}): ${err}")
endif()
# Without --from-logs, --map, --scen and --agents are required.
execute_process(COMMAND ${FLEET_EXE} mapf-bench --scen ${movingai}/scen/empty-8-8-even-10.scen --agents 2
    RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--map: is required")
    message(FATAL_ERROR "mapf-bench without --map (${rc}): ${err}")
endif()
