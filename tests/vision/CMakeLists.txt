set(SWIMBENCH_TEST_LIBS swimbench::vision)
swimbench_test(vision_unit_tests unit body_curve_test.cpp calibration_test.cpp)
swimbench_test(vision_tracking_tests integration body_tracker_test.cpp)
