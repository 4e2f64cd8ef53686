# The actuate node for examples/elastic-four-segments.yaml as the lab models that robot: four
# segment actuators at their nominal amplitude and unit gain, with the lab's own (smoother,
# overlapping) bending shapes; the plant's real footprints, gains, dead time and stiffness differ.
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
