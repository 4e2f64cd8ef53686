# An elastic soft robot at low Reynolds number (swimbench plant --config examples/elastic-plant.yaml):
# a 0.3 m cast-silicone body, 24 mm thick, bent by two actuators that each drive a preferred
# curvature like one serpenoid mode, in a tank of very viscous silicone oil. Its shape is not the
# one commanded: at 1 Hz the sperm number Sp = L (zeta_n omega / B)^(1/4) is about 6, so the body
# visibly lags and flattens its wave towards the tail (docs/physics.md has the numbers).
#
# Where the numbers come from:
# - stiffness B = E I: a solid silicone cylinder of radius a = 12 mm (I = pi a^4 / 4 = 1.63e-8 m^4)
#   of modulus E = 0.82 MPa (Smooth-On Dragon Skin class silicones: 0.3 to 1 MPa) gives
#   0.0133 N m^2;
# - damping eta = tan(delta) B / omega with a loss tangent of 0.1 at 1 Hz (filled silicone
#   rubbers: 0.05 to 0.2): 2.1e-4 N m^2 s;
# - the liquid: silicone oil of 100 000 cSt (dynamic viscosity about 97 Pa s, density 970
#   kg/m^3, a catalogue grade); resistive-force drag zeta_n = 4 pi mu / (ln(L/a) + 1/2) = 328
#   N s/m^2 and zeta_t = 2 pi mu / (ln(L/a) - 1/2) = 224 N s/m^2 (ratio 1.46, not the model's 2);
# - Reynolds number rho U L / mu with U about 0.03 m/s: about 0.09.
seed: 11
body:
  model: elastic
  length: 0.3            # metres
  max_half_width: 0.012  # metres (the camera draws it; the drag's slenderness uses it)
  segments: 60
  stiffness: 0.0133      # N m^2 (one number, or a profile from tail to head)
  damping: 2.1e-4        # N m^2 s (Kelvin-Voigt)
  mass_per_length: 0.37  # kg/m: silicone of density 1070 kg/m^3 over pi a^2
  time_step: 0.001       # s (at most 2 damping / stiffness = 0.032 s)
fluid:
  re: low
  viscosity: 97          # Pa s; drag coefficients from it unless normal_drag/tangential_drag given
actuators:
  count: 2
  shapes: serpenoid
  amplitude: 6.5         # preferred curvature per unit state, 1/L
  time_constant: 0.06    # seconds (pneumatic chambers through 1 m of 4 mm tubing)
  gain: [0.95, 1.05]
  saturation: 1.2
  dead_band: 0.02
  dead_time: 0.012       # seconds (valve opening and the pressure wave along the tubing)
  hysteresis: 0.03       # backlash width, state units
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
