set(SWIMBENCH_TEST_LIBS swimbench::optimizer)
swimbench_test(optimizer_unit_tests unit
  se2_test.cpp
  cubic_spline_test.cpp
  shape_mode_test.cpp
  swimmer_model_test.cpp
  derivative_test.cpp
  gait_file_test.cpp
)
swimbench_test(optimizer_physics_tests integration
  anchor_values_test.cpp
  convergence_test.cpp
  symmetry_test.cpp
  small_gait_test.cpp
  physics_residual_test.cpp
  parametrisation_test.cpp
  measured_cost_test.cpp
)
swimbench_test(optimizer_gradient_tests integration gradient_test.cpp)
# Whole searches, seconds each: `ctest -LE slow` skips them for a quick local run.
swimbench_test(optimizer_search_tests slow co_optimizer_test.cpp)
