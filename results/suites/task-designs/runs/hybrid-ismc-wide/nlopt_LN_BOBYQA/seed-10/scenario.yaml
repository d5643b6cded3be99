name: tracking-chattering
model:
  base_radius: 0.80000000000000004
  platform_radius: 0.5
  base_joint_angles_deg: [30, 90, 150, 210, 270, 330]
  platform_joint_angles_deg: [15, 105, 135, 225, 255, 345]
  platform:
    mass: 32
    inertia: [2, 2, 4]
  lower_leg:
    mass: 4
    com_offset: 0.14999999999999999
    inertia_transverse: 0.029999999999999999
    inertia_axial: 0.002
  upper_leg:
    mass: 4
    com_offset: 0.75
    inertia_transverse: 0.75
    inertia_axial: 0.017999999999999999
  massless_legs: false
  gravity: 9.8100000000000005
  friction:
    viscous: 0
    coulomb: 0
    coulomb_velocity: 0.001
perturbed_plant: true
perturbation:
  platform_mass_factor: 1.25
  platform_inertia_factor: 1.25
  leg_mass_factor: 1.1000000000000001
  friction:
    viscous: 20
    coulomb: 5
    coulomb_velocity: 0.001
trajectory:
  h0: 1.5
  gamma0: 0.5
  duration: 10
simulation:
  step: 0.0001
  control_every: 1
  leg_length_min: 1
  leg_length_max: 2.2000000000000002
  max_jacobian_condition: 1000
  log_every: 10
  initial_offset: [0, 0, 0, 0, 0, 0]
  hold_compensation: true
measurement:
  exact: false
  length_quantization: 9.9999999999999995e-07
  length_noise: 0
  rate_noise: 0
  seed: 1
  fk_iterations: 2
  fk_tolerance: 9.9999999999999998e-13
  fk_failure_residual: 0.0001
forward_kinematics:
  max_iterations: 50
  tolerance: 9.9999999999999998e-13
controller: hybrid-ismc
controllers:
  ctc:
    Kp: [40000, 40000, 40000, 40000, 40000, 40000]
    Kd: [400, 400, 400, 400, 400, 400]
  hybrid-ismc:
    Kp: [40000, 40000, 40000, 40000, 40000, 40000]
    Kd: [400, 400, 400, 400, 400, 400]
    C1: [0, 0, 0, 0, 0, 0]
    C2: [1, 1, 1, 1, 1, 1]
    K: [7983, 7218, 13074, 6563, 8468, 6739]
    phi: 1
  pid:
    Kp: [40000, 40000, 40000, 40000, 40000, 40000]
    Kd: [400, 400, 400, 400, 400, 400]
    ki_ratio: 20
  smc:
    Lambda: [117, 113, 87, 155, 157, 150]
    K: [7983, 7218, 13074, 6563, 8468, 6739]
    phi: 1
  task-ismc:
    Kp: [40000, 40000, 40000, 40000, 40000, 40000]
    Kd: [400, 400, 400, 400, 400, 400]
    C1: [0, 0, 0, 0, 0, 0]
    C2: [1, 1, 1, 1, 1, 1]
    K: [7983, 7218, 13074, 6563, 8468, 6739]
    phi: 1
fitness:
  factors: [deviation, chattering]
  weights: []
  aggregate: mean
  s0_limit: 9.9999999999999995e-07
  reference:
    controller: task-ismc
  perturbations: ~
design:
  controller: hybrid-ismc
  space:
    - {name: K_1, lower: 500, upper: 500000}
    - {name: K_2, lower: 500, upper: 500000}
    - {name: K_3, lower: 500, upper: 500000}
    - {name: K_4, lower: 500, upper: 500000}
    - {name: K_5, lower: 500, upper: 500000}
    - {name: K_6, lower: 500, upper: 500000}
  designer: nlopt:LN_BOBYQA
  budget: 420
  seed: 10
  wall_time: 0
  compass:
    initial_step: 0.25
    min_step: 9.9999999999999995e-07
    random_start: true
  nlopt:
    start: []
    random_start: true
    initial_step: 0
    xtol_rel: 1e-08
    ftol_rel: 0
    ftol_abs: 0
    population: 0
    local_algorithm: LN_BOBYQA
    local_xtol_rel: 0.0001
    local_ftol_rel: 9.9999999999999995e-07
    local_maxeval: 0
  ipopt:
    start: []
    random_start: true
    fd_scheme: central
    fd_step: 0.001
    derivative_test: none
    print_level: 0
    tol: 1e-08
    max_iter: 3000
    limited_memory_max_history: 6
    mu_strategy: monotone
  ceres:
    start: []
    random_start: true
    trust_region: levenberg_marquardt
    dogleg_type: traditional
    fd_scheme: central
    fd_step: 0.001
    max_iterations: 1000
    function_tolerance: 9.9999999999999995e-07
    gradient_tolerance: 1e-10
    parameter_tolerance: 1e-08
    initial_trust_region_radius: 10000
