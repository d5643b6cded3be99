# Design problem with an interior optimum (issue 11 item 6a; docs/design_problems.md): the true
# tracking error (deviation) against the chattering of the switching forces (total variation of
# u1), over the surface gains C1 in the extended box, the switching gains K in a wide box and the
# boundary layer phi as a 13th variable. K and phi trade tracking against chattering, so their
# optimum is inside the box; C1 only feeds measurement noise into s and ends at its lower bound.
# The weights are the terms at C1 = 0 with the paper's K and phi = 1 (the `controllers` entry),
# so that reference scores exp(-2) and the paper's C1 (40x the chattering) scores about 0.
# Local designers start at a point drawn by the seed (random_start). Horizon 1 s (one period of the x-y circle) at the paper's 1e-4 s step, so that a 10-seed suite
# of every designer fits on two cores; benchmarks/suites/interior.yaml and
# results/suites/interior/README.md check that designer rankings agree with the 10 s horizon.
name: tracking-chattering
trajectory: {h0: 1.5, gamma0: 0.5, duration: 1.0}
simulation: {step: 1.0e-4, control_every: 1}
measurement: {length_quantization: 1.0e-6, fk_iterations: 2, fk_tolerance: 1.0e-12}
controller: task-ismc
controllers:
  task-ismc: {C1: [0, 0, 0, 0, 0, 0]}
fitness:
  factors: [deviation, chattering]
design:
  # local designers start from a point drawn from the box by the seed, so every seed is an
  # independent run (docs/designers.md#start-points)
  compass: {random_start: true}
  nlopt: {random_start: true}
  ipopt: {random_start: true}
  ceres: {random_start: true}
  space:
    - {name: C1_1, lower: 0, upper: 400}
    - {name: C1_2, lower: 0, upper: 400}
    - {name: C1_3, lower: 0, upper: 400}
    - {name: C1_4, lower: 0, upper: 400}
    - {name: C1_5, lower: 0, upper: 400}
    - {name: C1_6, lower: 0, upper: 400}
    - {name: K_1, lower: 500, upper: 50000}
    - {name: K_2, lower: 500, upper: 50000}
    - {name: K_3, lower: 500, upper: 50000}
    - {name: K_4, lower: 500, upper: 50000}
    - {name: K_5, lower: 500, upper: 50000}
    - {name: K_6, lower: 500, upper: 50000}
    - {name: phi, lower: 0.01, upper: 10}
