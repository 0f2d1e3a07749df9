"""Optuna hyperparameter search in rl-zoo3's shape: ``python -m edrd_sb3.train --algo ppo --env spread -optimize``.

Each trial is one ordinary training run (:class:`~edrd_sb3.zoo.experiment.ExperimentManager`) whose
sampled values are passed as ``-params`` items, so they go through the same literal-only parsing and
land in the trial's ``config.yml``. ``--n-evaluations`` periodic evaluations on the TRUE team return
are reported to the trial (:class:`TrialEvalCallback`); the pruner may stop a trial after any of them.
The objective is the last periodic evaluation's mean true team return.

Several processes (or machines) with the same ``--storage`` and ``--study-name`` work on one study:
a journal file (``--storage study.log``, Optuna's ``JournalStorage`` with a ``JournalFileBackend``)
or an RDB URL (``--storage sqlite:///study.db``, ``postgresql://...``, ``mysql://...``; the ``hpo`` extra
installs psycopg 3, the driver SQLAlchemy 2 picks for ``postgresql://``, and PyMySQL, used for ``mysql://``
when mysqlclient is absent). ``--n-trials`` counts the trials of this process. Keys given with ``-params``
are fixed, not sampled.

With an RDB URL every running trial records a heartbeat every ``G / 5`` seconds (``G``:
``--heartbeat-grace``, default :data:`HEARTBEAT_GRACE_PERIOD`), and every running ``-optimize`` process of the
study checks as often for trials silent for more than ``G`` seconds (their process was SIGKILLed or its node
lost) and marks them FAIL, printing a line (:class:`StaleTrialReaper`). A killed trial therefore reads FAIL
between ``G - G/5`` and ``G + G/5`` seconds after the kill (240-360 s by default) while another process of the
study runs, else when the next one starts. Optuna alone checks only when a process starts a trial.
"""

import argparse
import copy
import csv
import functools
import os
import threading
import warnings
from typing import Any, Callable, Dict, List, Optional, Sequence

from edrd_sb3.core.schedules import DECAYS
from edrd_sb3.sb3.reward_wrapper import STATE_ONLY_MODES, uses_discriminator
from edrd_sb3.sb3.team_evaluation import TeamEvalCallback
from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.zoo.errors import require
from edrd_sb3.zoo.experiment import ExperimentManager, resolve_hyperparams


class TrialInterrupted(Exception):
    """A trial's run was stopped by Ctrl-C or SIGTERM: Optuna marks the trial FAIL and the study stops."""


class TrialEvalCallback(TeamEvalCallback):
    """
    :class:`TeamEvalCallback` that reports each evaluation's mean true team return to an Optuna trial
    and stops training (``is_pruned``) when the trial's pruner says so.

    :param trial: the ``optuna.Trial`` to report to
    """

    def __init__(self, *args: Any, trial: Any, **kwargs: Any):
        kwargs.setdefault("eval_at_start", False)  # an untrained model tells the pruner nothing
        super().__init__(*args, **kwargs)
        self.trial = trial
        self.eval_idx = 0
        self.is_pruned = False

    def _on_step(self) -> bool:
        super()._on_step()
        return not self.is_pruned

    def evaluate(self) -> Dict[str, Any]:
        results = super().evaluate()
        self.eval_idx += 1
        self.trial.report(self.last_mean_reward, self.eval_idx)
        if self.trial.should_prune():
            self.is_pruned = True
        return results


def sample_ppo(trial: Any) -> Dict[str, Any]:
    """PPO (and RecurrentPPO): rl-zoo3's space, trimmed to what matters for parameter-shared MPE teams."""
    n_steps = trial.suggest_categorical("n_steps", [32, 64, 128, 256])
    return {
        "n_steps": n_steps,
        "batch_size": trial.suggest_categorical("batch_size", [256, 512, 1536, 3072]),
        "n_epochs": trial.suggest_categorical("n_epochs", [3, 5, 10, 20]),
        "learning_rate": trial.suggest_float("learning_rate", 1e-5, 3e-3, log=True),
        "gamma": trial.suggest_categorical("gamma", [0.95, 0.98, 0.99, 0.995]),
        "gae_lambda": trial.suggest_categorical("gae_lambda", [0.9, 0.95, 0.98, 1.0]),
        "clip_range": trial.suggest_categorical("clip_range", [0.1, 0.2, 0.3]),
        "ent_coef": trial.suggest_float("ent_coef", 1e-8, 0.05, log=True),
        "vf_coef": trial.suggest_float("vf_coef", 0.2, 1.0),
        "max_grad_norm": trial.suggest_categorical("max_grad_norm", [0.5, 1.0, 5.0, 10.0]),
    }


