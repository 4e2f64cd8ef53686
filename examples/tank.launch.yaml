# The tank's set (docs/tank-guide.md): the overhead camera on CAMERA (JPEG), the tracker on its
# frames (BODY_STATE) and the actuate node on the robot's CAN bus. Edit the camera device, the
# calibration and background (tank-guide sections 2 to 4) and the actuate configuration to your
# rig, bring can0 up (section 6), then: swimbench launch examples/tank.launch.yaml
log_dir: logs
nodes:
  - name: camera
    command: [swimbench, camera, /dev/video0, --width, 640, --height, 480, --fps, 60,
              --jpeg, 80]
    restart: true
  - name: track
    command: [swimbench, track, "lcm:CAMERA", --calib, tank.yaml, --background, empty.png,
              --publish, BODY_STATE, --out, /dev/null]
    restart: true
    delay: 0.5
  - name: actuate
    command: [swimbench, actuate, --can, "socketcan:can0", --config, examples/actuate.yaml]
    restart: true
