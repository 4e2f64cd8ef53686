set(SWIMBENCH_TEST_LIBS swimbench::drivers)
swimbench_test(drivers_unit_tests unit
  frame_codec_test.cpp node_controller_test.cpp actuator_client_test.cpp)
swimbench_test(drivers_dbc_tests unit dbc_test.cpp)
target_compile_definitions(drivers_dbc_tests PRIVATE SWIMBENCH_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