def sample_a2c(trial: Any) -> Dict[str, Any]:
    return {
        "n_steps": trial.suggest_categorical("n_steps", [5, 8, 16, 32]),
        "learning_rate": trial.suggest_float("learning_rate", 1e-5, 3e-3, log=True),
        "gamma": trial.suggest_categorical("gamma", [0.95, 0.98, 0.99, 0.995]),
        "gae_lambda": trial.suggest_categorical("gae_lambda", [0.9, 0.95, 1.0]),
        "ent_coef": trial.suggest_float("ent_coef", 1e-8, 0.05, log=True),
        "max_grad_norm": trial.suggest_categorical("max_grad_norm", [0.5, 1.0, 5.0, 10.0]),
    }


def sample_edrd(trial: Any) -> Dict[str, Any]:
    """The ``edrd:`` block: discriminator learning rate, updates per rollout, R1 penalty, label smoothing, loss, sign rule.
    The imitation bonus is a mechanism of its own (:func:`sample_mechanisms`)."""
    return {
        "edrd.learning_rate": trial.suggest_float("edrd.learning_rate", 1e-5, 1e-3, log=True),
        "edrd.n_updates": trial.suggest_categorical("edrd.n_updates", [1, 2, 5, 10, 20]),
        "edrd.grad_penalty": trial.suggest_categorical("edrd.grad_penalty", [0.0, 0.1, 1.0, 10.0]),
        "edrd.label_smoothing": trial.suggest_categorical("edrd.label_smoothing", [0.0, 0.1, 0.25]),
        "edrd.loss": trial.suggest_categorical("edrd.loss", ["least_squares", "bce"]),
        "edrd.sign_aware": trial.suggest_categorical("edrd.sign_aware", [True, False]),
    }


def sample_mechanisms(trial: Any, hyperparams: Dict[str, Any]) -> Dict[str, Any]:
    """The settings of the demonstration mechanisms the run switches on (docs/demonstrations.md): shaping weight,
    demonstration-loss weight and fade, roll-in target and deadline, the additive bonus's weight and fade. A search
    never switches one on or off."""
    params: Dict[str, Any] = {}
    if hyperparams["edrd"]["mode"] in STATE_ONLY_MODES:
        params["edrd.shaping_coef"] = trial.suggest_float("edrd.shaping_coef", 0.1, 10.0, log=True)
    if float(hyperparams["demo_loss"]["coef"]) > 0:
        params["demo_loss.coef"] = trial.suggest_float("demo_loss.coef", 0.05, 5.0, log=True)
        params["demo_loss.decay"] = trial.suggest_categorical("demo_loss.decay", list(DECAYS))
        params["demo_loss.until"] = trial.suggest_categorical("demo_loss.until", [0.25, 0.5, 0.75, 1.0])
    if float(hyperparams["edrd"]["bonus_coef"]) > 0:
        params["edrd.bonus_coef"] = trial.suggest_float("edrd.bonus_coef", 0.01, 1.0, log=True)
        params["edrd.bonus_decay"] = trial.suggest_categorical("edrd.bonus_decay", list(DECAYS))
        params["edrd.bonus_until"] = trial.suggest_categorical("edrd.bonus_until", [0.25, 0.5, 0.75, 1.0])
    if hyperparams["roll_in"]["enabled"]:
        params["roll_in.target"] = trial.suggest_categorical("roll_in.target", [0.2, 0.35, 0.5, 0.7])
        params["roll_in.until"] = trial.suggest_categorical("roll_in.until", [0.5, 0.75, 0.9])
    return params


