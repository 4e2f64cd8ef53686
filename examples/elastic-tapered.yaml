# An elastic robot at low Re whose body tapers: stiff at the head, soft at the tail (a bending
# stiffness profile from 0.004 to 0.03 N m^2, tail to head: Sp from about 8 down to 5 at 1 Hz),
# three segment actuators, a 30 ms dead time (long tubing) and backlash. Liquid as
# elastic-plant.yaml (97 Pa s).
seed: 31
body:
  model: elastic
  length: 0.3
  max_half_width: 0.012
  segments: 60
  stiffness: [0.004, 0.012, 0.03]
  damping: [6.0e-5, 1.8e-4, 4.5e-4]
  mass_per_length: 0.37
  time_step: 0.001
fluid:
  re: low
  viscosity: 97
actuators:
  count: 3
  shapes: segments
  amplitude: 9.0
  time_constant: 0.06
  gain: [1.1, 0.95, 0.9]
  saturation: 1.2
  dead_band: 0.02
  dead_time: 0.030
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
  distortion: [-0.1, 0.03, 0.0, 0.0, 0.0]
  keystone: 0.03
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05
