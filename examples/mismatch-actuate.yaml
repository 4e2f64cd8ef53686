# The actuate node for the demo's robot (examples/mismatch-plant.yaml) as the lab models it: four
# segment actuators at their nominal amplitude and unit gain (the plant's real ones differ).
controller:
  node_id: 1
  fd: false
rate_hz: 200
actuators:
  count: 4
  shapes: segments
  amplitude: 9.0
  gain: 1.0
envelope:
  min: -1.0
  max: 1.0
  max_step: 0.05
recovery: restart
command_timeout_ms: 500