SAMPLERS: Dict[str, Callable[[Any], Dict[str, Any]]] = {
    "ppo": sample_ppo, "recurrent_ppo": sample_ppo, "mappo": sample_ppo, "rmappo": sample_ppo, "a2c": sample_a2c,
}


# An RDB storage's running trials send a heartbeat; a trial silent for the grace period (its process was
# killed hard, e.g. SIGKILL or a lost node) is marked FAIL by StaleTrialReaper, so it does not stay RUNNING
# for ever. Optuna's journal storage has no heartbeat.
HEARTBEAT_GRACE_PERIOD = 300
# driver modules SQLAlchemy 2 imports for a URL's dialect, and the package that provides each
DRIVER_PACKAGES = {"psycopg": "psycopg[binary]", "psycopg2": "psycopg2-binary", "pymysql": "PyMySQL", "MySQLdb": "mysqlclient"}


def heartbeat_interval(grace_period: int) -> int:
    """Seconds between two heartbeats of a running trial, and between two checks for stale trials."""
    return max(1, int(grace_period) // 5)


def storage_url(url: str) -> str:
    """``url`` with the driver this install has: ``mysql://`` (SQLAlchemy's mysqlclient) becomes
    ``mysql+pymysql://`` when mysqlclient is absent (the ``hpo`` extra installs PyMySQL, pure Python)."""
    import importlib.util

    if url.startswith("mysql://") and importlib.util.find_spec("MySQLdb") is None:
        return "mysql+pymysql://" + url[len("mysql://"):]
    return url


def check_driver(url: str) -> None:
    """Import the database driver of ``url`` now, or fail with one line naming its ``pip install``."""
    sqlalchemy = require("sqlalchemy", "hpo")
    from edrd_sb3.zoo.errors import MissingExtraError

    try:
        parsed = sqlalchemy.engine.make_url(url)
    except sqlalchemy.exc.ArgumentError as err:
        raise hp.HyperparameterError(f"--storage: {err} (e.g. postgresql://user@host:5432/db or sqlite:///study.db).") from err
    try:
        parsed.get_dialect().import_dbapi()
    except sqlalchemy.exc.NoSuchModuleError as err:
        raise hp.HyperparameterError(f"--storage {parsed.drivername}://...: {err}.") from err
    except ImportError as err:
        name = (err.name or "its driver").split(".")[0]
        package = DRIVER_PACKAGES.get(name, name)
        install = f"pip install 'edrd_sb3[hpo]' (or pip install '{package}')" if name in ("psycopg", "pymysql") else (
            f"pip install '{package}', or drop the +driver from the URL to use the hpo extra's"
        )
        raise MissingExtraError(
            f"--storage {parsed.drivername}://...: the database driver {name} is not installed: {install}."
        ) from err


def is_database_url(url: Optional[str]) -> bool:
    """Whether ``--storage`` names a database (an SQLAlchemy URL) rather than a journal file."""
    return url is not None and "://" in url


def make_storage(url: Optional[str], grace_period: int = HEARTBEAT_GRACE_PERIOD) -> Any:
    """``None`` (in memory), a database URL (:func:`is_database_url`) with a heartbeat, else a journal file path."""
    if url is None:
        return None
    storages = require("optuna.storages", "hpo")
    if is_database_url(url):
        url = storage_url(url)
        check_driver(url)
        with warnings.catch_warnings():  # "heartbeat_interval is an experimental feature" on every start
            warnings.simplefilter("ignore", require("optuna.exceptions", "hpo").ExperimentalWarning)
            return storages.RDBStorage(
                url, heartbeat_interval=heartbeat_interval(grace_period), grace_period=int(grace_period),
                heartbeat_stale_trial_callback=functools.partial(_report_stale_trial, int(grace_period)),
            )
    from optuna.storages.journal import JournalFileBackend

    os.makedirs(os.path.dirname(os.path.abspath(url)), exist_ok=True)
    return storages.JournalStorage(JournalFileBackend(url))


def _report_stale_trial(seconds: int, study: Any, trial: Any) -> None:
    print(f"Trial {trial.number} of {study.study_name} sent no heartbeat for more than {seconds} s (its process "
          "was killed or its machine lost): marked FAIL.", flush=True)


class StaleTrialReaper:
    """
    While active, fail the study's stale trials (no heartbeat for the grace period) every ``interval``
    seconds in a daemon thread, so a killed process's trial becomes FAIL while this process trains, not
    only when some process starts its next trial (Optuna's own check).

    :param study: the ``optuna.Study``
    :param interval: seconds between two checks; ``None``: no checks (a storage without heartbeats:
        journal file or memory)
    """

    def __init__(self, study: Any, interval: Optional[float]):
        self.study, self.interval = study, interval
        self._stop = threading.Event()
        self._thread: Optional[threading.Thread] = None

    def reap(self) -> None:
        """One check (errors of the database are left to the next check and to the trials themselves)."""
        optuna = require("optuna", "hpo")
        with warnings.catch_warnings():  # fail_stale_trials is "experimental"
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            try:
                optuna.storages.fail_stale_trials(self.study)
            except Exception as err:  # noqa: BLE001 - a lost connection must not kill the running trial
                print(f"Could not check for stale trials ({type(err).__name__}: {err}); trying again in {self.interval} s.")

    def _run(self) -> None:
        assert self.interval is not None
        while not self._stop.wait(self.interval):
            self.reap()

    def __enter__(self) -> "StaleTrialReaper":
        if self.interval is not None:
            self.reap()
            self._thread = threading.Thread(target=self._run, name="stale-trial-reaper", daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()


def make_sampler(name: str, n_startup_trials: int, seed: Optional[int] = None) -> Any:
    optuna = require("optuna", "hpo")
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if name == "tpe":
        return optuna.samplers.TPESampler(n_startup_trials=n_startup_trials, seed=seed, multivariate=True)
    raise hp.HyperparameterError(f"Unknown sampler {name!r}; choose tpe or random.")


def make_pruner(name: str, n_startup_trials: int, n_evaluations: int) -> Any:
    optuna = require("optuna", "hpo")
    if name == "median":
        return optuna.pruners.MedianPruner(n_startup_trials=n_startup_trials, n_warmup_steps=n_evaluations // 3)
    if name == "halving":
        return optuna.pruners.SuccessiveHalvingPruner(min_resource=1, reduction_factor=4, min_early_stopping_rate=0)
    if name == "none":
        return optuna.pruners.NopPruner()
    raise hp.HyperparameterError(f"Unknown pruner {name!r}; choose median, halving or none.")


class _FixedKeys:
    """A trial whose ``suggest_*`` return ``None`` (and record nothing) for the keys fixed with ``-params``."""

    def __init__(self, trial: Any, fixed: Sequence[str]):
        self.trial, self.fixed = trial, set(fixed)

    def __getattr__(self, name: str) -> Callable[..., Any]:
        suggest = getattr(self.trial, name)
        return lambda key, *args, **kwargs: None if key in self.fixed else suggest(key, *args, **kwargs)


def sample_params(
    trial: Any, algo: str, uses_edrd: bool, fixed: Sequence[str], hyperparams: Optional[Dict[str, Any]] = None
) -> Dict[str, Any]:
    """The trial's values; the keys fixed on the command line are neither sampled nor recorded. With the run's
    resolved ``hyperparams``, also the settings of the demonstration mechanisms it switches on."""
    proxy = _FixedKeys(trial, fixed)
    params = dict(SAMPLERS[algo](proxy))
    if uses_edrd:
        params.update(sample_edrd(proxy))
    if hyperparams is not None:
        params.update(sample_mechanisms(proxy, hyperparams))
    return {k: v for k, v in params.items() if v is not None}


class _SpaceRecorder:
    """Stands in for a trial: records each ``suggest_*`` call's key and range, returns a valid value."""

    def __init__(self) -> None:
        self.space: Dict[str, Any] = {}

    def suggest_categorical(self, key: str, choices: Sequence[Any]) -> Any:
        self.space[key] = list(choices)
        return choices[0]

    def suggest_float(self, key: str, low: float, high: float, log: bool = False) -> float:
        self.space[key] = (low, high)
        return low


def default_trial_params(hyperparams: Dict[str, Any], algo: str, uses_edrd: bool, fixed: Sequence[str]) -> Dict[str, Any]:
    """
    The resolved zoo values of the searched keys, as trial params (``--enqueue-default``).

    :raises HyperparameterError: naming the keys whose zoo value is outside the search space (e.g. a
        ``lin_`` schedule, or a batch size that is not one of the choices); fix them with ``-params``
    """
    recorder = _SpaceRecorder()
    SAMPLERS[algo](recorder)
    if uses_edrd:
        sample_edrd(recorder)
    sample_mechanisms(recorder, hyperparams)
    params, outside = {}, []
    for key, space in recorder.space.items():
        if key in fixed:
            continue
        block, dot, sub = key.partition(".")
        value = hyperparams[block][sub] if dot else hyperparams[key]
        if isinstance(space, list):
            ok = any(value == c and isinstance(value, bool) == isinstance(c, bool) for c in space)  # True is not 1
        else:
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and space[0] <= value <= space[1]
        params[key] = value
        if not ok:
            outside.append(f"{key}={value!r} (space: {space})")
    if outside:
        raise hp.HyperparameterError(
            "--enqueue-default: the zoo values of " + ", ".join(outside) + " are outside the search space; "
            "fix those keys with -params or leave --enqueue-default out."
        )
    return params


def zoo_entry(env: str, params: Dict[str, Any]) -> str:
    """A ready-to-paste zoo YAML entry (dotted keys become the ``edrd:`` block)."""
    entry: Dict[str, Any] = {}
    for key, value in params.items():
        block, dot, sub = key.partition(".")
        if dot:
            entry.setdefault(block, {})[sub] = value
        else:
            entry[key] = value
    return hp.dump_yaml({env: entry})


def write_trials_csv(path: str, study: Any) -> str:
    """Every trial of the study: number, state, value, the values reported, params."""
    from edrd_sb3.core.atomic import atomic_path

    trials = study.get_trials(deepcopy=False)
    param_names = sorted({k for t in trials for k in t.params})
    with atomic_path(path, suffix=".csv") as tmp:
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            writer = csv.writer(f)
            writer.writerow(["number", "state", "value", "n_evaluations", "last_step", "duration_s", *param_names])
            for t in trials:
                duration = t.duration.total_seconds() if t.duration is not None else ""
                steps = sorted(t.intermediate_values)
                writer.writerow(
                    [t.number, t.state.name, "" if t.value is None else t.value, len(steps), steps[-1] if steps else "",
                     duration, *[t.params.get(k, "") for k in param_names]]
                )
    return path


def optimize(args: argparse.Namespace, argv: Sequence[str]) -> Dict[str, Any]:
    """
    Run ``args.n_trials`` trials of the study ``args.study_name`` and print the best one as a zoo entry.

    :param args: train's parsed command line (with the ``-optimize`` flags)
    :param argv: the raw arguments (recorded in each trial's ``command.txt``)
    :return: the best trial's number, value and params, and the files written
    """
    optuna = require("optuna", "hpo")
    grace_period = int(getattr(args, "heartbeat_grace", None) or HEARTBEAT_GRACE_PERIOD)
    if grace_period < 1:
        raise hp.HyperparameterError(f"--heartbeat-grace {grace_period}: give a number of seconds >= 1.")
    base = copy.deepcopy(args)
    if base.trained_agent:
        raise hp.HyperparameterError("-optimize starts fresh trials; leave -i out.")
    hyperparams = resolve_hyperparams(copy.deepcopy(base), None)
    algo, env = hp.canonical_algo(base.algo or "ppo"), base.env
    if algo not in SAMPLERS:
        raise hp.HyperparameterError(f"No search space for {algo}; -optimize knows {', '.join(SAMPLERS)}.")
    edrd = hyperparams["edrd"]
    uses_edrd = uses_discriminator(edrd["mode"], edrd["bonus_coef"])
    fixed = fixed_keys(base.hyperparams)
    n_evaluations = max(1, int(args.n_evaluations))
    eval_freq = max(1, int(hyperparams["n_timesteps"]) // n_evaluations)
    study_name = args.study_name or f"{algo}_{env}"
    folder = os.path.join(base.log_folder, "optimize", study_name)
    optuna.logging.set_verbosity(optuna.logging.WARNING if base.verbose < 1 else optuna.logging.INFO)
    study = optuna.create_study(
        study_name=study_name,
        storage=make_storage(args.storage, grace_period),
        sampler=make_sampler(args.sampler, args.n_startup_trials),
        pruner=make_pruner(args.pruner, args.n_startup_trials, n_evaluations),
        direction="maximize",
        load_if_exists=True,
    )

    if args.enqueue_default:
        defaults = default_trial_params(hyperparams, algo, uses_edrd, fixed)
        study.enqueue_trial(defaults, user_attrs={"zoo_default": True}, skip_if_exists=True)

    def objective(trial: Any) -> float:
        params = sample_params(trial, algo, uses_edrd, fixed, hyperparams)
        trial_args = copy.deepcopy(base)
        trial_args.hyperparams = list(base.hyperparams) + [f"{k}:{v!r}" for k, v in params.items()]
        trial_args.log_folder = os.path.join(folder, f"trial_{trial.number}")
        trial_args.eval_freq, trial_args.final_eval_episodes = eval_freq, 0
        manager = ExperimentManager(trial_args, list(argv))
        manager.eval_callback_class = lambda *a, **kw: TrialEvalCallback(*a, trial=trial, **kw)
        manager.setup()
        manager.learn()
        manager.finish()
        if manager.interrupted:  # a partial run's value is not the trial's: FAIL it, run no further trial
            raise TrialInterrupted(manager.interrupted, trial.number)
        callback = manager.eval_callback
        if callback.is_pruned:
            raise optuna.TrialPruned()
        if callback.eval_idx == 0:
            callback.evaluate()  # a budget shorter than one evaluation period still gets a value
        return float(callback.last_mean_reward)

    interrupted: Optional[str] = None
    try:
        with StaleTrialReaper(study, heartbeat_interval(grace_period) if is_database_url(args.storage) else None):
            study.optimize(objective, n_trials=int(args.n_trials), gc_after_trial=True)
    except TrialInterrupted as stop:
        interrupted, stopped_trial = stop.args
    csv_path = write_trials_csv(os.path.join(folder, "trials.csv"), study)
    complete = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    result: Dict[str, Any] = {"study_name": study_name, "n_trials": len(study.trials), "trials_csv": csv_path,
                              "interrupted": interrupted}
    if interrupted:
        print(f"\nInterrupted ({interrupted}): trial {stopped_trial} is marked FAIL (the samplers skip it). " + (
            "The same command continues the study." if args.storage else
            "The study was kept in memory only; give --storage to make the next one continuable."))
    if not complete:
        print(f"No trial of {study_name} has completed yet; all trials: {csv_path}")
        return result
    best = study.best_trial
    entry = zoo_entry(env, best.params)
    from edrd_sb3.core.atomic import atomic_write_text

    entry_path = os.path.join(folder, "best.yml")
    atomic_write_text(entry_path, f"# best of {len(study.trials)} trials of {study_name}: trial {best.number}, "
                                  f"mean true team return {best.value:.4g}\n{entry}")
    print(f"\nBest trial {best.number} of {len(study.trials)}: mean true team return {best.value:.4g}")
    print(f"Zoo entry for zoo_configs/{algo}.yml (also in {entry_path}):\n\n{entry}")
    print(f"All trials: {csv_path}")
    result.update(best_number=best.number, best_value=best.value, best_params=dict(best.params), best_yml=entry_path)
    return result


def fixed_keys(items: List[str]) -> List[str]:
    """The keys of ``-params`` items (``edrd.loss:bce`` -> ``edrd.loss``)."""
    return [item.partition(":")[0].strip() for item in items]
