# The actuate node for examples/elastic-stiff-pair.yaml as the lab models that robot: two
# segment actuators, each bending its own half at the nominal amplitude with unit gain. The
# plant's real footprints overlap, its gains differ and its stiffness spreads the bending.
controller:
  node_id: 1
  fd: false
rate_hz: 200
actuators:
  count: 2
  shapes: segments
  amplitude: 9.0
  gain: 1.0
envelope:
  min: -1.0
  max: 1.0
  max_step: 0.05
recovery: restart
command_timeout_ms: 500
