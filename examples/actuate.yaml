# The actuate node (swimbench actuate --config examples/actuate.yaml): how the lab models its
# robot's actuators (the plant's real ones differ: examples/plant.yaml) and the safety envelope.
controller:
  node_id: 1
  fd: false
rate_hz: 200
actuators:
  count: 2
  shapes: serpenoid      # serpenoid (count 2) | segments
  amplitude: 6.5         # curvature per unit setpoint, 1/L
  gain: 1.0
envelope:
  min: -1.0              # normalised setpoint; must contain the safe value 0
  max: 1.0
  max_step: 0.05         # per control tick (200 Hz: full range in 0.2 s)
recovery: restart        # restart | manual
command_timeout_ms: 500  # a direct ACTUATOR_COMMAND is held at most this long
