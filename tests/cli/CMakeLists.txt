# End-to-end checks of the `fleet` command line: exit codes and the messages that name the option and list the
# choices. Each case runs the built executable once (CliCase.cmake).
if(NOT TARGET fleet)
    return()
endif()

# fleet_cli_case(NAME RC TEXT ARG...): `fleet ARG...` exits with RC and prints TEXT (stdout or stderr).
function(fleet_cli_case name rc text)
    string(REPLACE ";" "|" args "${ARGN}")
    add_test(NAME cli_${name}
        COMMAND ${CMAKE_COMMAND} -DFLEET_EXE=$<TARGET_FILE:fleet> "-DARGS=${args}" -DEXPECT_RC=${rc}
            "-DEXPECT_TEXT=${text}" -P ${CMAKE_CURRENT_SOURCE_DIR}/CliCase.cmake
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli_${name} PROPERTIES TIMEOUT 120)
endfunction()

set(joint "joint planners: CBS, ECBS, LNS, LaCAM, PMCBS, PrioritizedPlanning")
fleet_cli_case(run_unknown_planner 2 "--planner: unknown planner 'Nonexistent' (${joint})"
    run --planner Nonexistent)
fleet_cli_case(run_single_agent_planner 2 "--planner: GridAStar is a single-agent planner"
    run --planner GridAStar)
fleet_cli_case(bench_unknown_allocator 2
    "--allocator: unknown allocator 'nope' (known: cbba, exact, nearest, ratio, scoba)"
    bench --allocator nope --episodes 1 --quiet)
fleet_cli_case(bench_unknown_planner 2 "--planner: unknown planner 'Nonexistent' (${joint})"
    bench --planner Nonexistent --episodes 1 --quiet)
fleet_cli_case(run_planner_with_greedy 2 "--planner: policy 'greedy' does not use a joint planner"
    run --policy greedy --planner ECBS)
fleet_cli_case(run_allocator_with_rl 2 "--allocator: policy 'rl' does not use an allocator"
    run --policy rl --allocator cbba)
fleet_cli_case(run_bad_planner_parameter 2 "--planner: ECBS has no parameter 'weight'"
    run --allocator cbba --planner ECBS:weight=1.5)
fleet_cli_case(run_bad_allocator_value 2 "--allocator: cbba: parameter 'max_iterations' needs an integer, got '1.5'"
    run --allocator cbba:max_iterations=1.5)
fleet_cli_case(run_bad_spec 2 "--planner: no parameters after ':' in 'ECBS:'" run --planner ECBS:)
fleet_cli_case(run_plugin_missing 2 "--plugin: 'no-such-plugin.so': no such file" run --plugin no-such-plugin.so)
fleet_cli_case(bench_plugin_missing 2 "--plugin: 'no-such-plugin.so': no such file"
    bench --plugin no-such-plugin.so --episodes 1)
fleet_cli_case(allocate_unknown_solver 2 "--solver: unknown allocator 'nope' (known: cbba, exact, nearest, ratio, scoba)"
    allocate data/allocation/example.yaml --solver nope)
fleet_cli_case(allocate_removed_param 2 "--param: no longer exists; write solver parameters as --solver"
    allocate data/allocation/example.yaml --param epsilon=1)
fleet_cli_case(allocate_bench_removed_option 2 "--scoba-time-budget: no longer exists"
    allocate-bench --scoba-time-budget 1)
fleet_cli_case(mapf_removed_param 2 "--param: no longer exists; write planner parameters as --planner"
    mapf --map m --scen s --agents 1 --param w=1.2)
fleet_cli_case(mapf_bad_planner_value 2 "--planner: ECBS: parameter 'w' needs a finite number, got 'abc'"
    mapf --map data/movingai/maps/empty-16-16.map --scen data/movingai/scen/empty-16-16-random-1.scen --agents 2
    --planner ECBS:w=abc)
fleet_cli_case(mapf_bench_single_agent_planner 2 "--planner: GridAStar is a single-agent planner"
    mapf-bench --map data/movingai/maps/empty-16-16.map --scen data/movingai/scen/empty-16-16-random-1.scen
    --agents 2 --planner GridAStar)
fleet_cli_case(run_composed_policy 0 "\"policy\": \"cbba+ECBS:w=1.5\""
    run --allocator cbba --planner ECBS:w=1.5 --json -)
fleet_cli_case(allocate_with_parameters 0 "\"max_iterations\": 7"
    allocate data/allocation/example.yaml --solver cbba:max_iterations=7 --json -)

# Numbers out of range are refused before any work (NaN included).
fleet_cli_case(mapf_nan_time_limit 2 "--time-limit: must be a number of seconds"
    mapf --map data/movingai/maps/empty-8-8.map --scen data/movingai/scen/empty-8-8-even-10.scen --agents 4
    --time-limit nan)
fleet_cli_case(mapf_huge_time_limit 2 "--time-limit"
    mapf --map data/movingai/maps/empty-8-8.map --scen data/movingai/scen/empty-8-8-even-10.scen --agents 4
    --time-limit 1e10)
fleet_cli_case(mapf_no_agents 2 "--agents (at least 1)"
    mapf --map data/movingai/maps/empty-8-8.map --scen data/movingai/scen/empty-8-8-even-10.scen --agents 0)
fleet_cli_case(bench_table_in_missing_folder 2 "--table: the folder /nonexistent-fleet-folder does not exist"
    bench --episodes 1 --table /nonexistent-fleet-folder/t.md --quiet)
fleet_cli_case(allocate_named_ids 0 "\"robot\": \"dock-B\""
    allocate tests/allocation/data/named-ids.yaml --solver scoba --json -)
fleet_cli_case(allocate_named_task_ids 0 "\"task\": \"pick up\""
    allocate tests/allocation/data/named-ids.yaml --solver cbba --json -)
fleet_cli_case(allocate_named_ids_text 0 "robot r0 (E[U]"
    allocate tests/allocation/data/named-ids.yaml --solver cbba)
fleet_cli_case(allocate_duplicate_named_id 2
    "tests/allocation/data/duplicate-named-ids.yaml:5: robots[2].id: duplicate robot id r0"
    allocate tests/allocation/data/duplicate-named-ids.yaml)
fleet_cli_case(allocate_map_not_a_string 2
    "tests/allocation/data/map-not-a-string.yaml:6: travel.map: expected a string, got a list"
    allocate tests/allocation/data/map-not-a-string.yaml)
fleet_cli_case(allocate_device 2 "/dev/zero: not a regular file" allocate /dev/zero)
fleet_cli_case(allocate_folder 2 "tests/allocation: not a regular file" allocate tests/allocation)
fleet_cli_case(allocate_exact_time_limit 0 "time_limit (0.000001 s) reached"
    allocate data/allocation/example.yaml --solver exact:time_limit=1e-6)
