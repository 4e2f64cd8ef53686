set(SWIMBENCH_TEST_LIBS swimbench::cli_imaging)
swimbench_test(cli_tests integration cli_test.cpp)
add_dependencies(cli_tests swimbench)
swimbench_test(can_cli_tests integration can_cli_test.cpp)
add_dependencies(can_cli_tests swimbench)
swimbench_test(vision_cli_tests integration vision_cli_test.cpp)
add_dependencies(vision_cli_tests swimbench)
target_link_libraries(vision_cli_tests PRIVATE nlohmann_json::nlohmann_json)
swimbench_test(plant_tests integration plant_test.cpp)
target_link_libraries(plant_tests PRIVATE swimbench::plant)
swimbench_test(lcm_types_tests unit lcm_types_test.cpp lcm_states_test.cpp)
target_link_libraries(lcm_types_tests PRIVATE swimbench::lcmtypes)
# The plant node with LCM in a private network namespace (needs root for unshare -n).
add_test(NAME plant_node_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plant_node_test.sh $<TARGET_FILE:swimbench>
                 $<TARGET_FILE:can_probe> ${PROJECT_SOURCE_DIR}/examples/plant.yaml
                 ${SWIMBENCH_LCM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
set_tests_properties(plant_node_lcm PROPERTIES LABELS integration TIMEOUT 60 RUN_SERIAL TRUE)
add_test(NAME plant_node_elastic_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plant_node_test.sh $<TARGET_FILE:swimbench>
                 $<TARGET_FILE:can_probe> ${PROJECT_SOURCE_DIR}/examples/elastic-plant.yaml
                 ${SWIMBENCH_LCM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py elastic)
set_tests_properties(plant_node_elastic_lcm PROPERTIES LABELS integration TIMEOUT 60 RUN_SERIAL TRUE)
add_test(NAME actuate_plant_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/actuate_plant_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples/plant.yaml ${PROJECT_SOURCE_DIR}/examples/actuate.yaml
                 ${PROJECT_SOURCE_DIR}/examples/serpenoid_low_re_a6.5.json ${SWIMBENCH_LCM_PYTHON}
                 ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
set_tests_properties(actuate_plant_lcm PROPERTIES LABELS integration TIMEOUT 90 RUN_SERIAL TRUE)
swimbench_test(actuator_map_tests unit actuator_map_test.cpp)
target_link_libraries(actuator_map_tests PRIVATE swimbench::lcmtypes)
swimbench_test(launch_tests integration launch_test.cpp)
add_dependencies(launch_tests swimbench)
swimbench_test(node_log_tests unit node_log_test.cpp)
swimbench_test(lcm_log_tests integration lcm_log_test.cpp)
add_dependencies(lcm_log_tests swimbench)
target_link_libraries(lcm_log_tests PRIVATE swimbench::lcmtypes nlohmann_json::nlohmann_json)
add_test(NAME track_node_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/track_node_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples/plant.yaml ${PROJECT_SOURCE_DIR}/examples/actuate.yaml
                 ${PROJECT_SOURCE_DIR}/examples/serpenoid_low_re_a6.5.json ${SWIMBENCH_LCM_PYTHON}
                 ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
set_tests_properties(track_node_lcm PROPERTIES LABELS integration TIMEOUT 90 RUN_SERIAL TRUE)
swimbench_test(simulated_trial_tests integration simulated_trial_test.cpp)
target_link_libraries(simulated_trial_tests PRIVATE swimbench::trial)
swimbench_test(trial_store_tests integration trial_store_test.cpp)
target_link_libraries(trial_store_tests PRIVATE swimbench::trial)
# Dozens of whole experiments: in the release pass only (under the sanitizers it alone took five
# minutes; the experiment's code paths run there through the Experiment tests).
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME run_kill_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_resume_test.sh $<TARGET_FILE:swimbench>
                   ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(run_kill_resume PROPERTIES LABELS integration TIMEOUT 900)
endif()
swimbench_test(actuator_identification_tests integration actuator_identification_test.cpp)
target_link_libraries(actuator_identification_tests PRIVATE swimbench::trial)
swimbench_test(frequency_response_tests integration frequency_response_test.cpp)
target_link_libraries(frequency_response_tests PRIVATE swimbench::trial)
swimbench_test(body_response_model_tests unit body_response_model_test.cpp)
target_link_libraries(body_response_model_tests PRIVATE swimbench::trial)
# A design runs the planner some thousand times: too slow under the sanitizers.
if(NOT SWIMBENCH_SANITIZE)
  swimbench_test(next_build_tests integration next_build_test.cpp)
  target_link_libraries(next_build_tests PRIVATE swimbench::trial nlohmann_json::nlohmann_json)
  add_dependencies(next_build_tests swimbench)
endif()
swimbench_test(experiment_tests integration experiment_test.cpp)
swimbench_test(actuator_energy_tests integration actuator_energy_test.cpp)
target_link_libraries(actuator_energy_tests PRIVATE swimbench::trial)
target_link_libraries(experiment_tests PRIVATE swimbench::trial nlohmann_json::nlohmann_json)
add_test(NAME estop_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/estop_lcm_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(estop_lcm PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)
# AddressSanitizer makes mlockall a no-op (it could not lock its shadow memory): the sanitizer
# build's node is real-time but its pages are not locked.
if(SWIMBENCH_SANITIZE)
  set(SWIMBENCH_MEMORY_LOCKED unchecked)
else()
  set(SWIMBENCH_MEMORY_LOCKED locked)
endif()
add_test(NAME actuate_realtime
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/actuate_realtime_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples ${SWIMBENCH_MEMORY_LOCKED})
set_tests_properties(actuate_realtime PROPERTIES LABELS integration TIMEOUT 60 RUN_SERIAL TRUE)
add_test(NAME timeline_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/timeline_lcm_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(timeline_lcm PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
# The camera node: rendered frames published raw and as JPEG, tracked offline and live.
add_test(NAME camera_node_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/camera_node_test.sh $<TARGET_FILE:swimbench>
                 ${SWIMBENCH_LCM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
set_tests_properties(camera_node_lcm PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
# The operator page in headless Chromium against the simulated set; its e-stop vents the plant.
add_test(NAME monitor_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/monitor_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/browser
                 ${SWIMBENCH_LCM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
set_tests_properties(monitor_browser PROPERTIES LABELS integration TIMEOUT 180 RUN_SERIAL TRUE)
# A sanitizer build's rig is three times as slow: a page at the camera's rate beside it starved
# its trials (commands expired before actuate read them), so the page there asks for fewer. Its
# track node keeps about one camera frame in four, and on a loaded machine the first trial began
# half a minute after the page loaded and was invalid (a phase of the cycle with no valid
# frame): the page there waits up to 60 s, not 35, for a trial's measure phase.
if(SWIMBENCH_SANITIZE)
  set_tests_properties(monitor_browser PROPERTIES ENVIRONMENT "MONITOR_MAX_FPS=15;PAGE_WAIT_S=60")
endif()
# The Java types: the same log decoded by Java (as lcm-spy does) and by Python; lcm-spy started.
if(SWIMBENCH_LCM_JAVA)
  add_test(NAME lcm_java
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lcm_java_test.sh $<TARGET_FILE:swimbench>
                   ${PROJECT_SOURCE_DIR}/examples ${SWIMBENCH_LCM_JAR} ${SWIMBENCH_LCM_PYTHON}
                   ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py
                   ${PROJECT_SOURCE_DIR}/scripts/lcm-spy.sh)
  set_tests_properties(lcm_java PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
endif()
# Two rigs on one network; the closed-loop run on one of them only outside the sanitizer builds,
# whose real-time nodes fall behind with two simulated rigs on two cores.
if(SWIMBENCH_SANITIZE)
  set(SWIMBENCH_TWO_RIGS_RUN "")
else()
  set(SWIMBENCH_TWO_RIGS_RUN run)
endif()
add_test(NAME two_rigs_lcm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_rigs_lcm_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples ${SWIMBENCH_TWO_RIGS_RUN})
set_tests_properties(two_rigs_lcm PROPERTIES LABELS integration TIMEOUT 180 RUN_SERIAL TRUE)
# The main job end to end. Not in sanitizer builds: there its planning takes minutes and the
# multi-process form's real-time nodes fall behind; the same experiment code runs under the
# sanitizers in experiment_tests (in one process), the LCM e-stop in estop_lcm; the trial runner
# over LCM (LcmTrialRunner) runs in the release and ci builds only.
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME demo_multiprocess
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_multiprocess_test.sh $<TARGET_FILE:swimbench>
                   ${SWIMBENCH_LCM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
  set_tests_properties(demo_multiprocess PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL TRUE)
  add_test(NAME rig_lost
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_lost_test.sh $<TARGET_FILE:swimbench>)
  set_tests_properties(rig_lost PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL TRUE)
  # SIGKILL of the plant, actuate, the tracker and the run, and a tracker nobody restarts, each
  # once during `run --nodes sim` (scripts/kill-matrix.sh prints the matrix; about 2 minutes).
  add_test(NAME kill_matrix
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/kill-matrix.sh ${PROJECT_BINARY_DIR} 1)
  set_tests_properties(kill_matrix PROPERTIES LABELS integration TIMEOUT 900 RUN_SERIAL TRUE)
  # The simulated set and back-to-back experiments for 2 minutes with a CPU hog on the plant's and
  # the tracker's core: no node dies, grows (memory, descriptors) or misses its watchdog.
  add_test(NAME soak COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/soak.sh 2 ${PROJECT_BINARY_DIR})
  set_tests_properties(soak PROPERTIES LABELS integration TIMEOUT 400 RUN_SERIAL TRUE)
  add_test(NAME reproduce_page
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_page_test.sh $<TARGET_FILE:swimbench>)
  set_tests_properties(reproduce_page PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME demo_report
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_report_test.sh $<TARGET_FILE:swimbench>)
  set_tests_properties(demo_report PROPERTIES LABELS integration TIMEOUT 600)
endif()
swimbench_test(gait_refiner_tests unit gait_refiner_test.cpp)
target_link_libraries(gait_refiner_tests PRIVATE swimbench::trial)
swimbench_test(elastic_body_tests unit elastic_body_test.cpp)
target_link_libraries(elastic_body_tests PRIVATE swimbench::plant)
swimbench_test(elastic_plant_tests integration elastic_plant_test.cpp)
target_link_libraries(elastic_plant_tests PRIVATE swimbench::trial)
# Not in sanitizer builds: its grading search is hundreds of simulated trials; the same code
# runs there in experiment_tests and PlantGrader (simulated_trial_tests).
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME elastic_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/elastic_run_test.sh $<TARGET_FILE:swimbench>
                   ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(elastic_run PROPERTIES LABELS integration TIMEOUT 600)
  add_test(NAME elastic_tank_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/elastic_tank_run_test.sh
                   $<TARGET_FILE:swimbench> ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(elastic_tank_run PROPERTIES LABELS integration TIMEOUT 600)
endif()
# The shared trial sequence through its in-process and LCM adapters (needs root for the demo's
# private network namespace; real time, so not in sanitizer builds).
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME trial_paths
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trial_paths_test.sh $<TARGET_FILE:swimbench>
                   ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(trial_paths PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)
endif()
add_test(NAME one_commander
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_commander_test.sh $<TARGET_FILE:swimbench>
                 ${PROJECT_SOURCE_DIR}/examples ${SWIMBENCH_LCM_PYTHON}
                 ${PROJECT_SOURCE_DIR}/scripts/decode_lcm_log.py)
set_tests_properties(one_commander PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME lean_command_line
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lean_command_line_test.sh $<TARGET_FILE:swimbench>
                 $<TARGET_FILE:swimbench-imaging>)
set_tests_properties(lean_command_line PROPERTIES LABELS integration TIMEOUT 60)

# libFuzzer: the plant (read and simulated), actuate, experiment and launch files, the calibration,
# LCM messages into their consumers, a track file into its measure, a connection into the operator
# page's server, 20 s each (clang, its own ASan + UBSan: in the build without sanitizers).
# A longer run: tests/fuzz/run_fuzzers.sh tests/bench/fuzz/fuzzers.list 600 DIR build/lcmtypes
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME bench_fuzz
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzzers.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzzers.list 20 ${CMAKE_CURRENT_BINARY_DIR}/fuzz
                   ${CMAKE_BINARY_DIR}/lcmtypes)
  set_tests_properties(bench_fuzz PROPERTIES LABELS slow TIMEOUT 900)
endif()
