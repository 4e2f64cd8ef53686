# The simulated set: swimbench launch examples/sim.launch.yaml
# (LCM needs a multicast route: `ip route add 224.0.0.0/4 dev lo`, or run it inside
# `unshare -n` with loopback up; see docs/lcm-channels.md.)
# The plant writes its camera's calibration; the tracker starts once it is there.
nodes:
  - name: plant
    command: [swimbench, plant, --can, "udp:127.0.0.1:29101@29100", --config, examples/plant.yaml,
              --write-calibration, /tmp/swimbench-sim-calibration.yaml]
    restart: true
  - name: actuate
    command: [swimbench, actuate, --can, "udp:127.0.0.1:29100@29101", --config, examples/actuate.yaml]
    restart: true
  - name: track
    command: [swimbench, track, "lcm:CAMERA", --calib, /tmp/swimbench-sim-calibration.yaml,
              --publish, BODY_STATE, --out, /dev/null]
    restart: true
    delay: 0.5
