#!/usr/bin/env python3
"""The Python module against the CLI and the committed results (docs/python.md).

Run by ctest with PYTHONPATH set to the build tree's python/ folder and ISMC_BIN to the ismc
program; from the repository root. Each check pins a value another path computed:
- the committed paper GA design's history.csv (written by `ismc design`) gives each of its first
  16 points' fitness and every term to 17 digits, and the module must return the same doubles;
- `ismc simulate` on the quick scenario writes metrics.json, and the module's simulate must give
  the same metrics;
- a designer written in Python runs inside ismc's design loop: the budget is enforced, the
  history has one row per evaluation, the best is the history's best, the result names the
  designer, and its best point evaluated again gives the reported fitness; the report its run
  returns (None, or a dict of termination, message and details) is result.json's, and a bad one
  fails the design naming what is wrong;
- a suite with the Python designer beside a C++ one, interrupted (one run stopped half-way) and
  resumed, gives the same summary tables as the suite run whole;
- bad input raises the CLI's messages as ValueError.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import ismc

ROOT = os.getcwd()


class PaperHistory(unittest.TestCase):
    def test_terms_are_the_committed_designs_bits(self):
        with open("results/paper/design/history.csv") as f:
            rows = list(csv.DictReader(f))[:16]
        s = ismc.load_scenario("experiments/scenarios/paper.yaml")
        ev = ismc.Evaluator(s, threads=2)
        self.assertEqual(len(ev.variables), 12)
        X = np.array([[float(r[v]) for v in ev.variables] for r in rows])
        out = ev.evaluate_batch(X)
        for i, r in enumerate(rows):
            self.assertEqual(out["fitness"][i], float(r["fitness"]), f"row {i} fitness")
            for name in ev.term_names:
                self.assertEqual(out["terms"][name][i], float(r[name]), f"row {i} {name}")
            self.assertEqual(out["reason"][i], r["reason"])
        one = ev.evaluate(X[3])
        self.assertEqual(one["fitness"], float(rows[3]["fitness"]))
        self.assertTrue(ev.path.startswith("lock-step") or ev.path.startswith("scalar"))


class Simulate(unittest.TestCase):
    def test_metrics_are_the_clis(self):
        s = ismc.load_scenario("experiments/scenarios/quick.yaml")
        r = ismc.simulate(s, "hybrid-ismc")
        self.assertTrue(r["ok"], r["reason"])
        n = len(r["t"])
        self.assertGreater(n, 100)
        for key in ("X", "X_desired", "X_hat", "q", "tau", "s", "u1"):
            self.assertEqual(r[key].shape, (n, 6), key)
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([os.environ["ISMC_BIN"], "simulate", "--scenario",
                            "experiments/scenarios/quick.yaml", "--controller", "hybrid-ismc",
                            "--out", out, "--quiet"], check=True)
            with open(os.path.join(out, "metrics.json")) as f:
                cli = json.load(f)
        for axis, value in cli["rmse"].items():
            self.assertEqual(r["metrics"]["rmse"][axis], value, axis)
        self.assertEqual(r["metrics"]["terms"]["chattering"], cli["terms"]["chattering"])


class RandomInPython:
    """Uniform random search in Python, seeded by the design's seed, in batches of 8."""

    def run(self, ctx):
        rng = np.random.default_rng(ctx.seed)
        iteration = 0
        while ctx.remaining > 0:
            X = rng.uniform(ctx.lower, ctx.upper, size=(min(8, ctx.remaining), ctx.dimension))
            ctx.evaluate(X, iteration)
            ctx.end_iteration(iteration)
            iteration += 1
        return {"message": "sampled in Python"}


def design_with(run, budget=4):
    """ismc.design with a designer whose run(ctx) is `run`."""

    class Designer:
        pass

    Designer.run = lambda self, ctx: run(ctx)
    ismc.register_designer("py_report", Designer())
    return ismc.design(ismc.load_scenario("experiments/scenarios/quick.yaml"), "py_report",
                       budget=budget, seed=1)


