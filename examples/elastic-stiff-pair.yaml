# A stiff elastic robot at low Re with two soft segment actuators (each bends one half of the
# body), no dead time (valves at the body) but wide backlash, in the silicone oil of
# elastic-plant.yaml. At 1 Hz the sperm number is about 3.5: the body follows its actuators more
# closely than elastic-plant.yaml, but each actuator's bending spills over into the other half.
# Where the numbers come from:
# - stiffness: Sp = L (zeta_n omega / B)^(1/4) = 3.5 with zeta_n = 328 N s/m^2 (97 Pa s, L/a = 25)
#   gives B = 0.111 N m^2; over the 12 mm radius section (I = 1.63e-8 m^4) that is E = 6.8 MPa,
#   a cast polyurethane rubber of Shore 60A class;
# - damping: loss tangent 0.1 at 1 Hz, eta = 0.1 B / omega = 1.77e-3 N m^2 s;
# - mass per length: density 1100 kg/m^3 over pi a^2, 0.50 kg/m.
seed: 41
body:
  model: elastic
  length: 0.3
  max_half_width: 0.012
  segments: 40
  stiffness: 0.111
  damping: 1.77e-3
  mass_per_length: 0.50
  time_step: 0.001
fluid:
  re: low
  viscosity: 97
actuators:
  count: 2
  shapes: segments
  footprints: [[0.0, 0.55], [0.45, 1.0]]
  amplitude: 10.0
  time_constant: 0.03
  gain: [1.05, 0.9]
  saturation: 1.2
  dead_band: 0.03
  dead_time: 0.0
  hysteresis: 0.06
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
  distortion: [-0.06, 0.015, 0.0, 0.0, 0.0]
  keystone: 0.015
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05
