# The actuate node for examples/elastic-tapered.yaml as the lab models that robot: 3 segments
# actuators at the lab's nominal amplitude (9.0 1/L per unit setpoint) with unit gain. What the
# plant really does with a setpoint (its gains, lag, dead time, backlash, stiffness and water) is
# for the closed loop to find out.
controller:
  node_id: 1
  fd: false
rate_hz: 200
actuators:
  count: 3
  shapes: segments
  amplitude: 9.0
  gain: 1.0
envelope:
  min: -1.0
  max: 1.0
  max_step: 0.05
recovery: restart
command_timeout_ms: 500
