set(SWIMBENCH_TEST_LIBS swimbench_cli)
swimbench_test(cli_tests integration cli_test.cpp)
add_dependencies(cli_tests swimbench)
