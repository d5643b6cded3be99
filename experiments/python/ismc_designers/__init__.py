"""Designers written in Python on ismc's Python designer interface (docs/python.md).

Each is an object with a run(ctx) method that returns its report (a dict with a message here);
register it with ismc.register_designer and name it like any designer (ismc.design, suites run
with ismc.run_suite).
"""
import numpy as np

import ismc


class ScipyDifferentialEvolution:
    """SciPy's differential_evolution, vectorised on ismc's batch evaluator.

    Each generation (popsize x dimension candidates) is one batch, evaluated on the evaluator's
    threads and SIMD lanes. It maximises the fitness (minimises its negative), seeded by the
    design's seed, with SciPy's polishing off (a local gradient search would spend the budget on
    finite differences) and no tolerance stop, so it runs until the budget is spent.

    population: if given, the generation size in candidates, whatever the dimension (SciPy's
    popsize, a multiple of the dimension, is then population / dimension, rounded, at least 1),
    so that one designer object serves problems of different dimensions at one generation size.
    """

    def __init__(self, popsize=15, mutation=(0.5, 1.0), recombination=0.7,
                 strategy="best1bin", init="latinhypercube", population=None):
        if population is not None and int(population) < 1:
            raise ValueError(f"ScipyDifferentialEvolution: population {population} must be at "
                             "least 1")
        self.population = population
        self.options = dict(popsize=popsize, mutation=mutation, recombination=recombination,
                            strategy=strategy, init=init)

    def run(self, ctx):
        from scipy.optimize import differential_evolution

        generation = [0]
        options = dict(self.options)
        if self.population is not None:
            options["popsize"] = max(1, round(int(self.population) / ctx.dimension))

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
                                   **options)
        except ismc.BudgetExhausted:
            pass
        return {"message": f"scipy differential_evolution, {generation[0]} generations"}


class OptunaSampler:
    """An Optuna study (TPE or CMA-ES sampler) asked in batches matched to the evaluator's.

    Each iteration asks `batch` trials (default 8: one AVX-512 pack, two AVX2 packs), evaluates
    them as one batch on the evaluator's threads and SIMD lanes, and tells Optuna their fitness
    (maximised). The sampler is seeded by the design's seed. Optuna's own log is silenced: ismc's
    history is the log. Past the budget the trials not evaluated are told as failed.

    sampler: "tpe" (optuna.samplers.TPESampler) or "cmaes" (optuna.samplers.CmaEsSampler, which
    needs python3-cmaes); extra keyword arguments go to the sampler.
    """

    SAMPLERS = ("tpe", "cmaes")

    def __init__(self, sampler="tpe", batch=8, **sampler_options):
        if sampler not in self.SAMPLERS:
            raise ValueError(f"OptunaSampler: sampler '{sampler}' is not one of "
                             f"{', '.join(self.SAMPLERS)}")
        if int(batch) < 1:
            raise ValueError(f"OptunaSampler: batch {batch} must be at least 1")
        self.sampler, self.batch, self.sampler_options = sampler, int(batch), sampler_options

    def _make_sampler(self, seed):
        import optuna

        if self.sampler == "tpe":
            return optuna.samplers.TPESampler(seed=seed, **self.sampler_options)
        options = dict(warn_independent_sampling=False)
        options.update(self.sampler_options)
        return optuna.samplers.CmaEsSampler(seed=seed, **options)

    def run(self, ctx):
        import optuna

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        study = optuna.create_study(direction="maximize", sampler=self._make_sampler(ctx.seed))
        space = {f"x{i}": optuna.distributions.FloatDistribution(lo, hi)
                 for i, (lo, hi) in enumerate(zip(ctx.lower, ctx.upper))}
        iteration = 0
        try:
            while ctx.remaining > 0:
                trials = [study.ask(space) for _ in range(min(self.batch, ctx.remaining))]
                X = np.array([[t.params[f"x{i}"] for i in range(ctx.dimension)]
                              for t in trials])
                out = ctx.evaluate(X, iteration)
                ctx.end_iteration(iteration)
                iteration += 1
                for k, trial in enumerate(trials):
                    if k < len(out["fitness"]):
                        study.tell(trial, float(out["fitness"][k]))
                    else:
                        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        except ismc.BudgetExhausted:
            pass
        return {"message": f"optuna {self.sampler}, {len(study.trials)} trials in {iteration} "
                           "batches"}
