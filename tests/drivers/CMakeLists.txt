set(SWIMBENCH_TEST_LIBS swimbench::drivers)
swimbench_test(drivers_unit_tests unit
  frame_codec_test.cpp node_controller_test.cpp actuator_client_test.cpp lateness_stats_test.cpp)
swimbench_test(drivers_dbc_tests unit dbc_test.cpp)
target_compile_definitions(drivers_dbc_tests PRIVATE SWIMBENCH_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

# The program the multi-process and kernel tests run. Linked statically (outside sanitizer
# builds) so that it runs in the VM's busybox initramfs without libraries.
add_executable(can_probe can_probe.cpp)
target_link_libraries(can_probe PRIVATE swimbench::drivers swimbench_flags)
if(NOT SWIMBENCH_SANITIZE)
  target_link_options(can_probe PRIVATE -static)
endif()

swimbench_test(drivers_udp_tests integration udp_transport_test.cpp)
add_test(NAME drivers_udp_loop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/udp_loop_test.sh
                                       $<TARGET_FILE:can_probe>)
set_tests_properties(drivers_udp_loop PROPERTIES LABELS integration TIMEOUT 60 RUN_SERIAL TRUE)

# The real SocketCAN path, in Debian's stock kernel under qemu (see kernel/run_kernel_tests.sh).
# Needs the static can_probe, so not in sanitizer builds.
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME drivers_kernel_vcan
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernel/run_kernel_tests.sh $<TARGET_FILE:can_probe>)
  set_tests_properties(drivers_kernel_vcan PROPERTIES LABELS kernel TIMEOUT 180 RUN_SERIAL TRUE)
endif()

# libFuzzer targets for every decoder, 20 s each. They bring their own ASan + UBSan (clang), so
# they run once, in the non-sanitizer build.
if(NOT SWIMBENCH_SANITIZE)
  add_test(NAME drivers_fuzz
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzzers.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzzers.list 20 ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set_tests_properties(drivers_fuzz PROPERTIES LABELS slow TIMEOUT 300)
endif()
