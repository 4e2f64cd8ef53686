# An elastic soft robot in water (swimbench plant --config examples/elastic-plant-high-re.yaml):
# the same 0.3 m body shape, softer, neutrally buoyant, driven at about 1 Hz. The water's loads
# are inertial: added mass normal to the body, quadratic drag, and Lighthill's trailing-edge
# force; Reynolds number rho U L / mu with U about 0.05 m/s: about 15 000.
#
# Where the numbers come from:
# - stiffness 0.006 N m^2 (E = 0.37 MPa over the same cross-section: Ecoflex 00-50 class
#   silicone): the first free-free bending mode in water, omega_1 = (4.730 / L)^2 sqrt(B / (m +
#   m_a)), rings at about 3 times the gait frequency, so the body bends with the water;
# - damping 6e-5 N m^2 s: about 0.1 of critical on that mode;
# - added mass rho pi a^2 (a circular section; flattened eel robots have more: raise
#   added_mass_coefficient), normal drag coefficient 1.0 (a cylinder in cross-flow at these
#   Reynolds numbers), tangential (skin friction) 0.01 (0.074 Re^-0.2 at Re = 15 000).
seed: 12
body:
  model: elastic
  length: 0.3
  max_half_width: 0.012
  segments: 60
  stiffness: 0.006
  damping: 6.0e-5
  mass_per_length: 0.452 # kg/m: neutrally buoyant (1000 kg/m^3 over pi a^2)
  time_step: 0.001       # s (at most 2 damping / stiffness = 0.02 s)
fluid:
  re: high
  density: 1000                      # kg/m^3
  added_mass_coefficient: 1.0        # m_a = C_a rho pi a^2
  normal_drag_coefficient: 1.0       # c_n = 1/2 rho C_n (2 a)
  tangential_drag_coefficient: 0.01  # c_t = 1/2 rho C_t (2 pi a)
  trailing_edge: true
actuators:
  count: 2
  shapes: serpenoid
  amplitude: 6.5
  time_constant: 0.05
  gain: [1.0, 0.9]
  saturation: 1.2
  dead_band: 0.02
  dead_time: 0.008
  hysteresis: 0.02
controller:
  node_id: 1
  fd: false
  watchdog_ms: 150
camera:                  # over a water tank of 3 m x 1.5 m (a body at 0.1 m/s crosses 1 m in 10 s)
  width: 1280
  height: 640
  fps: 60
  noise: 4
  pixels_per_metre: 400
  distortion: [-0.1, 0.03, 0.0, 0.0, 0.0]
  keystone: 0.03
tank:
  x_min: -1.5
  x_max: 1.5
  y_min: -0.75
  y_max: 0.75
  wall_margin: 0.05
