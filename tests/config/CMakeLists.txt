# Configuration reader tests, the shipped configuration, and the picopilot command line (help
# texts, errors and exit codes, short demo runs; the real-time runs start RouDi and hold the "roudi"
# lock, the lockstep one runs on the in-process bus).
picopilot_add_test(config_test SOURCES config_test.cpp LIBS picopilot_config)
picopilot_add_test(config_app_test SOURCES app_config_test.cpp LIBS picopilot_app_config)
picopilot_add_test(config_shipped_test SOURCES shipped_config_test.cpp LIBS picopilot_app_config yaml-cpp)
picopilot_add_test(config_declarations_test SOURCES declarations_test.cpp LIBS picopilot_app_config yaml-cpp)

# app_cli_<name>: picopilot <args...> must exit with <rc> and print something matching <regex>.
function(picopilot_cli_test name rc regex)
  cmake_parse_arguments(arg "ROUDI" "" "ARGS" ${ARGN})
  add_test(NAME app_cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:picopilot>;${arg_ARGS}"
                   -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}" -DWORKDIR=${PICOPILOT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  if(arg_ROUDI)
    set_tests_properties(app_cli.${name} PROPERTIES RESOURCE_LOCK roudi)
  endif()
endfunction()

picopilot_cli_test(help 0 "Subcommands:.*demo.*--config FILE.*--bus MODE.*Exit status" ARGS --help)
picopilot_cli_test(help_subcommand 0 "Usage: picopilot demo.*--duration S.*--lockstep.*--config FILE"
                   ARGS help demo)
picopilot_cli_test(demo_help 0 "Usage: picopilot demo.*--no-realtime" ARGS demo --help)
picopilot_cli_test(unknown_option 2 "picopilot hospital: unknown option '--frobnicate'" ARGS --frobnicate)
picopilot_cli_test(unknown_subcommand 2 "unknown subcommand 'fly' \\(subcommands: controller, demo, drive, escape, gen, hospital, map, ros-sim, run, safety, sim\\)" ARGS fly)
picopilot_cli_test(missing_value 2 "option --duration needs a value" ARGS demo --duration)
picopilot_cli_test(bad_bus 2 "--bus must be embedded or external, got 'shared'" ARGS --bus shared)
picopilot_cli_test(bad_duration 2 "--duration must be a number in \\[0, 1e\\+07\\], got 'long'"
                   ARGS demo --duration long)
picopilot_cli_test(stray_argument 2 "unexpected argument 'now'" ARGS demo now)
picopilot_cli_test(bad_config 2 "bad_speed.yaml:3: key 'robot.max_speed' must be a number in \\[0, 0.5\\], got 'fast'"
                   ARGS --config tests/config/bad_speed.yaml)
picopilot_cli_test(missing_config 2 "nope.yaml: cannot read the file" ARGS --config nope.yaml)
string(REPLACE "+" "\\+" version_regex "${PICOPILOT_VERSION}")
picopilot_cli_test(version 0 "picopilot ${version_regex} \\(git [0-9a-z.+-]+\\)" ARGS --version)
picopilot_cli_test(demo_lockstep 0 "t=1.0s.*t=2.0s.*demo_scan +80 lockstep +61 +0 +0.*scans 61 published, 61 received, 0 missed"
                   ARGS demo --lockstep --duration 2)
picopilot_cli_test(demo_realtime 0 "health \\(.*demo_scan.*demo_fast.*demo_consume.*health.*0 missed"
                   ARGS demo --duration 1 ROUDI)
picopilot_cli_test(external_without_roudi 1 "no iceoryx RouDi is running on this machine"
                   ARGS demo --bus external ROUDI)
