# The main job's closed-loop experiment (swimbench demo; or swimbench run examples/demo.yaml
# --out DIR): the two-mode model optimum at low Re on a robot the model gets wrong.
plant: mismatch-plant.yaml
actuate: mismatch-actuate.yaml  # the lab's model of the robot: the actuate node's configuration
gait: two_mode_low_re.json   # swimbench optimize --swimmer modes:2 --re low --out ...
period_s: 1.0
trials: 20                   # the budget: open loop, identification, re-optimisation, measured steps
measure_cycles: 3
identify: true
grade: true                  # also measure the plant's own optimum (optimize --plant-config)
