# The simulated plant (swimbench plant --config examples/plant.yaml): a 0.3 m soft robot with two
# actuators that each bend the body like one serpenoid mode, in water that is a little different
# from the optimiser's (drag ratio 2.3 instead of 2), with imperfect actuators.
seed: 1
body:
  length: 0.3            # metres
  max_half_width: 0.012  # metres
  segments: 60
fluid:
  re: low                # low | high
  drag_ratio: 2.3
  slenderness: 100
actuators:
  count: 2
  shapes: serpenoid      # serpenoid (count 2) | segments (count smooth bumps along the body)
  # footprints: [[0.0, 0.3], [0.35, 0.65], [0.7, 1.0]]  # segments only: [start, end] each, tail 0
  # profile: cosine      # with footprints: cosine (a raised-cosine bump) | flat (ramps over a fifth)
  amplitude: 6.5         # curvature per unit state, 1/L
  time_constant: 0.08    # seconds
  gain: [0.92, 1.05]     # one number or one per actuator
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
  noise: 4               # grey levels
  pixels_per_metre: 533
  distortion: [-0.1, 0.03, 0.0, 0.0, 0.0]  # k1 k2 p1 p2 k3 (OpenCV's order); omit for none
  keystone: 0.03         # the tilt: the far (top) edge this fraction of the width shorter each end
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05      # PLANT_TRUTH.near_wall when the body is closer than this