# Ctrl-C: the demo stops cleanly, prints the health table and exits 0.
add_test(NAME app_cli.ctrl_c
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=timeout;--preserve-status;-s;INT;2;$<TARGET_FILE:picopilot>;demo;--duration;0"
                 -DEXPECT_RC=0 "-DEXPECT_REGEX=until Ctrl-C.*health \\(.*demo_consume.*stopped by signal"
                 -DWORKDIR=${PICOPILOT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(app_cli.ctrl_c PROPERTIES RESOURCE_LOCK roudi)
# --base ros: what makes no sense against a real robot is refused before anything starts.
picopilot_cli_test(ros_lockstep 2 "--base ros runs on the real clock: lockstep has no meaning against a real robot"
                   ARGS escape --base ros --lockstep)
picopilot_cli_test(ros_record 2 "--record, --video and --view draw the simulator's world; with --base ros, record the run with rosbag"
                   ARGS hospital --base ros --record out/ros)
picopilot_cli_test(ros_bad_robot 2 "picopilot escape: nope.yaml: cannot read the file" ARGS escape --base ros --robot nope.yaml)
picopilot_cli_test(robot_without_ros 2 "--robot needs --base ros" ARGS escape --robot config/robots/pico.yaml)
picopilot_cli_test(ros_sim_help 0 "Usage: picopilot ros-sim.*/pico/laser.*--report F.*--robot F" ARGS ros-sim --help)
# Grid maps (issue 17): convert the hospital and read it back, draw it, and the command's refusals.
picopilot_cli_test(map_convert 0 "hospital.json: 288 x 436 cells of 0.025 m, 102 outline segments, 7 cabinets, 10 doors, a start area.*hospital_grid.yaml.*hospital_grid.pgm.*hospital_grid.side.yaml"
                   ARGS map convert maps/hospital.json ${CMAKE_CURRENT_BINARY_DIR}/hospital_grid.yaml)
picopilot_cli_test(map_convert_coarse 0 "hospital.json: 73 x 110 cells of 0.1 m, 102 outline segments"
                   ARGS map convert maps/hospital.json ${CMAKE_CURRENT_BINARY_DIR}/hospital_coarse.yaml --resolution 0.1)
picopilot_cli_test(map_show_grid 0 "hospital_grid.png" ARGS map show maps/hospital_grid.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/hospital_grid.png --side maps/hospital_grid.side.yaml)
# Without --side, the side file `map convert` writes beside the map is the one drawn.
picopilot_cli_test(map_show_grid_side_beside 0 "side file: maps/hospital_grid.side.yaml"
                   ARGS map show maps/hospital_grid.yaml ${CMAKE_CURRENT_BINARY_DIR}/hospital_grid_beside.png)
picopilot_cli_test(map_show_json 0 "hospital.png" ARGS map show maps/hospital.json ${CMAKE_CURRENT_BINARY_DIR}/hospital.png)
picopilot_cli_test(map_show_bad_side 2 "picopilot map show: nope.side.yaml: cannot open the side file"
                   ARGS map show maps/hospital_grid.yaml ${CMAKE_CURRENT_BINARY_DIR}/x.png --side nope.side.yaml)
picopilot_cli_test(map_convert_grid 2 "maps/hospital_grid.yaml is a grid map already"
                   ARGS map convert maps/hospital_grid.yaml ${CMAKE_CURRENT_BINARY_DIR}/again.yaml)
picopilot_cli_test(map_convert_bad_resolution 2 "--resolution must be a number in \\[0.001, 1\\], got '0'"
                   ARGS map convert maps/hospital.json ${CMAKE_CURRENT_BINARY_DIR}/zero.yaml --resolution 0)
picopilot_cli_test(map_usage 2 "expected 'convert IN OUT' or 'show MAP OUT.png'" ARGS map draw maps/hospital.json)
# Bad input (issue 15): each is refused with exit 2 and names the file, key or option, before any
# bus starts (the loaders' own sweep is tests/bad_input). The bad files are in tests/bad_input/files.
set(good_scenario maps/scenarios/drive_open.yaml)
set(bad_files tests/bad_input/files)
picopilot_cli_test(bad_scenario_device 2 "picopilot run: /dev/zero: the scenario file is not a regular file" ARGS run /dev/zero)
picopilot_cli_test(bad_scenario_folder 2 "picopilot run: maps: the scenario file is a directory, not a file" ARGS run maps)
picopilot_cli_test(bad_scenario_missing 2 "picopilot run: nope.yaml: cannot open the scenario file" ARGS run nope.yaml)
picopilot_cli_test(bad_config_folder 2 "picopilot: config: the YAML file is a directory, not a file"
                   ARGS run ${good_scenario} --config config)
picopilot_cli_test(bad_config_device 2 "picopilot: /dev/zero: the YAML file is not a regular file"
                   ARGS run ${good_scenario} --config /dev/zero)
picopilot_cli_test(bad_config_empty 2 "picopilot run: option --config needs a file name \\(FILE\\), got an empty value"
                   ARGS run ${good_scenario} --config=)
picopilot_cli_test(bad_config_empty_demo 2 "picopilot demo: option --config needs a file name" ARGS demo --config=)
picopilot_cli_test(bad_seed_negative 2 "picopilot run: --seed must be an integer from 0 to 2\\^64-1, got '-1'"
                   ARGS run ${good_scenario} --seed -1)
picopilot_cli_test(bad_seed_huge 2 "--seed must be an integer from 0 to 2\\^64-1, got '99999999999999999999'"
                   ARGS run ${good_scenario} --seed 99999999999999999999)
picopilot_cli_test(bad_seed_fraction 2 "--seed must be an integer from 0 to 2\\^64-1, got '1.5'"
                   ARGS run ${good_scenario} --seed 1.5)
picopilot_cli_test(bad_report_folder_missing 2 "picopilot run: --report /nonexistent/r.json: the folder /nonexistent does not exist"
                   ARGS run ${good_scenario} --report /nonexistent/r.json)
picopilot_cli_test(bad_report_is_folder 2 "--report maps: is a folder" ARGS run ${good_scenario} --report maps)
picopilot_cli_test(bad_report_empty 2 "option --report needs a file name \\(F\\), got an empty value"
                   ARGS run ${good_scenario} --report=)
picopilot_cli_test(bad_record_unmakeable 2 "picopilot run: --record /proc/picopilot-record: cannot make the folder"
                   ARGS run ${good_scenario} --record /proc/picopilot-record)
picopilot_cli_test(bad_record_is_file 2 "--record README.md: exists and is not a folder"
                   ARGS run ${good_scenario} --record README.md)
picopilot_cli_test(bad_record_empty 2 "option --record needs a folder name \\(DIR\\), got an empty value"
                   ARGS run ${good_scenario} --record=)
picopilot_cli_test(bad_hospital_report 2 "picopilot hospital: --report /nonexistent/h.json: the folder /nonexistent does not exist"
                   ARGS hospital --report /nonexistent/h.json)
picopilot_cli_test(bad_ros_sim_report 2 "picopilot ros-sim: --report /nonexistent/r.json: the folder /nonexistent does not exist"
                   ARGS ros-sim ${good_scenario} --report /nonexistent/r.json)
picopilot_cli_test(bad_start_on_box 2 "start_on_box.yaml: key 'start': the robot at \\(3.25, -2.5, 1.57\\) overlaps"
                   ARGS run ${bad_files}/start_on_box.yaml)
picopilot_cli_test(bad_time_limit 2 "time_limit_huge.yaml: key 'time_limit_s': must be in \\(0, 1e\\+06\\] s, not 1e\\+300"
                   ARGS run ${bad_files}/time_limit_huge.yaml)
picopilot_cli_test(bad_far_point 2 "far_point.json: key 'points\\[4\\].x': 1e\\+06 is outside the map extent \\(\\|x\\| <= 100 m\\)"
                   ARGS run ${bad_files}/far_point.yaml)
picopilot_cli_test(bad_duplicate_key 2 "duplicate_key.yaml: key 'seed': given twice \\(line 6"
                   ARGS run ${bad_files}/duplicate_key.yaml)
picopilot_cli_test(bad_seed_escape 2 "picopilot escape: --seed must be an integer from 0 to 2\\^64-1, got '-1'" ARGS escape --seed -1)
picopilot_cli_test(bad_seed_gen 2 "picopilot gen: --seed must be an integer from 0 to 2\\^64-1, got '1e3'" ARGS gen escape --seed 1e3)
