cmake_minimum_required(VERSION 3.25)
project(swimbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWIMBENCH_WERROR "Treat compiler warnings as errors" OFF)
option(SWIMBENCH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SWIMBENCH_BUILD_TESTS "Build the tests" ON)
option(SWIMBENCH_BUILD_BENCHMARKS "Build the benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# One interface target carries the project's warning and sanitizer flags, so every
# library and test gets the same ones.
add_library(swimbench_flags INTERFACE)
target_compile_options(swimbench_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
if(SWIMBENCH_WERROR)
  target_compile_options(swimbench_flags INTERFACE -Werror)
endif()
if(SWIMBENCH_SANITIZE)
  target_compile_options(swimbench_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(swimbench_flags INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
find_package(Threads REQUIRED)
# LCM 1.3.1 (Debian 12) has no CMake config: pkg-config for the library, lcm-gen by hand.
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED IMPORTED_TARGET yaml-cpp)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)

# Debian 12 ships OpenCV's CMake config only with the full libopencv-dev, so the modules are
# found directly, in three groups by what they cost a process to load: drawing (core, imgproc),
# vision (calibration and ArUco from contrib) and image I/O (codecs, cameras and video files, the
# --show window), which alone brings about 250 shared libraries.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATHS /usr/include/opencv4 REQUIRED)
function(swimbench_opencv_group target)
  set(libs "")
  foreach(component ${ARGN})
    find_library(OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
    list(APPEND libs ${OPENCV_${component}_LIBRARY})
  endforeach()
  add_library(${target} INTERFACE)
  target_include_directories(${target} SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
  target_link_libraries(${target} INTERFACE ${libs})
endfunction()
swimbench_opencv_group(swimbench_opencv_draw core imgproc)
swimbench_opencv_group(swimbench_opencv_vision calib3d aruco)
target_link_libraries(swimbench_opencv_vision INTERFACE swimbench_opencv_draw)
swimbench_opencv_group(swimbench_opencv_io imgcodecs videoio highgui)
target_link_libraries(swimbench_opencv_io INTERFACE swimbench_opencv_draw)

set(SWIMBENCH_EXAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/examples")

add_subdirectory(optimizer)
add_subdirectory(drivers)
add_subdirectory(vision)
add_subdirectory(bench)
# The Python module; not in a sanitizer build (an ASan module loads only into an ASan process).
if(NOT SWIMBENCH_SANITIZE)
  add_subdirectory(python)
endif()

if(SWIMBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Programs that measure speed (Google Benchmark); never run as tests.
if(SWIMBENCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
