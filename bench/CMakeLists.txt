# The bench: the simulated plant, trials and experiments, the LCM nodes and the command line
# (the rooms and their arrows: README.md in this folder).
find_package(Threads REQUIRED)
# The command line in two executables (README.md in this folder): swimbench, every command that
# needs no image I/O, and swimbench-imaging, those that read, write or show images.
add_library(swimbench_cli STATIC
  src/cli/command_line.cpp
  src/cli/child_process.cpp
  src/cli/imaging_commands.cpp
  src/cli/can_command.cpp
  src/cli/evaluate_command.cpp
  src/cli/examples_command.cpp
  src/cli/evaluation_output.cpp
  src/cli/optimize_command.cpp
  src/cli/optimize_support.cpp
  src/cli/run_command.cpp
  src/nodes/actuate_node.cpp
  src/cli/actuate_command.cpp
  src/nodes/gait_plan_message.cpp
  src/nodes/lcm_states.cpp
  src/nodes/realtime_scheduling.cpp
  src/nodes/launcher.cpp
  src/nodes/launch_file.cpp
  src/cli/launch_command.cpp
  src/cli/node_options.cpp
  src/nodes/lcm_log.cpp
  src/nodes/node_log.cpp
  src/nodes/channel_prefix.cpp
  src/nodes/log_timeline.cpp
  src/cli/timeline_command.cpp
  src/cli/design_command.cpp
  src/cli/measure_command.cpp
  src/nodes/lcm_trial.cpp
  src/nodes/log_replay.cpp
  src/cli/replay_command.cpp
  src/nodes/plant_node.cpp
  src/cli/plant_command.cpp
  src/cli/estop_command.cpp
  src/cli/lcm_estop.cpp
)
add_library(swimbench::cli ALIAS swimbench_cli)
target_include_directories(swimbench_cli PUBLIC include)
target_compile_definitions(swimbench_cli PRIVATE SWIMBENCH_EXAMPLES_DIR="${SWIMBENCH_EXAMPLES_DIR}"
                                                 SWIMBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(swimbench_cli PUBLIC swimbench::optimizer swimbench::drivers swimbench::vision swimbench::plant
                                           swimbench::trial
                                           PkgConfig::YAML_CPP
                                           swimbench::lcmtypes CLI11::CLI11 Threads::Threads
                                    PRIVATE swimbench_flags swimbench_opencv_draw)

# The report's charting library (bench/assets/vega), carried inside the binary as strings.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(SWIMBENCH_VEGA ${CMAKE_CURRENT_SOURCE_DIR}/assets/vega)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/assets/embed_assets.py
          ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp vega_js=${SWIMBENCH_VEGA}/vega.min.js
          vega_lite_js=${SWIMBENCH_VEGA}/vega-lite.min.js
          vega_embed_js=${SWIMBENCH_VEGA}/vega-embed.min.js
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/embed_assets.py ${SWIMBENCH_VEGA}/vega.min.js
          ${SWIMBENCH_VEGA}/vega-lite.min.js ${SWIMBENCH_VEGA}/vega-embed.min.js
  COMMENT "embedding the report's charting library")

add_library(swimbench_cli_imaging STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  src/figures/interactive_charts.cpp
  src/figures/figure_html.cpp
  src/cli/calibrate_command.cpp
  src/cli/track_command.cpp
  src/cli/render_command.cpp
  src/nodes/track_node.cpp
  src/nodes/lcm_frame_source.cpp
  src/nodes/camera_node.cpp
  src/cli/camera_command.cpp
  src/nodes/monitor_state.cpp
  src/nodes/monitor_listener.cpp
  src/nodes/monitor_node.cpp
  src/nodes/monitor_page.cpp
  src/nodes/monitor_routes.cpp
  src/cli/monitor_command.cpp
  src/cli/reproduce_command.cpp
  src/cli/report_command.cpp
  src/cli/demo_command.cpp
  src/figures/paper_figures.cpp
  src/figures/experiment_figures.cpp
  src/figures/next_build_section.cpp
)
add_library(swimbench::cli_imaging ALIAS swimbench_cli_imaging)
target_compile_definitions(swimbench_cli_imaging PRIVATE SWIMBENCH_EXAMPLES_DIR="${SWIMBENCH_EXAMPLES_DIR}"
                                                         SWIMBENCH_VERSION="${PROJECT_VERSION}")
