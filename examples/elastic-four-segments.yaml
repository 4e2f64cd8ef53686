# An elastic robot at low Re with four soft segment actuators (each bends one quarter of the
# body), stiffer than elastic-plant.yaml (Sp about 4 at 1 Hz), with a 20 ms dead time and more
# backlash: a plant the model does not contain (docs/physics.md).
# Stiffness: E = 2.5 MPa (a stiffer silicone, Sylgard-184-like at a low cure) over the 12 mm
# radius section, I = pi a^4 / 4: B = 0.041 N m^2. Liquid as elastic-plant.yaml (97 Pa s).
seed: 21
body:
  model: elastic
  length: 0.3
  max_half_width: 0.012
  segments: 48
  stiffness: 0.041
  damping: 6.5e-4        # loss tangent 0.1 at 1 Hz
  mass_per_length: 0.48
  time_step: 0.001
fluid:
  re: low
  viscosity: 97
actuators:
  count: 4
  shapes: segments
  footprints: [[0.0, 0.25], [0.25, 0.5], [0.5, 0.75], [0.75, 1.0]]
  amplitude: 9.0
  time_constant: 0.04
  gain: [0.9, 1.1, 1.0, 0.85]
  saturation: 1.2
  dead_band: 0.02
  dead_time: 0.020
  hysteresis: 0.05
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
  distortion: [-0.08, 0.02, 0.0, 0.0, 0.0]
  keystone: 0.02
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05
