# The elastic plant of elastic-plant.yaml (the same body, actuators, water and lens) seen by a
# camera over a real tank: every artefact of the camera section (README, "The tank's artefacts")
# is on. A stress case for the tracker; the closed loop on it: swimbench run
# examples/elastic-tank-demo.yaml --out DIR.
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
  noise: 6
  pixels_per_metre: 533
  distortion: [-0.1, 0.03, 0.0, 0.0, 0.0]
  keystone: 0.03
  # What a real tank adds (README, "The tank's artefacts"): light rippling on the floor, uneven lamps, a lamp's
  # reflection sweeping across the water, bubbles, the pneumatic tether, a duller body, blur.
  caustics: 20
  uneven_lighting: 15
  glare:
    - {centre: [0.25, 0.15], sweep: [0.2, 0.1], period: 7, radius: 0.05, level: 80}
  bubbles: 10
  tether: true
  tether_attach: 0.85
  tether_anchor: [0.0, 2.0]
  contrast: 0.7
  motion_blur: 0.3
tank:
  x_min: -0.6
  x_max: 0.6
  y_min: -0.4
  y_max: 0.4
  wall_margin: 0.05
