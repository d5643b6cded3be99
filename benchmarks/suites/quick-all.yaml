# Every designer on the quick scenario (1 s at a 1e-3 s step), 5 seeds, 420 evaluations, on the
# problems of the default and chattering suites (default fitness; with a third factor for
# chattering): their comparison at about 1/100 of the cost.
# Resumable: rerun the same command and finished runs are kept.
#   ismc bench suite --suite benchmarks/suites/quick-all.yaml --out results/suites/quick-all
name: quick-all
budget: 420
seeds: [1, 2, 3, 4, 5]
threads: 2
designers: [ga, random, analytic, compass,
            "nlopt:LN_BOBYQA", "nlopt:LN_COBYLA", "nlopt:LN_SBPLX", "nlopt:LN_NELDERMEAD",
            "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:GN_DIRECT_L", "nlopt:GN_ESCH",
            "nlopt:G_MLSL_LDS", ipopt, ceres,
            "pagmo:sga", "pagmo:de", "pagmo:sade", "pagmo:cmaes", "pagmo:xnes", "pagmo:pso",
            "pagmo:bee_colony"]
problems:
  - {name: quick, scenario: ../../experiments/scenarios/quick.yaml}
  - {name: quick-chattering, scenario: ../../experiments/scenarios/quick.yaml,
     set: ["fitness.factors=[c_s, unmatched, chattering]"]}
