# Fronts benchmarked (docs/suites.md#fronts): both ISM controllers designed by NSGA-II on the full
# 10 s task, the true tracking error (deviation, m s) against the chattering of the switching
# forces (TV of u1, N), each controller in its box of benchmarks/suites/controllers.yaml (K a task
# wrench for the task-space ISMC, a leg force for the hybrid), 10 seeds, 1680 evaluations: the
# hypervolume tables are at a quarter (420, the scalar suites' budget), a half and all of it.
# Both problems are normalised by one fixed ideal and nadir, so their hypervolumes compare; the
# nadir is results/fronts/controllers' reference point, far beyond both controllers' reference
# designs. About 45 minutes on 2 cores; it resumes:
#   ismc bench suite --suite benchmarks/suites/fronts.yaml --out results/suites/fronts
name: fronts
budget: 1680
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
threads: 2
designers: ["pagmo_mo:nsga2"]
problems:
  - {name: task-ismc, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=10", "fitness.reference={controller: task-ismc}",
           "fitness.objectives=[{name: deviation, reference: 0.001}, {name: chattering, reference: 10000000}]",
           "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]"],
     front: {ideal: [0, 0], nadir: [1.0e-3, 1.0e7]}}
  - {name: hybrid-ismc, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=10", "fitness.reference={controller: task-ismc}",
           "fitness.objectives=[{name: deviation, reference: 0.001}, {name: chattering, reference: 10000000}]",
           "controller=hybrid-ismc", "controllers.hybrid-ismc={C1: [0, 0, 0, 0, 0, 0]}",
           "design.space=[{name: K_1, lower: 500, upper: 500000}, {name: K_2, lower: 500, upper: 500000}, {name: K_3, lower: 500, upper: 500000}, {name: K_4, lower: 500, upper: 500000}, {name: K_5, lower: 500, upper: 500000}, {name: K_6, lower: 500, upper: 500000}]"],
     front: {ideal: [0, 0], nadir: [1.0e-3, 1.0e7]}}
