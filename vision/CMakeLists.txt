# Camera calibration, the frame renderer, and body-curve tracking (OpenCV).
add_library(swimbench_vision STATIC
  src/aruco_compat.cpp
  src/board_calibration.cpp
  src/calibration_views.cpp
  src/body_curve.cpp
  src/body_tracker.cpp
  src/camera_calibration.cpp
  src/cycle_analysis.cpp
  src/frame_renderer.cpp
  src/frame_source.cpp
  src/synthetic_swimmer.cpp
  src/track_output.cpp
)
add_library(swimbench::vision ALIAS swimbench_vision)
target_include_directories(swimbench_vision PUBLIC include)
target_link_libraries(swimbench_vision PUBLIC swimbench_opencv_vision PRIVATE nlohmann_json::nlohmann_json swimbench_flags)
