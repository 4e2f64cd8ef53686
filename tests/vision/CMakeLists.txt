set(SWIMBENCH_TEST_LIBS swimbench::vision_io)
swimbench_test(vision_unit_tests unit body_curve_test.cpp calibration_test.cpp track_input_test.cpp
               track_summary_test.cpp)
swimbench_test(vision_calibration_tests integration board_calibration_test.cpp calibration_views_test.cpp)
swimbench_test(vision_tracking_tests integration body_tracker_test.cpp)
swimbench_test(vision_tank_tests integration tank_artefacts_test.cpp)

# Live V4L2 capture in Debian's stock kernel under qemu with the vivid virtual camera (see
# v4l2/run_v4l2_test.sh). The probe and swimbench run from this machine's root over 9p; not in
# sanitizer builds (the VM is slow enough without).
add_executable(v4l2_probe v4l2/v4l2_probe.cpp)
target_link_libraries(v4l2_probe PRIVATE swimbench::vision_io swimbench_flags)
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME vision_v4l2_camera_vm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/v4l2/run_v4l2_test.sh $<TARGET_FILE:v4l2_probe>
                   $<TARGET_FILE:swimbench>)
  set_tests_properties(vision_v4l2_camera_vm PROPERTIES LABELS kernel TIMEOUT 320 RUN_SERIAL TRUE)
endif()
