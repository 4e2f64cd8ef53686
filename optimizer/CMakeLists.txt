# The geometric swimming model (paper sections II-III) and, later, its co-optimisation.
add_library(swimbench_optimizer
  src/cubic_spline.cpp
  src/shape_mode.cpp
  src/gait.cpp
  src/swimmer_model.cpp
  src/swimmer_adjoint.cpp
  src/displacement.cpp
  src/cost.cpp
  src/evaluation.cpp
  src/gait_file.cpp
  src/design_variables.cpp
  src/self_collision.cpp
  src/swimmer_catalog.cpp
  src/co_optimizer.cpp
  src/curvature_field.cpp
  src/efficiency_gradient.cpp
  src/displacement_gradient_field.cpp
  src/measured_cost.cpp
  src/result_json.cpp
)
add_library(swimbench::optimizer ALIAS swimbench_optimizer)
# Position-independent: the Python module (python/) links it into a shared object.
set_target_properties(swimbench_optimizer PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(swimbench_optimizer PUBLIC include)
target_link_libraries(swimbench_optimizer
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE swimbench_flags PkgConfig::NLOPT Threads::Threads)
