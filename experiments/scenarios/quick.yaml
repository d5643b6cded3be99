# A short version of the paper scenario for tests: 1 s at a 1e-3 s step.
name: quick
trajectory: {h0: 1.5, gamma0: 0.5, duration: 1.0}
simulation: {step: 1.0e-3, control_every: 1, log_every: 1}
controller: task-ismc
