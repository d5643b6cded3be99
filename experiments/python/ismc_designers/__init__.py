"""Designers written in Python on ismc's Python designer interface (docs/python.md).

Each is an object with a run(ctx) method; register it with ismc.register_designer and name it
like any designer (ismc.design, suites run with ismc.run_suite).
"""
import numpy as np

import ismc


class ScipyDifferentialEvolution:
    """SciPy's differential_evolution, vectorised on ismc's batch evaluator.

    Each generation (popsize x dimension candidates) is one batch, evaluated on the evaluator's
    threads and SIMD lanes. It maximises the fitness (minimises its negative), seeded by the
    design's seed, with SciPy's polishing off (a local gradient search would spend the budget on
    finite differences) and no tolerance stop, so it runs until the budget is spent.
    """

    def __init__(self, popsize=15, mutation=(0.5, 1.0), recombination=0.7,
                 strategy="best1bin", init="latinhypercube"):
        self.options = dict(popsize=popsize, mutation=mutation, recombination=recombination,
                            strategy=strategy, init=init)

    def run(self, ctx):
        from scipy.optimize import differential_evolution

        generation = [0]

        def negative_fitness(X):  # X: (dimension, S) with vectorized=True
            points = np.ascontiguousarray(X.T)
            out = ctx.evaluate(points, generation[0])
            ctx.end_iteration(generation[0])
            generation[0] += 1
            f = np.full(points.shape[0], np.inf)  # past the budget: worse than any candidate
            f[: len(out["fitness"])] = -out["fitness"]
            return f

        try:
            differential_evolution(negative_fitness, list(zip(ctx.lower, ctx.upper)),
                                   vectorized=True, updating="deferred", polish=False,
                                   tol=0.0, atol=0.0, maxiter=10**9, seed=ctx.seed,
                                   **self.options)
        except ismc.BudgetExhausted:
            pass
        ctx.set_message(f"scipy differential_evolution, {generation[0]} generations")
