# cmake -P script: a fleet mapf-bench suite (two agent counts) with every built-in joint planner is one log that
# converts with ompl_benchmark_statistics; the database holds the version with its commit, the map and scenario
# hashes, and per run its agent count, sum_of_costs, makespan, expansions and peak memory; the summary table and
# plot are written.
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
