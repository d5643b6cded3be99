# The paper's scenario (docs/scenarios.md): Table I platform, perturbed plant, default measurement
# chain, the eq. 39 trajectory over 10 s at a 1e-4 s RK4 step. Values not listed take the documented
# defaults; `ismc` writes the fully resolved scenario beside every result.
name: paper
model:
  base_radius: 0.8
  platform_radius: 0.5
  base_joint_angles_deg: [30, 90, 150, 210, 270, 330]
  platform_joint_angles_deg: [15, 105, 135, 225, 255, 345]
  platform: {mass: 32, inertia: [2, 2, 4]}
  lower_leg: {mass: 4, com_offset: 0.15, inertia_transverse: 0.03, inertia_axial: 0.002}
  upper_leg: {mass: 4, com_offset: 0.75, inertia_transverse: 0.75, inertia_axial: 0.018}
  massless_legs: false
  gravity: 9.81
perturbation:
  platform_mass_factor: 1.25
  platform_inertia_factor: 1.25
  leg_mass_factor: 1.10
  friction: {viscous: 20, coulomb: 5, coulomb_velocity: 1.0e-3}
trajectory: {h0: 1.5, gamma0: 0.5, duration: 10}
simulation: {step: 1.0e-4, control_every: 1}
measurement: {length_quantization: 1.0e-6, fk_iterations: 2, fk_tolerance: 1.0e-12}
controller: task-ismc
