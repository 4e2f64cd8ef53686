# The bench: for now the command line over the model; trials, nodes and the simulated plant
# come with their issues (see README.md in this folder).
add_library(swimbench_cli STATIC
  src/cli/calibrate_command.cpp
  src/cli/can_command.cpp
  src/cli/evaluate_command.cpp
  src/cli/examples_command.cpp
  src/cli/report_format.cpp
  src/cli/optimize_command.cpp
  src/cli/optimize_support.cpp
  src/cli/reproduce_command.cpp
  src/cli/track_command.cpp
  src/figures/paper_figures.cpp
)
target_include_directories(swimbench_cli PUBLIC include)
target_compile_definitions(swimbench_cli PRIVATE SWIMBENCH_EXAMPLES_DIR="${SWIMBENCH_EXAMPLES_DIR}"
                                                 SWIMBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(swimbench_cli PUBLIC swimbench::optimizer swimbench::drivers swimbench::vision CLI11::CLI11
                                    PRIVATE swimbench_flags swimbench_opencv_draw)

# The simulated plant: robot-side controller (drivers/), actuator dynamics, the swimming body.
add_library(swimbench_plant STATIC
  src/plant/actuator_dynamics.cpp
  src/plant/simulated_plant.cpp
  src/plant/swimming_body.cpp
)
target_include_directories(swimbench_plant PUBLIC include)
target_link_libraries(swimbench_plant PUBLIC swimbench::optimizer swimbench::drivers swimbench::vision
                                      PRIVATE swimbench_flags)

add_executable(swimbench src/cli/main.cpp)
target_compile_definitions(swimbench PRIVATE SWIMBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(swimbench PRIVATE swimbench_cli swimbench_flags)
set_target_properties(swimbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