class PythonDesigner(unittest.TestCase):
    def test_runs_inside_the_design_loop(self):
        ismc.register_designer("py_random", RandomInPython())
        s = ismc.load_scenario("experiments/scenarios/quick.yaml")
        d = ismc.design(s, "py_random", budget=20, seed=3, threads=2)
        self.assertEqual(d["evaluations"], 20)
        self.assertEqual(d["result"]["designer"], "py_random")
        self.assertEqual(d["termination"], "finished")
        self.assertEqual(d["message"], "sampled in Python")
        rows = list(csv.DictReader(d["history_csv"].splitlines()))
        self.assertEqual(len(rows), 20)
        self.assertEqual(d["fitness"], max(float(r["fitness"]) for r in rows))
        again = ismc.Evaluator(s).evaluate(d["best_x"])
        self.assertEqual(again["fitness"], d["fitness"])
        # the same seed, the same design; another seed, another one
        self.assertEqual(ismc.design(s, "py_random", budget=20, seed=3)["fitness"], d["fitness"])
        self.assertNotEqual(ismc.design(s, "py_random", budget=20, seed=4)["fitness"], d["fitness"])

    def test_a_designer_that_overruns_the_budget_is_stopped(self):
        class Greedy:
            def run(self, ctx):
                while True:
                    ctx.evaluate(np.tile(ctx.lower, (5, 1)) + 1.0)

        ismc.register_designer("py_greedy", Greedy())
        d = ismc.design(ismc.load_scenario("experiments/scenarios/quick.yaml"), "py_greedy",
                        budget=12, seed=1)
        self.assertEqual(d["evaluations"], 12)
        self.assertEqual(d["termination"], "budget")

    def test_its_returned_report_is_the_results(self):
        def converged(ctx):
            ctx.evaluate(np.array([ctx.lower]))
            return {"termination": "converged", "message": "one point",
                    "details": {"points": np.array([1.5, 2.0]), "n": np.int64(1), "tag": "x"}}

        d = design_with(converged)
        self.assertEqual((d["termination"], d["message"]), ("converged", "one point"))
        self.assertEqual(d["result"]["details"], {"points": [1.5, 2.0], "n": 1, "tag": "x"})
        def silent(ctx):
            ctx.evaluate(np.array([ctx.lower]))

        d = design_with(silent)
        self.assertEqual((d["termination"], d["message"], d["result"]["details"]),
                         ("finished", "", {}))

    def test_the_budget_ends_the_run_whatever_it_returns(self):
        def caught(ctx):
            try:
                while True:
                    ctx.evaluate(np.array([ctx.lower]))
            except ismc.BudgetExhausted:
                return {"termination": "converged", "details": {"k": 1}}

        d = design_with(caught, budget=3)
        self.assertEqual((d["termination"], d["message"]), ("budget", "evaluation budget spent"))
        self.assertEqual(d["result"]["details"], {"k": 1})

    def test_set_message_still_gives_the_message(self):
        def old_style(ctx):
            ctx.evaluate(np.array([ctx.lower]))
            ctx.set_message("said the old way")

        self.assertEqual(design_with(old_style)["message"], "said the old way")

    def test_a_bad_report_fails_the_design_naming_it(self):
        for returned, words in ((3, "returned a value of type int"), ({"msg": "x"}, "key 'msg'"),
                                ({"termination": "done"}, "termination 'done'; allowed: one of "
                                                          "finished, budget"),
                                ({"message": 1}, "message of type int"),
                                ({"details": {"f": object()}}, "details that are not JSON")):
            with self.assertRaises(ismc.RuntimeFailure) as e:
                design_with(lambda ctx: returned)
            self.assertIn("Python designer 'py_report'", str(e.exception))
            self.assertIn(words, str(e.exception))

    def test_a_designer_that_raises_fails_with_its_message(self):
        class Broken:
            def run(self, ctx):
                raise KeyError("no such thing")

        ismc.register_designer("py_broken", Broken())
        with self.assertRaises(ismc.RuntimeFailure) as e:
            ismc.design(ismc.load_scenario("experiments/scenarios/quick.yaml"), "py_broken",
                        budget=4)
        self.assertIn("no such thing", str(e.exception))


SUITE = """name: py-suite
budget: 16
seeds: [1, 2]
threads: 1
designers: [random, py_random]
problems:
  - {name: quick, scenario: %s}
"""
TABLES = ("fixed_budget.csv", "ranksum.csv", "ecdf.csv", "convergence.csv")


