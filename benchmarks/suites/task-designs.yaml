# Which designer designs the better sliding surface for the task (issue 23 item 6): the paper's GA,
# random search and the ten best designers of results/suites/default (by median: COBYLA, SBPLX,
# PSO, xNES, BOBYQA, MLSL-LDS, compass, CMA-ES, SGA, Ceres), on the problems of
# benchmarks/suites/controllers.yaml that both ISM controllers share: the switching gains K_1..6
# on the full 10 s tracking-chattering task, the weights fixed at the task-space ISMC's terms at
# its reference gains (one scale for both controllers), the hybrid in its wide box. Local
# designers start from a point drawn by the seed (random_start in the scenario). Every best
# design is also evaluated on held-out instances no designer saw: another amplitude and phase,
# a heavier plant with friction, sensor noise, a step-and-hold manoeuvre, a random trajectory and
# two plants drawn from the uncertainty set. 10 seeds, 420 evaluations: 240 runs, about 3 hours on
# 2 cores of AVX2 as two shards (the local designers evaluate one point at a time); it resumes:
#   ismc bench suite --suite benchmarks/suites/task-designs.yaml --out results/suites/task-designs --shard 1/2 --threads 1 &
#   ismc bench suite --suite benchmarks/suites/task-designs.yaml --out results/suites/task-designs --shard 2/2 --threads 1
name: task-designs
budget: 420
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
threads: 1
histories: gzip
designers: [ga, random, "nlopt:LN_COBYLA", "nlopt:LN_SBPLX", "pagmo:pso", "pagmo:xnes",
            "nlopt:LN_BOBYQA", "nlopt:G_MLSL_LDS", compass, "pagmo:cmaes", "pagmo:sga", ceres]
problems:
  - name: task-ismc
    scenario: ../../experiments/scenarios/tracking-chattering.yaml
    set: ["trajectory.duration=10",
          "fitness.reference={controller: task-ismc}",
          "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]"]
    held_out: &held_out
      - {name: smaller-phase, set: ["trajectory.scale=0.8", "trajectory.phase=0.7"]}
      - {name: heavy, set: ["perturbation.platform_mass_factor=1.4", "perturbation.friction.viscous=60"]}
      - {name: noisy, set: ["measurement.length_noise=1.0e-6", "measurement.seed=11"]}
      - {name: steps, set: ["trajectory.kind=step-hold"]}
      - {name: random-7, set: ["trajectory.kind=random", "trajectory.seed=7"]}
      - {name: plant-3, draw: {seed: 3}}
      - {name: plant-4, draw: {seed: 4}}
  - name: hybrid-ismc-wide
    scenario: ../../experiments/scenarios/tracking-chattering.yaml
    set: ["trajectory.duration=10", "controller=hybrid-ismc",
          "controllers.hybrid-ismc={C1: [0, 0, 0, 0, 0, 0]}",
          "fitness.reference={controller: task-ismc}",
          "design.space=[{name: K_1, lower: 500, upper: 500000}, {name: K_2, lower: 500, upper: 500000}, {name: K_3, lower: 500, upper: 500000}, {name: K_4, lower: 500, upper: 500000}, {name: K_5, lower: 500, upper: 500000}, {name: K_6, lower: 500, upper: 500000}]"]
    held_out: *held_out
