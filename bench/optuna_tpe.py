#!/usr/bin/python3
"""Optuna's TPE sampler (its default settings, seeded) as a line-by-line ask/tell server, so
the bench suite's optimiser section (bench/optimiser_bench.cc) evaluates its proposals with
the same code that evaluates Sprung's: the test functions and the quarter-car simulation.

Usage: optuna_tpe.py SEED BUDGET LOWER:UPPER [LOWER:UPPER ...]   (one bound pair a variable)
Prints "optuna VERSION", then for each of BUDGET trials a line of the variables' values
(space-separated, repr precision) and reads one answer line:
  ok OBJECTIVE VIOLATION   the minimised objective and the total constraint violation (>= 0;
                           0 is feasible, passed to TPE's constraints_func)
  fail                     the evaluation failed (the trial is told FAIL)
"""
import sys
import warnings

import optuna


def main():
    seed, budget = int(sys.argv[1]), int(sys.argv[2])
    bounds = [tuple(float(v) for v in arg.split(":")) for arg in sys.argv[3:]]
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    sampler = optuna.samplers.TPESampler(
        seed=seed, constraints_func=lambda trial: [trial.user_attrs.get("violation", 0.0)])
    study = optuna.create_study(sampler=sampler)
    print("optuna", optuna.__version__, flush=True)
    for _ in range(budget):
        trial = study.ask()
        x = [trial.suggest_float(f"x{i}", lo, hi) for i, (lo, hi) in enumerate(bounds)]
        print(" ".join(repr(v) for v in x), flush=True)
        answer = sys.stdin.readline().split()
        if not answer:
            return
        if answer[0] == "ok":
            trial.set_user_attr("violation", float(answer[2]))
            study.tell(trial, float(answer[1]))
        else:
            study.tell(trial, state=optuna.trial.TrialState.FAIL)


if __name__ == "__main__":
    main()
