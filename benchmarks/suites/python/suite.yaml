# Designers from the Python world beside the GA, CMA-ES and PSO (docs/python.md): SciPy's
# differential_evolution and Optuna's TPE and CMA-ES samplers, written on ismc's Python designer
# interface, 10 seeds, the paper's budget of 420 evaluations, on the paper problem (the paper
# scenario and fitness, 10 s) and the interior tracking-chattering problem (K_1..6 in
# [500, 50000], 0.5 s, as in benchmarks/suites/interior.yaml). The Python designers are registered
# by the driver, which runs the suite in its process (ismc.run_suite); it resumes:
#   PYTHONPATH=build/release/python python3 benchmarks/suites/python/run.py --out results/suites/python
# The C++ designers' paper runs are the default suite's problem, budget, seeds and threads again:
# results/suites/python/README.md checks that they give the default suite's best designs.
name: python
budget: 420
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
threads: 2
designers: [ga, "pagmo:cmaes", "pagmo:pso", scipy_de, optuna_tpe, optuna_cmaes]
problems:
  - {name: paper, scenario: ../../../experiments/scenarios/paper.yaml}
  - {name: tracking-chattering, scenario: ../../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=0.5",
           "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]"]}
