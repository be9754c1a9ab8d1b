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
fleet_cli_case(mapf_bad_ecbs_high_level 2 "--planner: ECBS: parameter 'high_level' must be eecbs or focal, got 'ees'"
    mapf --map data/movingai/maps/empty-16-16.map --scen data/movingai/scen/empty-16-16-random-1.scen --agents 2
    --planner ECBS:high_level=ees)
fleet_cli_case(mapf_bench_single_agent_planner 2 "--planner: GridAStar is a single-agent planner"
    mapf-bench --map data/movingai/maps/empty-16-16.map --scen data/movingai/scen/empty-16-16-random-1.scen
    --agents 2 --planner GridAStar)
fleet_cli_case(run_composed_policy 0 "\"policy\": \"cbba+ECBS:w=1.5\""
    run --allocator cbba --planner ECBS:w=1.5 --json -)
# The shipped League of Robot Runners scenarios load their problem files and run (a few robots, a few steps).
fleet_cli_case(run_lorr_warehouse 0 "\"scenario\": \"lifelong-lorr-warehouse-20-40-10-2-2\""
    run data/scenarios/lifelong-lorr-warehouse.yaml --policy scoba-cbs --robots 10 --steps 30 --json -)
fleet_cli_case(run_lorr_warehouse_dense 0 "\"scenario\": \"lifelong-lorr-warehouse-10-20-10-2-1\""
    run data/scenarios/lifelong-lorr-warehouse-dense.yaml --policy scoba-cbs --robots 10 --steps 30 --json -)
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
fleet_cli_case(allocate_utility_huge 2
    "tests/allocation/data/utility-huge.yaml:9: tasks[0].utility: must be in [0, 1e+09]"
    allocate tests/allocation/data/utility-huge.yaml)
fleet_cli_case(allocate_device 2 "/dev/zero: cannot read instance file: a character device, not a regular file" allocate /dev/zero)
fleet_cli_case(allocate_folder 2 "tests/allocation: cannot read instance file: a directory, not a regular file" allocate tests/allocation)
fleet_cli_case(allocate_exact_time_limit 0 "time_limit (0.000001 s) reached"
    allocate data/allocation/example.yaml --solver exact:time_limit=1e-6)

# Bad input files, written into the build tree at configure time: each is refused with exit 2 and one line
# naming the file (and line and field) before any work.
set(in ${CMAKE_CURRENT_BINARY_DIR}/inputs)
file(MAKE_DIRECTORY ${in}/dir.yaml ${in}/dir.map ${in}/dir.scen ${in}/dir.pgm)
set(map8 data/movingai/maps/empty-8-8.map)
set(scen8 data/movingai/scen/empty-8-8-even-10.scen)
file(WRITE ${in}/small.pgm "P2\n2 2\n255\n255 255 255 255\n")
function(fleet_cli_input name text)
    file(WRITE ${in}/${name} "${text}")
endfunction()
fleet_cli_input(estimation-mode-list.yaml "estimation:\n  mode: [gated]\n")
fleet_cli_input(covariance-huge.yaml "estimation:\n  mode: gated\n  initial_covariance: [0.01, 0.01, 1e15]\n")
fleet_cli_input(utility-huge.yaml "tasks:\n  count: 5\n  utility: [1e308, 1e308]\n")
fleet_cli_input(utility-list-huge.yaml
    "tasks:\n  list:\n    - {id: 1, location: [3, 3], release: 0, deadline: 100, duration: 1, utility: 1e308}\n")
fleet_cli_input(speed-tiny.yaml "limits:\n  nominal_speed: 1e-320\n")
fleet_cli_input(key-newline.yaml "\"na\\nme\": 1\n")
set(ros "resolution: 0.05\norigin: [0, 0, 0]\n")
fleet_cli_input(ros-mode-list.yaml "image: small.pgm\n${ros}mode: [trinary]\n")
fleet_cli_input(ros-resolution-inf.yaml "image: small.pgm\nresolution: .inf\norigin: [0, 0, 0]\n")
fleet_cli_input(ros-origin-nan.yaml "image: small.pgm\nresolution: 0.05\norigin: [.nan, 0, 0]\n")
fleet_cli_input(ros-image-zero.yaml "image: /dev/zero\n${ros}")
fleet_cli_input(ros-image-dir.yaml "image: dir.pgm\n${ros}")
fleet_cli_input(ros-ok.yaml "image: small.pgm\n${ros}")
fleet_cli_input(map-too-large.map "type octile\nheight 2001\nwidth 2000\nmap\n")

