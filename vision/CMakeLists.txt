# Camera calibration, the frame renderer, and body-curve tracking (OpenCV).
add_library(swimbench_vision STATIC
  src/aruco_compat.cpp
  src/board_calibration.cpp
  src/calibration_views.cpp
  src/body_curve.cpp
  src/body_tracker.cpp
  src/calibration_file.cpp
  src/camera_calibration.cpp
  src/cycle_analysis.cpp
  src/frame_renderer.cpp
  src/silhouette_checks.cpp
  src/washed_out_marker.cpp
  src/split_body.cpp
  src/midline_coverage.cpp src/tip_direction.cpp src/hidden_head.cpp src/backbone_shape.cpp
  src/synthetic_swimmer.cpp
  src/tank_artefacts.cpp
  src/track_input.cpp
  src/track_output.cpp
  src/track_summary.cpp
)
add_library(swimbench::vision ALIAS swimbench_vision)
target_include_directories(swimbench_vision PUBLIC include)
target_link_libraries(swimbench_vision PUBLIC swimbench_opencv_vision PRIVATE nlohmann_json::nlohmann_json
                                              PkgConfig::YAML_CPP swimbench_flags)

# Cameras, video files and image files: the codecs, video and window modules of OpenCV bring
# about 250 shared libraries (GDAL, FFmpeg, GStreamer, Qt), so only what reads or shows images
# links this part (docs/architecture.md, "Commands and their libraries").
add_library(swimbench_vision_io STATIC src/frame_source.cpp src/board_files.cpp src/image_codec.cpp)
add_library(swimbench::vision_io ALIAS swimbench_vision_io)
target_link_libraries(swimbench_vision_io PUBLIC swimbench::vision swimbench_opencv_io PRIVATE swimbench_flags)
