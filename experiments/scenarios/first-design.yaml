# The first design of docs/first_design.md: a problem on which a small budget already finds gains
# better than the reference on the whole task, where the paper's problem
# (experiments/scenarios/paper.yaml) is decided by the box and quick.yaml scores 0 almost
# everywhere. It is the tracking-chattering problem (docs/design_problems.md) cut to its six
# switching gains: the true tracking error (deviation) against the chattering of the switching
# forces (total variation of u1), over K_1..6 in [500, 50000], with C1 = 0 and phi = 1 (inside the
# boundary layer only K/phi matters), on the full 10 s trajectory. The weights are the terms at
# the paper's K, so those gains score exp(-2) = 0.135. (A 0.5 s horizon is ten times cheaper, but
# its winners lose to the paper's K on the full task: the suites' "Re-evaluated on the full
# task" tables.) About 30 s on 2 cores:
#   ismc design --scenario experiments/scenarios/first-design.yaml --designer ga --budget 200 \
#       --threads 2 --out out/first
name: first-design
trajectory: {h0: 1.5, gamma0: 0.5, duration: 10}
simulation: {step: 1.0e-4, control_every: 1}
measurement: {length_quantization: 1.0e-6, fk_iterations: 2, fk_tolerance: 1.0e-12}
controller: task-ismc
controllers:
  task-ismc: {C1: [0, 0, 0, 0, 0, 0]}
fitness:
  factors: [deviation, chattering]
design:
  space:
    - {name: K_1, lower: 500, upper: 50000}
    - {name: K_2, lower: 500, upper: 50000}
    - {name: K_3, lower: 500, upper: 50000}
    - {name: K_4, lower: 500, upper: 50000}
    - {name: K_5, lower: 500, upper: 50000}
    - {name: K_6, lower: 500, upper: 50000}
