# Both ISM controllers designed on one problem and one scale (issue 23 item 3): the full 10 s
# task of tracking-chattering (the true tracking error `deviation` against the chattering of the
# switching forces, total variation of u1), over the switching gains K_1..6 in [500, 50000] with
# C1 = 0 and phi = 1 for both controllers, the weights fixed by the problem at the task-space
# ISMC's terms at its reference gains (fitness.reference), so that one fitness value means the
# same tracking and chattering for either controller (the task-space reference scores exp(-2)).
# K is a task wrench for the task-space ISMC (N, N m) and a leg force for the hybrid (N).
# The paper's GA and random search (both evaluate whole batches on the lanes), 10 seeds, 420
# evaluations, every evaluation on the lock-step path (both controllers). About 25 minutes on 2
# cores of AVX2:
#   ismc bench suite --suite benchmarks/suites/controllers.yaml --out results/suites/controllers
name: controllers
budget: 420
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
threads: 2
designers: [ga, random]
problems:
  - {name: task-ismc, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=10",
           "fitness.reference={controller: task-ismc}",
           "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]"]}
  - {name: hybrid-ismc, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=10", "controller=hybrid-ismc",
           "controllers.hybrid-ismc={C1: [0, 0, 0, 0, 0, 0]}",
           "fitness.reference={controller: task-ismc}",
           "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]"]}
  # the hybrid's designs crowd the top of K's box above (K_i of 30,000 to 50,000 N per leg), so
  # the same problem with a box 10 times higher says whether the box decided it
  - {name: hybrid-ismc-wide, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=10", "controller=hybrid-ismc",
           "controllers.hybrid-ismc={C1: [0, 0, 0, 0, 0, 0]}",
           "fitness.reference={controller: task-ismc}",
           "design.space=[{name: K_1, lower: 500, upper: 500000}, {name: K_2, lower: 500, upper: 500000}, {name: K_3, lower: 500, upper: 500000}, {name: K_4, lower: 500, upper: 500000}, {name: K_5, lower: 500, upper: 500000}, {name: K_6, lower: 500, upper: 500000}]"]}
