# CAN frames, transports (SocketCAN, cannelloni UDP), the actuator protocol, the host client and
# the robot-side controller. Plain C++ and libc only, so the kernel tests can link it statically.
add_library(swimbench_drivers STATIC
  src/actuator_client.cpp
  src/actuator_envelope.cpp
  src/actuator_protocol.cpp
  src/bus_error.cpp
  src/can_frame.cpp
  src/can_transport.cpp
  src/cannelloni.cpp
  src/control_loops.cpp
  src/frame_description.cpp
  src/frame_text.cpp
  src/linux_can.cpp
  src/node_controller.cpp
  src/socketcan_transport.cpp
  src/udp_transport.cpp
)
add_library(swimbench::drivers ALIAS swimbench_drivers)
target_include_directories(swimbench_drivers PUBLIC include)
target_link_libraries(swimbench_drivers PRIVATE swimbench_flags)
