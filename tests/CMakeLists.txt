find_package(GTest REQUIRED)
include(GoogleTest)
set(SWIMBENCH_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Labels: unit (fast, per library), integration (several parts or the CLI), kernel (needs a
# booted Linux kernel under qemu), slow (long-running: fuzzing, long soaks).
function(swimbench_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main swimbench_flags ${SWIMBENCH_TEST_LIBS})
  target_compile_definitions(${name} PRIVATE SWIMBENCH_EXAMPLES_DIR="${SWIMBENCH_EXAMPLES_DIR}"
                                             SWIMBENCH_BINARY="$<TARGET_FILE:swimbench>"
                                             SWIMBENCH_TEST_DATA="${SWIMBENCH_TEST_DATA_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(optimizer)
add_subdirectory(drivers)
add_subdirectory(vision)
add_subdirectory(bench)
if(TARGET swimbench_python)
  add_subdirectory(python)
endif()

# The code follows .clang-format (checked, not rewritten).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE SWIMBENCH_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/optimizer/*.cpp ${PROJECT_SOURCE_DIR}/optimizer/*.hpp
       ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.hpp
       ${PROJECT_SOURCE_DIR}/drivers/*.cpp ${PROJECT_SOURCE_DIR}/drivers/*.hpp
       ${PROJECT_SOURCE_DIR}/vision/*.cpp ${PROJECT_SOURCE_DIR}/vision/*.hpp
       ${PROJECT_SOURCE_DIR}/python/*.cpp ${PROJECT_SOURCE_DIR}/python/*.hpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
       ${PROJECT_SOURCE_DIR}/benchmarks/*.cpp)
  add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${SWIMBENCH_SOURCES})
  set_tests_properties(clang_format PROPERTIES LABELS unit)
endif()
