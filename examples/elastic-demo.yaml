# A closed-loop experiment on the elastic plant (swimbench run examples/elastic-demo.yaml --out
# DIR, or swimbench demo --config examples/elastic-demo.yaml): the two-mode model optimum at low Re
# on a soft body whose wave lags and flattens (sperm number about 6 at 1 Hz).
plant: elastic-plant.yaml
actuate: elastic-plant-actuate.yaml
gait: two_mode_low_re.json
period_s: 1.0
trials: 12
measure_cycles: 3
identify: true
grade: true
