# The demo's simulated robot, deliberately unlike the optimiser's model of it: four soft actuators
# that each bend one quarter of the body (not the smooth modes of the model's optimum), with gains
# off by up to 20 %, a 50 ms lag, and water whose drag ratio is 1.6 where the model assumes 2.
seed: 7
body:
  length: 0.3
  max_half_width: 0.012
  segments: 60
fluid:
  re: low
  drag_ratio: 1.6
  slenderness: 100
actuators:
  count: 4
  shapes: segments
  amplitude: 9.0         # curvature per unit state at the middle of its segment, 1/L
  time_constant: 0.05
  gain: [0.8, 1.2, 0.85, 1.15]
  saturation: 1.2
  dead_band: 0.02
controller:
  node_id: 1
  fd: false
  watchdog_ms: 150
camera:
  width: 640
  height: 480
  fps: 60
  noise: 4
  pixels_per_metre: 533
  distortion: [-0.1, 0.03, 0.0, 0.0, 0.0]
  keystone: 0.03
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05
