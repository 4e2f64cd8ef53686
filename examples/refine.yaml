# A closed-loop refinement on the simulated plant: swimbench run examples/refine.yaml --out DIR
# Paths are relative to this file.
plant: plant.yaml                    # the simulated robot (its mismatch with the model is the point)
gait: serpenoid_low_re_a6.5.json     # the open-loop gait (a `swimbench optimize` result, say)
period_s: 1.0
trials: 12                           # the budget, open-loop trial included
measure_cycles: 3
