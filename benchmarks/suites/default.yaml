# The default designer suite (docs/suites.md, issue 6): every designer, 10 seeds, the paper's budget
# of 420 evaluations, on the paper scenario with the paper's default fitness. 220 runs of about
# 3 minutes each on one core: run it in parts (--max-runs) or in shards (--shard K/N), it resumes.
#   ismc bench suite --suite benchmarks/suites/default.yaml --out results/suites/default
# The same comparison with a chattering factor in the fitness is benchmarks/suites/chattering.yaml.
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
  - {name: paper, scenario: ../../experiments/scenarios/paper.yaml}
