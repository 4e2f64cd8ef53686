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

# Debian 12 ships OpenCV's CMake config only with the full libopencv-dev; the figures need just
# core, imgproc and imgcodecs, so find those three directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATHS /usr/include/opencv4 REQUIRED)
foreach(component core imgproc imgcodecs)
  find_library(OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
  list(APPEND OPENCV_DRAW_LIBRARIES ${OPENCV_${component}_LIBRARY})
endforeach()
add_library(swimbench_opencv_draw INTERFACE)
target_include_directories(swimbench_opencv_draw SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(swimbench_opencv_draw INTERFACE ${OPENCV_DRAW_LIBRARIES})
# Vision needs more: calibration (calib3d, aruco from contrib), cameras and video files (videoio),
# the --show window (highgui).
foreach(component calib3d aruco videoio highgui)
  find_library(OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
  list(APPEND OPENCV_VISION_LIBRARIES ${OPENCV_${component}_LIBRARY})
endforeach()
add_library(swimbench_opencv_vision INTERFACE)
target_link_libraries(swimbench_opencv_vision INTERFACE swimbench_opencv_draw ${OPENCV_VISION_LIBRARIES})

set(SWIMBENCH_EXAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/examples")

add_subdirectory(optimizer)
add_subdirectory(drivers)
add_subdirectory(vision)
add_subdirectory(bench)

if(SWIMBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Programs that measure speed (Google Benchmark); never run as tests.
if(SWIMBENCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
