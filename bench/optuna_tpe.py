#!/usr/bin/python3
"""Runs Optuna's TPE sampler (its default settings, seeded) on Branin or Hartmann-6 and prints,
as JSON, the best value found after each evaluation of every seed, for the bench suite's
optimiser section (bench/optimiser_bench.cc), which runs Sprung's optimisers on the same
functions. The functions are written here from their definitions (Dixon and Szego 1978), as
coordinator/algorithms/bayesian/test_problems.h writes them for C++.
Usage: optuna_tpe.py branin|hartmann6 BUDGET SEED [SEED...]
"""
import json
import math
import sys

import optuna

HARTMANN_A = [[10, 3, 17, 3.5, 1.7, 8], [0.05, 10, 17, 0.1, 8, 14],
              [3, 3.5, 1.7, 10, 17, 8], [17, 8, 0.05, 10, 0.1, 14]]
HARTMANN_P = [[1312, 1696, 5569, 124, 8283, 5886], [2329, 4135, 8307, 3736, 1004, 9991],
              [2348, 1451, 3522, 2883, 3047, 6650], [4047, 8828, 8732, 5743, 1091, 381]]
HARTMANN_ALPHA = [1.0, 1.2, 3.0, 3.2]


def branin(trial):
    x1 = trial.suggest_float("x1", -5.0, 10.0)
    x2 = trial.suggest_float("x2", 0.0, 15.0)
    b = 5.1 / (4 * math.pi ** 2)
    c = 5 / math.pi
    return (x2 - b * x1 * x1 + c * x1 - 6) ** 2 + 10 * (1 - 1 / (8 * math.pi)) * math.cos(x1) + 10


def hartmann6(trial):
    x = [trial.suggest_float(f"x{i + 1}", 0.0, 1.0) for i in range(6)]
    total = 0.0
    for i in range(4):
        inner = sum(HARTMANN_A[i][j] * (x[j] - 1e-4 * HARTMANN_P[i][j]) ** 2 for j in range(6))
        total += HARTMANN_ALPHA[i] * math.exp(-inner)
    return -total


def main():
    name, budget, seeds = sys.argv[1], int(sys.argv[2]), [int(s) for s in sys.argv[3:]]
    objective = {"branin": branin, "hartmann6": hartmann6}[name]
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    traces = []
    for seed in seeds:
        study = optuna.create_study(sampler=optuna.samplers.TPESampler(seed=seed))
        study.optimize(objective, n_trials=budget)
        best, trace = math.inf, []
        for t in study.trials:
            best = min(best, t.value)
            trace.append(best)
        traces.append(trace)
    print(json.dumps({"optuna": optuna.__version__, "traces": traces}))


if __name__ == "__main__":
    main()
