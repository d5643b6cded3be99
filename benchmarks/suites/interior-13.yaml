# The first attempt at design problems with interior optima (issue 11 item 6;
# docs/design_problems.md#the-13-variable-problems): every designer of the default suite, 10 seeds,
# 420 evaluations, on 13 variables. Committed in part (results/suites/interior-13): it showed that
# C1 always ends at 0 and that K and phi meet only as K/phi (a ridge that runs into the K bound),
# so benchmarks/suites/interior.yaml designs K alone. Problems:
#   tracking-chattering: true tracking error against switching-force chattering, 13 variables
#     (C1 in the extended box, K in [500, 50000], phi in [0.01, 10]), 1 s horizon;
#   robust: the same on a 0.5 s horizon, each term the worst case over two plants at opposite
#     corners of the
#     uncertainty set: heavy (platform mass and inertia x1.4), friction x3, 1 um quantisation;
#     and light (x0.8), frictionless, 10 um quantisation. (The heavy, frictional, 10 um corner has
#     the largest of both terms at the reference, so a worst case over every corner is that one
#     plant; these two corners put the worst tracking and the worst chattering on different plants.)
# Local designers draw their start point from the seed (random_start in the scenario), so they run
# at every seed. About 2 hours on 2 cores as two shards of one thread each (results do not depend
# on it); results/suites/interior-13/horizon/ checks both horizons against 10 s:
#   ismc bench suite --suite benchmarks/suites/interior.yaml --out results/suites/interior-13 --shard 1/2 --threads 1 &
#   ismc bench suite --suite benchmarks/suites/interior.yaml --out results/suites/interior-13 --shard 2/2 --threads 1
name: interior-13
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
  - {name: tracking-chattering, scenario: ../../experiments/scenarios/tracking-chattering.yaml}
  - {name: robust, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["trajectory.duration=0.5", "fitness.aggregate=worst",
           "fitness.perturbations=[{platform_mass_factor: 1.4, platform_inertia_factor: 1.4, friction: {viscous: 60, coulomb: 15}, measurement: {length_quantization: 1.0e-6}}, {platform_mass_factor: 0.8, platform_inertia_factor: 0.8, friction: {viscous: 0, coulomb: 0}, measurement: {length_quantization: 1.0e-5}}]"]}
