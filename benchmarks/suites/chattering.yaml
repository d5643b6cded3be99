# The default suite's designers, seeds and budget on the paper scenario with a third fitness
# factor for chattering (total variation of u1), which trades off against tracking inside the box.
#   ismc bench suite --suite benchmarks/suites/chattering.yaml --out results/suites/chattering
name: chattering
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
  - {name: paper-chattering, scenario: ../../experiments/scenarios/paper.yaml,
     set: ["fitness.factors=[c_s, unmatched, chattering]"]}
