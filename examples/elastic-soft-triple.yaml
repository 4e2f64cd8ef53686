# A soft elastic robot at low Re with three overlapping actuators, a 15 ms dead time and
# backlash, in the silicone oil of elastic-plant.yaml. At 1 Hz the sperm number is about 7.5:
# the bending each actuator makes dies out within a fraction of the body, and the tail lags far
# behind the head.
# Where the numbers come from:
# - stiffness: Sp = 7.5 with zeta_n = 328 N s/m^2 (97 Pa s, L/a = 25) gives B = 5.3e-3 N m^2;
#   over the 12 mm radius section that is E = 0.32 MPa, a soft platinum-cure silicone;
# - damping: loss tangent 0.1 at 1 Hz, eta = 8.4e-5 N m^2 s;
# - mass per length: density 1070 kg/m^3 over pi a^2, 0.48 kg/m.
seed: 51
body:
  model: elastic
  length: 0.3
  max_half_width: 0.012
  segments: 60
  stiffness: 5.3e-3
  damping: 8.4e-5
  mass_per_length: 0.48
  time_step: 0.001
fluid:
  re: low
  viscosity: 97
actuators:
  count: 3
  shapes: segments
  footprints: [[0.0, 0.45], [0.3, 0.75], [0.6, 1.0]]
  amplitude: 9.0
  time_constant: 0.08
  gain: [1.0, 0.8, 1.15]
  saturation: 1.2
  dead_band: 0.02
  dead_time: 0.015
  hysteresis: 0.04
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
  distortion: [-0.12, 0.04, 0.0, 0.0, 0.0]
  keystone: 0.025
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05