fleet_cli_input(lorr-missing.yaml "map:\n  lorr: missing-problem.json\ntasks:\n  stream: {horizon: 10}\n")
fleet_cli_case(lorr_missing_problem 2 "lorr-missing.yaml:2: map.lorr:" run ${in}/lorr-missing.yaml)
fleet_cli_case(estimation_mode_list 2 "estimation-mode-list.yaml:2: estimation.mode: expected one of off" run
    ${in}/estimation-mode-list.yaml)
fleet_cli_case(covariance_huge 2 "covariance-huge.yaml:3: estimation.initial_covariance[2]: must be in [-10000, 10000]"
    run ${in}/covariance-huge.yaml)
fleet_cli_case(utility_range_huge 2 "utility-huge.yaml:3: tasks.utility: must be [min, max] with 1e-09 <= min <= max <= 1e+09"
    run ${in}/utility-huge.yaml)
fleet_cli_case(utility_huge 2 "tasks.list[0].utility: must be in (0, 1e+09]" run ${in}/utility-list-huge.yaml)
fleet_cli_case(nominal_speed_tiny 2 "speed-tiny.yaml:2: limits.nominal_speed: must be in [0.001, 1000]"
    run ${in}/speed-tiny.yaml)
fleet_cli_case(message_newline_escaped 2 "unknown field" run ${in}/key-newline.yaml)
fleet_cli_case(ros_mode_list 2 "ros-mode-list.yaml:4: mode: expected one of trinary, scale, raw, got a list"
    run --map ${in}/ros-mode-list.yaml)
fleet_cli_case(ros_resolution_inf 2 "ros-resolution-inf.yaml:2: resolution: expected a finite number, got '.inf'"
    run --map ${in}/ros-resolution-inf.yaml)
fleet_cli_case(ros_origin_nan 2 "ros-origin-nan.yaml:3: origin[0]: expected a finite number, got '.nan'"
    run --map ${in}/ros-origin-nan.yaml)
fleet_cli_case(ros_image_dev_zero 2 "/dev/zero: cannot read PGM image: a character device, not a regular file"
    run --map ${in}/ros-image-zero.yaml)
fleet_cli_case(ros_image_directory 2 "dir.pgm: cannot read PGM image: a directory" run --map ${in}/ros-image-dir.yaml)
fleet_cli_case(ros_map_runs 0 "map 2 x 2" run --map ${in}/ros-ok.yaml --robots 1 --tasks 0 --steps 1)
fleet_cli_case(map_too_large 2 "map of 2000 x 2001 cells is larger than the limit of 4000000 cells"
    run --map ${in}/map-too-large.map)

# Metric ROS maps: lengths in metres converted once and printed; metres on a map without a resolution, a start in
# an obstacle and --map replacing a metric scenario's map are refused.
fleet_cli_case(run_metric_ros_map 0 "radius 0.2 m = 0.4 cells" run data/scenarios/warehouse-room-metric.yaml)
fleet_cli_case(run_png_ros_map 0 "160 x 100 cells; 300 unknown cells made occupied; lengths in cells: radius 0.4 cells"
    run --map data/ros/warehouse-room-png.yaml --robots 2 --tasks 2 --steps 20)
set(maps ${PROJECT_SOURCE_DIR}/data)
fleet_cli_input(metres-movingai.yaml "units: metres\nmap: {file: ${maps}/movingai/maps/empty-8-8.map}\n")
fleet_cli_case(metres_need_metric_map 2 "metres-movingai.yaml:1: units: metres need a metric map"
    run ${in}/metres-movingai.yaml)
fleet_cli_input(start-in-wall.yaml
    "map: {file: ${maps}/movingai/maps/warehouse-10-20-10-2-1.map}\nrobots:\n  starts:\n    - [0, 0, 0]\n")
fleet_cli_case(start_in_obstacle 2 "start-in-wall.yaml:4: robots.starts[0]: start (0, 0) is inside an obstacle"
    run ${in}/start-in-wall.yaml)
fleet_cli_input(start-between-cells.yaml "robots:\n  starts:\n    - [1.5, 1, 0]\n")
fleet_cli_case(start_between_cells 2 "start-between-cells.yaml:3: robots.starts[0][0]: expected an integer, got '1.5'"
    run ${in}/start-between-cells.yaml)
fleet_cli_input(cell-size-fraction.yaml "map: {file: ${maps}/ros/warehouse-room.yaml, cell_size: 0.12}\n")
fleet_cli_case(cell_size_not_whole_pixels 2
    "cell-size-fraction.yaml:1: map.cell_size: planning cells of 0.12 m must be a whole number (at least 1) of the map's 0.05 m cells"
    run ${in}/cell-size-fraction.yaml)
