#!/usr/bin/python3
"""Stores N finished trials with Optuna's RDB storage (SQLAlchemy on PostgreSQL) and prints
the rates as JSON, for the bench suite's storage section (bench/storage_bench.cc).

Each trial carries what one Sprung evaluation carries: the same number of float parameters,
two objective values and the metrics as user attributes. Two ways, both Optuna's own API:
  ask_tell  - study.ask(distributions) then study.tell(trial, values): what an optimisation
              loop does, one trial at a time;
  add_trials - optuna.trial.create_trial(...) for every trial, then one study.add_trials(list):
              Optuna's bulk path.
Usage: optuna_trials.py URL TRIALS PARAMS METRICS
"""
import json
import sys
import time

import optuna


def main():
    url, trials, n_params, n_metrics = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = optuna.storages.RDBStorage(url)
    distributions = {f"p{i}": optuna.distributions.FloatDistribution(0.0, 1.0) for i in range(n_params)}

    def values(k):
        return [0.001 * k, 1.0 - 0.001 * k]

    def params(k):
        return {f"p{i}": ((k * 7 + i) % 1000) / 1000.0 for i in range(n_params)}

    study = optuna.create_study(storage=storage, study_name="ask_tell", directions=["minimize", "minimize"])
    start = time.perf_counter()
    for k in range(trials):
        trial = study.ask(distributions)
        for name, value in params(k).items():
            trial.storage.set_trial_param(trial._trial_id, name, value, distributions[name])
        for m in range(n_metrics):
            trial.set_user_attr(f"m{m}", 0.5 * k + m)
        study.tell(trial, values(k))
    ask_tell = trials / (time.perf_counter() - start)

    study = optuna.create_study(storage=storage, study_name="add_trials", directions=["minimize", "minimize"])
    start = time.perf_counter()
    frozen = [
        optuna.trial.create_trial(params=params(k), distributions=distributions, values=values(k),
                                  user_attrs={f"m{m}": 0.5 * k + m for m in range(n_metrics)})
        for k in range(trials)
    ]
    study.add_trials(frozen)
    add_trials = trials / (time.perf_counter() - start)
    stored = len(study.get_trials(deepcopy=False))
    print(json.dumps({"ask_tell": ask_tell, "add_trials": add_trials, "stored": stored,
                      "optuna": optuna.__version__}))


if __name__ == "__main__":
    main()