class PythonDesignerInSuite(unittest.TestCase):
    def test_resumes_after_an_interrupt_to_the_same_tables(self):
        ismc.register_designer("py_random", RandomInPython())
        with tempfile.TemporaryDirectory() as tmp:
            suite = os.path.join(tmp, "suite.yaml")
            with open(suite, "w") as f:
                f.write(SUITE % os.path.join(ROOT, "experiments/scenarios/quick.yaml"))
            whole, part = os.path.join(tmp, "whole"), os.path.join(tmp, "part")
            self.assertEqual(ismc.run_suite(suite, whole), 4)
            # interrupted: three runs done, and the Python designer's first run stopped half-way
            # (its result.json not yet written, 7 of its 16 evaluations logged)
            self.assertEqual(ismc.run_suite(suite, part, max_runs=3), 3)
            run = os.path.join(part, "runs", "quick", "py_random", "seed-1")
            os.remove(os.path.join(run, "result.json"))
            with open(os.path.join(run, "history.csv")) as f:
                lines = f.readlines()
            self.assertEqual(len(lines), 17)
            with open(os.path.join(run, "history.csv"), "w") as f:
                f.writelines(lines[:8])
            self.assertEqual(ismc.run_suite(suite, part), 2)  # the stopped run and the last one
            for table in TABLES:
                with open(os.path.join(whole, table)) as a, open(os.path.join(part, table)) as b:
                    self.assertEqual(a.read(), b.read(), table)
            with open(os.path.join(whole, "fixed_budget.csv")) as f:
                rows = {r["designer"]: r for r in csv.DictReader(f)}
            self.assertEqual(rows["py_random"]["runs"], "2")
            self.assertEqual(rows["random"]["runs"], "2")
            # the summary alone, written again from the runs (a suite with a Python designer
            # loads only here): the same tables, and none without its runs
            for table in TABLES:
                os.remove(os.path.join(whole, table))
            ismc.summarise_suite(suite, whole)
            for table in TABLES:
                with open(os.path.join(whole, table)) as a, open(os.path.join(part, table)) as b:
                    self.assertEqual(a.read(), b.read(), table)
            with self.assertRaisesRegex(ismc.InputError, "holds no runs/ folder"):
                ismc.summarise_suite(suite, os.path.join(tmp, "nowhere"))


class ScipyDesigner(unittest.TestCase):
    def test_differential_evolution_spends_the_budget_in_vectorised_generations(self):
        from ismc_designers import ScipyDifferentialEvolution

        ismc.register_designer("scipy_de", ScipyDifferentialEvolution(popsize=2))
        s = ismc.load_scenario("experiments/scenarios/quick.yaml")
        d = ismc.design(s, "scipy_de", budget=60, seed=5, threads=2)
        self.assertEqual(d["evaluations"], 60)
        self.assertEqual(d["termination"], "budget")
        rows = list(csv.DictReader(d["history_csv"].splitlines()))
        # popsize 2 x 12 variables: generations of 24 candidates, each one batch
        sizes = {}
        for r in rows:
            sizes[r["iteration"]] = sizes.get(r["iteration"], 0) + 1
        self.assertEqual(sorted(sizes.values()), [12, 24, 24])
        self.assertEqual(d["fitness"], max(float(r["fitness"]) for r in rows))
        self.assertEqual(ismc.design(s, "scipy_de", budget=60, seed=5)["fitness"], d["fitness"])


PEERS_SUITE = """name: peers
budget: 16
seeds: [1, 2]
threads: 2
designers: [scipy_de, optuna_tpe, optuna_cmaes]
problems:
  - {name: quick, scenario: %s}
"""