# The operator page's HTTP server: cpp-httplib, Debian's build (a compiled library, so only
# its declarations are parsed here).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(swimbench_cli_imaging PUBLIC swimbench::cli swimbench::vision_io
                                            PRIVATE swimbench_flags swimbench_opencv_io
                                                    nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)

# LCM message types: C++11 headers and Python modules generated from the same .lcm files; the
# C++ decoders hardened against lengths and counts a message cannot hold (harden_decoders.cmake).
file(GLOB SWIMBENCH_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcm/*.lcm)
set(SWIMBENCH_LCM_OUT ${CMAKE_BINARY_DIR}/lcmtypes)
set(SWIMBENCH_LCM_HEADERS "")
foreach(f ${SWIMBENCH_LCM_FILES})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND SWIMBENCH_LCM_HEADERS ${SWIMBENCH_LCM_OUT}/swimbench_lcm/${name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${SWIMBENCH_LCM_HEADERS}
  # lcm-gen skips a header newer than its .lcm file: removed first, so every one is hardened once.
  COMMAND ${CMAKE_COMMAND} -E rm -f ${SWIMBENCH_LCM_HEADERS}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${SWIMBENCH_LCM_OUT}
          --python --ppath ${SWIMBENCH_LCM_OUT}/python ${SWIMBENCH_LCM_FILES}
  COMMAND ${CMAKE_COMMAND} -DDIR=${SWIMBENCH_LCM_OUT}/swimbench_lcm
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lcm/harden_decoders.cmake
  DEPENDS ${SWIMBENCH_LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/lcm/harden_decoders.cmake
  COMMENT "lcm-gen: C++ and Python message types")
add_custom_target(swimbench_lcm_generate DEPENDS ${SWIMBENCH_LCM_HEADERS})
add_library(swimbench_lcmtypes INTERFACE)
add_library(swimbench::lcmtypes ALIAS swimbench_lcmtypes)
add_dependencies(swimbench_lcmtypes swimbench_lcm_generate)
target_include_directories(swimbench_lcmtypes SYSTEM INTERFACE ${SWIMBENCH_LCM_OUT})
target_link_libraries(swimbench_lcmtypes INTERFACE PkgConfig::LCM)
# lcm-gen 1.3.1's decoders trip GCC 12's flow warnings once inlined (a hash read through a
# pointer, string copies); the generated code is not ours to fix, so only TUs using it relax them.
target_compile_options(swimbench_lcmtypes INTERFACE -Wno-maybe-uninitialized -Wno-restrict)
set(SWIMBENCH_LCM_PYTHON ${SWIMBENCH_LCM_OUT}/python PARENT_SCOPE)

# The same types for Java, in one jar, so that Debian's lcm-spy and a lab's Java tools decode our
# channels (scripts/lcm-spy.sh). Needs a JDK and liblcm-java's lcm.jar (scripts/install-deps.sh).
option(SWIMBENCH_LCM_JAVA "Build the LCM message types for Java (swimbench_lcm.jar)" ON)
if(SWIMBENCH_LCM_JAVA)
  find_package(Java 11 REQUIRED COMPONENTS Development)
  find_file(SWIMBENCH_LCM_JAVA_RUNTIME lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH REQUIRED)
  set(java_dir ${SWIMBENCH_LCM_OUT}/java)
  set(java_sources "")
  foreach(f ${SWIMBENCH_LCM_FILES})
    get_filename_component(name ${f} NAME_WE)
    list(APPEND java_sources ${java_dir}/swimbench_lcm/${name}.java)
  endforeach()
  set(SWIMBENCH_LCM_JAR ${SWIMBENCH_LCM_OUT}/swimbench_lcm.jar)
  add_custom_command(
    OUTPUT ${SWIMBENCH_LCM_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${LCM_GEN} --java --jpath ${java_dir} ${SWIMBENCH_LCM_FILES}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${SWIMBENCH_LCM_JAVA_RUNTIME}
            -d ${java_dir}/classes ${java_sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${SWIMBENCH_LCM_JAR} -C ${java_dir}/classes .
    DEPENDS ${SWIMBENCH_LCM_FILES}
    COMMENT "lcm-gen: Java message types (swimbench_lcm.jar)")
  add_custom_target(swimbench_lcm_java ALL DEPENDS ${SWIMBENCH_LCM_JAR})
  set(SWIMBENCH_LCM_JAR ${SWIMBENCH_LCM_JAR} PARENT_SCOPE)
endif()

# The simulated plant: robot-side controller (drivers/), actuator dynamics, the swimming body.
add_library(swimbench_plant STATIC
  src/plant/actuator_dynamics.cpp
  src/plant/plant_config.cpp
  src/plant/camera_config.cpp
  src/plant/actuate_config.cpp
  src/plant/simulated_plant.cpp
  src/plant/actuator_map.cpp
  src/plant/swimming_body.cpp
  src/plant/plant_body.cpp
  src/plant/rod_kinematics.cpp
  src/plant/elastic_body.cpp
  src/plant/elastic_body_step.cpp
  src/plant/elastic_body_shape.cpp
)
add_library(swimbench::plant ALIAS swimbench_plant)
target_include_directories(swimbench_plant PUBLIC include)
target_link_libraries(swimbench_plant PUBLIC swimbench::optimizer swimbench::drivers swimbench::vision
                                      PRIVATE PkgConfig::YAML_CPP
                                      PRIVATE swimbench_flags)

# Trials: a design and gait run and measured (for now on the simulated plant, in one process).
add_library(swimbench_trial STATIC src/trial/simulated_trial.cpp src/trial/trial_sequencer.cpp src/trial/experiment_lock.cpp src/trial/plant_grader.cpp src/trial/trial_store.cpp
                                   src/trial/actuator_identification.cpp src/trial/command_planner.cpp
                                   src/trial/frequency_response.cpp src/trial/response_planner.cpp
                                   src/trial/gait_refiner.cpp src/trial/bayes_refiner.cpp
                                   src/trial/constrained_refiner.cpp src/trial/experiment.cpp
                                   src/trial/experiment_config.cpp src/trial/experiment_identification.cpp
                                   src/trial/body_response_model.cpp src/trial/next_build.cpp src/trial/next_build_files.cpp
                                   src/trial/trial_measurement.cpp)
add_library(swimbench::trial ALIAS swimbench_trial)
target_include_directories(swimbench_trial PUBLIC include)
target_compile_definitions(swimbench_trial PRIVATE SWIMBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(swimbench_trial PUBLIC swimbench::plant PkgConfig::NLOPT
                                      PRIVATE PkgConfig::SQLITE3 PkgConfig::YAML_CPP
                                              nlohmann_json::nlohmann_json swimbench_flags)

add_executable(swimbench-imaging src/cli/imaging_main.cpp)
target_link_libraries(swimbench-imaging PRIVATE swimbench::cli_imaging swimbench_flags)
set_target_properties(swimbench-imaging PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# --as-needed: a shared library none of swimbench's own code calls is not loaded at start (the
# test `lean_command_line` checks that the image I/O modules stay out).
add_executable(swimbench src/cli/main.cpp)
target_link_libraries(swimbench PRIVATE swimbench::cli swimbench_flags)
target_link_options(swimbench PRIVATE -Wl,--as-needed)
set_target_properties(swimbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_dependencies(swimbench swimbench-imaging)  # one is no use without the other
install(TARGETS swimbench swimbench-imaging RUNTIME DESTINATION bin)