fleet_cli_input(ros-map-missing.yaml "map: {file: nothere.yaml}\n")
fleet_cli_case(ros_map_missing_at_its_field 2 "ros-map-missing.yaml:1: map.file: "
    run ${in}/ros-map-missing.yaml)
fleet_cli_input(cell-size-movingai.yaml "map: {file: ${maps}/movingai/maps/empty-8-8.map, cell_size: 1}\n")
fleet_cli_case(cell_size_needs_ros_map 2 "cell-size-movingai.yaml:1: map.cell_size: applies to a ROS map_server map"
    run ${in}/cell-size-movingai.yaml)
fleet_cli_case(metric_scenario_other_map 2 "--map: the scenario's lengths are in metres of its own map"
    run data/scenarios/warehouse-room-metric.yaml --map data/movingai/maps/empty-8-8.map)

# A directory or an unbounded special file given as any input file.
set(dir "cannot read file: a directory, not a regular file")
fleet_cli_case(run_directory 2 "data: ${dir}" run data)
fleet_cli_case(bench_directory 2 "data: ${dir}" bench data --episodes 1 --quiet)
fleet_cli_case(train_rl_directory 2 "data: ${dir}" train-rl data)
fleet_cli_case(map_yaml_directory 2 "dir.yaml: ${dir}" run --map ${in}/dir.yaml)
fleet_cli_case(movingai_map_directory 2 "dir.map: cannot read map file: a directory"
    mapf --map ${in}/dir.map --scen ${scen8} --agents 2)
fleet_cli_case(movingai_scen_directory 2 "dir.scen: cannot read scenario file: a directory"
    mapf --map ${map8} --scen ${in}/dir.scen --agents 2)
fleet_cli_case(run_dev_zero 2 "/dev/zero: cannot read file: a character device, not a regular file" run /dev/zero)
fleet_cli_case(scen_dev_zero 2 "/dev/zero: cannot read scenario file: a character device"
    mapf --map ${map8} --scen /dev/zero --agents 2)
fleet_cli_case(bench_log_dev_zero 2 "/dev/zero: cannot read benchmark log: a character device"
    bench --from-logs /dev/zero --table -)

# Parameter and count ranges.
fleet_cli_case(ecbs_huge_weight 2 "--planner: ECBS: parameter 'w' must be in [1., 5.], got '1e9'"
    mapf --map ${map8} --scen ${scen8} --agents 4 --planner ECBS:w=1e9)
fleet_cli_case(bench_huge_episodes 2 "--episodes: must be in [1, 1000000], got 2147483647"
    bench --episodes 2147483647 --quiet)

# Benchmark logs with a non-finite metric or an absurd count: a log fleet wrote, edited (LogCase.cmake).
function(fleet_log_case name edit text)
    add_test(NAME cli_${name}
        COMMAND ${CMAKE_COMMAND} -DFLEET_EXE=$<TARGET_FILE:fleet> -DLOG=${CMAKE_CURRENT_BINARY_DIR}/${name}.log
            -DEDIT=${edit} "-DEXPECT_TEXT=${text}" -P ${CMAKE_CURRENT_SOURCE_DIR}/LogCase.cmake
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli_${name} PROPERTIES TIMEOUT 300)
endfunction()
fleet_log_case(log_nan_metric nan "bad value in a run line")
fleet_log_case(log_huge_count count "expected '<n> runs', got '99999999999999999999 runs'")

# `fleet-mapf` is `fleet mapf` on its own: the same summary (but for the measured times) on one instance, whose
# optimal sum of costs is the sum of its agents' shortest-path lengths (docs/planners.md), and the same refusal
# of bad input (exit 2, one line naming the option).
if(TARGET fleet-mapf)
    add_test(NAME cli_fleet_mapf_same_summary
        COMMAND ${CMAKE_COMMAND} -DFLEET_EXE=$<TARGET_FILE:fleet> -DFLEET_MAPF_EXE=$<TARGET_FILE:fleet-mapf>
            "-DARGS=--map|${map8}|--scen|${scen8}|--agents|4|--planner|CBS" -DEXPECT_SOC=19
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/LeanMapfCase.cmake
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    add_test(NAME cli_fleet_mapf_refusal
        COMMAND ${CMAKE_COMMAND} -DFLEET_EXE=$<TARGET_FILE:fleet-mapf>
            "-DARGS=--map|${map8}|--scen|${scen8}|--agents|4|--time-limit|nan" -DEXPECT_RC=2
            "-DEXPECT_TEXT=fleet-mapf: --time-limit: must be a number of seconds" -P ${CMAKE_CURRENT_SOURCE_DIR}/CliCase.cmake
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli_fleet_mapf_same_summary cli_fleet_mapf_refusal PROPERTIES TIMEOUT 120)
endif()
