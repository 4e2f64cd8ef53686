set(SWIMBENCH_TEST_LIBS swimbench::optimizer)
swimbench_test(optimizer_unit_tests unit
  se2_test.cpp
  cubic_spline_test.cpp
  shape_mode_test.cpp
  swimmer_model_test.cpp
  derivative_test.cpp
  gait_file_test.cpp
  evaluation_refusal_test.cpp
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

# libFuzzer: gait file -> reader -> evaluation, 20 s (clang, its own ASan + UBSan: once, in the
# non-sanitizer build). A longer run:
#   tests/fuzz/run_fuzzers.sh tests/optimizer/fuzz/fuzzers.list 600 DIR
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME optimizer_fuzz
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzzers.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzzers.list 20 ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set_tests_properties(optimizer_fuzz PROPERTIES LABELS slow TIMEOUT 600)
endif()