class PythonPeers(unittest.TestCase):
    """Optuna's samplers and SciPy's differential evolution in a short suite (issue 26 item 2)."""

    def setUp(self):
        from ismc_designers import OptunaSampler, ScipyDifferentialEvolution

        ismc.register_designer("scipy_de", ScipyDifferentialEvolution(population=12))
        ismc.register_designer("optuna_tpe", OptunaSampler("tpe", batch=8))
        ismc.register_designer("optuna_cmaes", OptunaSampler("cmaes", batch=8))

    def test_they_run_in_a_suite_with_the_budget_in_batches_and_seeded(self):
        with tempfile.TemporaryDirectory() as tmp:
            suite = os.path.join(tmp, "suite.yaml")
            with open(suite, "w") as f:
                f.write(PEERS_SUITE % os.path.join(ROOT, "experiments/scenarios/quick.yaml"))
            self.assertEqual(ismc.run_suite(suite, os.path.join(tmp, "out")), 6)
            with open(os.path.join(tmp, "out", "fixed_budget.csv")) as f:
                rows = {r["designer"]: r for r in csv.DictReader(f)}
            for name in ("scipy_de", "optuna_tpe", "optuna_cmaes"):
                self.assertEqual(rows[name]["runs"], "2", name)
                run = os.path.join(tmp, "out", "runs", "quick", name, "seed-1")
                with open(os.path.join(run, "history.csv")) as f:
                    history = list(csv.DictReader(f))
                self.assertEqual(len(history), 16, name)
                sizes = {}
                for r in history:
                    sizes[r["iteration"]] = sizes.get(r["iteration"], 0) + 1
                # Optuna: two asks of 8; SciPy: generations of 12 (the last one cut by the budget)
                self.assertEqual(sorted(sizes.values()), [8, 8] if name != "scipy_de" else [4, 12],
                                 name)
                with open(os.path.join(run, "result.json")) as f:
                    result = json.load(f)
                self.assertEqual(result["designer"], name)
                # the same seed outside the suite: the same run
                d = ismc.design(ismc.load_scenario(os.path.join(run, "scenario.yaml")), name,
                                budget=16, seed=1, threads=1)
                self.assertEqual(d["fitness"], result["fitness"], name)

    def test_a_bad_sampler_names_what_is_allowed(self):
        from ismc_designers import OptunaSampler

        with self.assertRaises(ValueError) as e:
            OptunaSampler("grid")
        self.assertIn("'grid' is not one of tpe, cmaes", str(e.exception))

    def test_the_committed_python_suite_file_loads(self):
        sys.path.insert(0, os.path.join(ROOT, "benchmarks", "suites", "python"))
        import run as python_suite

        python_suite.register()
        with tempfile.TemporaryDirectory() as tmp:
            suite = os.path.join(ROOT, "benchmarks", "suites", "python", "suite.yaml")
            self.assertEqual(ismc.run_suite(suite, tmp, max_runs=0), 0)
            with open(os.path.join(tmp, "summary.md")) as f:
                self.assertIn("0 of 120 runs finished", f.read())


class Export(unittest.TestCase):
    def test_export_suite_is_the_clis_csv(self):
        suite = os.path.join(ROOT, "results", "suites", "controllers")
        text = ismc.export_suite(suite)
        cli = subprocess.run([os.environ["ISMC_BIN"], "export", suite], capture_output=True,
                             text=True, check=True).stdout
        self.assertEqual(text, cli)
        rows = list(csv.DictReader(text.splitlines()))
        self.assertEqual(len(rows), 60)  # 3 problems x 2 designers x 10 seeds
        with open(os.path.join(suite, "runs", "task-ismc", "ga", "seed-1", "result.json")) as f:
            result = json.load(f)
        ga1 = [r for r in rows if r["problem"] == "task-ismc" and r["designer"] == "ga"
               and r["seed"] == "1"]
        self.assertEqual(float(ga1[0]["fitness"]), result["fitness"])


class BadInput(unittest.TestCase):
    def test_a_missing_scenario_names_the_file(self):
        with self.assertRaises(ValueError) as e:
            ismc.load_scenario("experiments/scenarios/no-such.yaml")
        self.assertIn("no-such.yaml", str(e.exception))

    def test_a_bad_override_is_the_clis_message(self):
        with self.assertRaises(ismc.InputError) as e:
            ismc.load_scenario("experiments/scenarios/quick.yaml", ["simulation.step=-1"])
        self.assertIn("simulation.step", str(e.exception))

    def test_a_wrong_shape_names_the_shape_and_what_is_allowed(self):
        ev = ismc.Evaluator(ismc.load_scenario("experiments/scenarios/quick.yaml"))
        with self.assertRaises(ValueError) as e:
            ev.evaluate_batch(np.zeros((3, 5)))
        self.assertIn("(3, 5)", str(e.exception))
        self.assertIn("(n, 12)", str(e.exception))


if __name__ == "__main__":
    unittest.main(verbosity=2)
