# Design problems with interior optima (issue 11 item 6; docs/design_problems.md): every designer
# of the default suite, 10 seeds, 420 evaluations, on the switching gains K_1..6 in [500, 50000]
# with C1 = 0 (where every designer of interior-13 put it) and phi = 1 (inside the boundary layer
# only K/phi matters), over the first 0.5 s of the trajectory:
#   tracking-chattering: the true tracking error (deviation) against the chattering of the
#     switching forces (total variation of u1) on the scenario's perturbed plant;
#   robust: the same, each term the worst case over two plants at opposite corners of the
#     uncertainty set: heavy (platform mass and inertia x1.4), friction x3, 1 um quantisation;
#     and light (x0.8), frictionless, 10 um quantisation. (The heavy, frictional, 10 um corner has
#     the largest of both terms at the reference, so a worst case over every corner is that one
#     plant; these two corners put the worst tracking and the worst chattering on different plants.)
# Local designers draw their start point from the seed (random_start in the scenario), so they run
# at every seed. About an hour on 2 cores as two shards of one thread each (results do not depend
# on it); results/suites/interior/horizon/ checks the rankings against the 10 s horizon:
#   ismc bench suite --suite benchmarks/suites/interior.yaml --out results/suites/interior --shard 1/2 --threads 1 &
#   ismc bench suite --suite benchmarks/suites/interior.yaml --out results/suites/interior --shard 2/2 --threads 1
name: interior
budget: 420
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
threads: 2
designers: [ga, random, analytic, compass,
            "nlopt:LN_BOBYQA", "nlopt:LN_COBYLA", "nlopt:LN_SBPLX", "nlopt:LN_NELDERMEAD",
            "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:GN_DIRECT_L", "nlopt:GN_ESCH",
            "nlopt:G_MLSL_LDS", ipopt, ceres,
            "pagmo:sga", "pagmo:de", "pagmo:sade", "pagmo:cmaes", "pagmo:xnes", "pagmo:pso",
            "pagmo:bee_colony"]
problems:
  - {name: tracking-chattering, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=0.5",
           "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]"]}
  - {name: robust, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=0.5", "fitness.aggregate=worst",
           "design.space=[{name: K_1, lower: 500, upper: 50000}, {name: K_2, lower: 500, upper: 50000}, {name: K_3, lower: 500, upper: 50000}, {name: K_4, lower: 500, upper: 50000}, {name: K_5, lower: 500, upper: 50000}, {name: K_6, lower: 500, upper: 50000}]",
           "fitness.perturbations=[{platform_mass_factor: 1.4, platform_inertia_factor: 1.4, friction: {viscous: 60, coulomb: 15}, measurement: {length_quantization: 1.0e-6}}, {platform_mass_factor: 0.8, platform_inertia_factor: 0.8, friction: {viscous: 0, coulomb: 0}, measurement: {length_quantization: 1.0e-5}}]"]}
