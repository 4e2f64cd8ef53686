# The closed loop of elastic-demo.yaml on the same robot seen through a real tank's artefacts
# (elastic-plant-tank.yaml: caustics, glare, bubbles, a tether, low contrast, blur).
plant: elastic-plant-tank.yaml
actuate: elastic-plant-actuate.yaml
gait: two_mode_low_re.json
period_s: 1.0
trials: 12
measure_cycles: 3
identify: true
grade: true
