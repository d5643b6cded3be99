# The default designer suite (SPEC §10): every designer, 10 seeds, the paper's budget of 420
# evaluations, on two problems of the paper scenario: the paper's default fitness, and the same
# with a third factor for chattering (total variation of u1), which trades off inside the box.
# Resumable: rerun the same command and finished runs are kept.
#   ismc bench suite --suite benchmarks/suites/default.yaml --out results/suites/default
name: default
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
  - {name: paper, scenario: experiments/scenarios/paper.yaml}
  - {name: paper-chattering, scenario: experiments/scenarios/paper.yaml,
     set: ["fitness.factors=[c_s, unmatched, chattering]"]}
