"""Train parameter-shared agents with EDRD: ``python -m edrd_sb3.train --algo ppo --env spread``.

Pipeline: :func:`~edrd_sb3.make_vec_env` (with the team monitor) -> :class:`~edrd_sb3.EDRDRewardWrapper`
(``--reward edrd|team|gail``) -> ``VecNormalize`` (zoo ``normalize``) -> PPO / RecurrentPPO / A2C, with
:class:`~edrd_sb3.EDRDCallback` training the discriminator after each rollout and
:class:`~edrd_sb3.sb3.team_evaluation.TeamEvalCallback` scoring the true team return. Hyperparameters come
from ``zoo_configs/<algo>.yml`` < ``--conf-file`` < ``-params``; everything lands in
``<log folder>/<algo>/<env>_<id>/`` (see :mod:`edrd_sb3.zoo.runs`).

Ctrl-C or SIGTERM saves ``interrupted.zip`` with the discriminator and VecNormalize; ``-i <run folder>``
continues it (in a new run folder) up to the same ``n_timesteps``.
"""

import argparse
import os
import shlex
import sys
import time
from typing import Any, Dict, List, Optional, Sequence

import numpy as np
import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import CallbackList
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.core.atomic import atomic_write_text
from edrd_sb3.sb3.behavior_cloning import BCResult, CriticWarmupCallback, behavior_clone
from edrd_sb3.sb3.callbacks import EDRDCallback
from edrd_sb3.zoo.snapshots import (
    ResumePoint,
    SnapshotCallback,
    StopOnRequestCallback,
    StopRequest,
    resume_point,
    run_snapshot,
    save_snapshot,
)
from edrd_sb3.data.recorder import collect_demonstrations
from edrd_sb3.data.demonstrations import DemonstrationError, Demonstrations, load_demonstrations, save_demonstrations
from edrd_sb3.envs.registry import get_env_spec, list_envs
from edrd_sb3.sb3.team_evaluation import EVAL_SEED_OFFSET, TEST_SEED_OFFSET, TeamEvalCallback, evaluate_team_policy
from edrd_sb3.zoo.runs import RunPaths, new_run
from edrd_sb3.sb3.vec_env import make_vec_env
from edrd_sb3.sb3.reward_wrapper import REWARD_MODES, EDRDRewardWrapper


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m edrd_sb3.train",
        description="Train parameter-shared agents with expert-guided reward decomposition (EDRD).",
    )
    parser.add_argument("--algo", default=None, help="ppo, recurrent_ppo (alias ppo_lstm) or a2c (default: ppo)")
    parser.add_argument("--env", default=None, help=f"registered env name ({', '.join(list_envs())})")
    parser.add_argument("--env-kwargs", nargs="+", action="extend", default=[], metavar="KEY:VALUE", help="env kwargs, e.g. N:4")
    parser.add_argument("--reward", choices=REWARD_MODES, default=None, help="reward mode (default: the zoo's edrd.mode)")
    parser.add_argument("--demos", default=None, help="demonstrations .npz (default: collect with the env's expert)")
    parser.add_argument("-n", "--n-timesteps", type=int, default=None, help="total model timesteps (agent-slot steps)")
    parser.add_argument("-f", "--log-folder", default="logs", help="root of the run folders")
    parser.add_argument("--seed", type=int, default=0, help="seed of envs, model, demos and discriminator")
    parser.add_argument("--eval-freq", type=int, default=100_000, help="evaluate every that many model timesteps (<= 0: never)")
    parser.add_argument("--eval-episodes", type=int, default=10, help="team episodes per periodic evaluation")
    parser.add_argument(
        "--final-eval-episodes", type=int, default=100, help="team episodes of the final model's evaluation (0: skip)"
    )
    parser.add_argument("--save-freq", type=int, default=-1, help="checkpoint every that many model timesteps (<= 0: never)")
    parser.add_argument(
        "-params", "--hyperparams", nargs="+", action="extend", default=[], metavar="KEY:VALUE", help="override hyperparameters, e.g. n_steps:64 edrd.bonus_coef:0.1"
    )
    parser.add_argument("--conf-file", default=None, help="YAML of hyperparameters (keyed by env name, or flat)")
    parser.add_argument("-tb", "--tensorboard-log", default=None, help="TensorBoard log folder")
    parser.add_argument("-P", "--progress", action="store_true", help="show progress bars")
    parser.add_argument("--device", default="auto", help="torch device of the policy")
    parser.add_argument("-i", "--trained-agent", default=None, help="continue from a run folder or a model zip in one")
    parser.add_argument("--n-envs", type=int, default=None, help="env copies (overrides the zoo's n_envs)")
    parser.add_argument("--num-cpus", type=int, default=0, help="run env copies in that many subprocesses (0: in process)")
    parser.add_argument("--bc-epochs", type=int, default=None, help="behaviour-cloning epochs before RL (overrides the zoo)")
    parser.add_argument(
        "--num-threads",
        type=int,
        default=1,
        help="torch threads (<= 0: torch's default). 1 is fastest for these small networks: with 2 threads on "
        "2 busy cores, spinning torch threads made PPO ~17x slower here",
    )
    parser.add_argument("--verbose", type=int, default=1, help="0: quiet, 1: SB3 tables and evaluations")
    return parser


# -- configuration ---------------------------------------------------------------------------------
def _read_yaml_or_empty(path: str) -> Dict[str, Any]:
    return hp.read_yaml(path) if os.path.isfile(path) else {}


def resolve(args: argparse.Namespace, resume: Optional[ResumePoint]) -> Dict[str, Any]:
    """Fill ``args.algo``/``args.env`` (from the run being continued, if any) and return the hyperparameters."""
    base = None
    if resume is not None:
        saved = _read_yaml_or_empty(resume.run.args)
        for name in ("algo", "env"):
            given, stored = getattr(args, name), saved.get(name)
            if given is not None and stored is not None:
                if (hp.canonical_algo(given) if name == "algo" else given) != stored:
                    raise hp.HyperparameterError(
                        f"--{name} {given} does not match the run being continued ({stored}); leave --{name} out."
                    )
            setattr(args, name, given if given is not None else stored)
        if not args.env_kwargs and saved.get("env_kwargs_items"):
            args.env_kwargs = list(saved["env_kwargs_items"])
        base = _read_yaml_or_empty(resume.run.config) or None
    if args.algo is None:
        args.algo = "ppo"
    if args.env is None:
        raise hp.HyperparameterError(f"Pass --env (one of {', '.join(list_envs())}) or -i <run folder>.")
    args.algo = hp.canonical_algo(args.algo)
    get_env_spec(args.env)  # an unknown name fails here, with the known names, before a run folder exists
    overrides = hp.parse_overrides(args.hyperparams)
    if args.env_kwargs:
        overrides = hp.merge(overrides, {"env_kwargs": hp.parse_overrides(args.env_kwargs)})
    for key, value in (("n_timesteps", args.n_timesteps), ("n_envs", args.n_envs), ("bc_epochs", args.bc_epochs)):
        if value is not None:
            overrides[key] = value
    if args.reward is not None:
        overrides = hp.merge(overrides, {"edrd": {"mode": args.reward}})
    return hp.load_hyperparams(args.algo, args.env, args.conf_file, overrides, base=base)


def write_run_files(
    paths: RunPaths, args: argparse.Namespace, hyperparams: Dict[str, Any], argv: Sequence[str],
    continues: Optional[RunPaths] = None,
) -> None:
    """``command.txt``, ``args.yml`` and ``config.yml``, atomically. A continued run records the run
    folder it continues (``continues_run``), so ``plot`` can show the two as one curve."""
    command = " ".join(shlex.quote(a) for a in [sys.executable, "-m", "edrd_sb3.train", *argv])
    atomic_write_text(paths.command, command + "\n")
    saved_args = {k: v for k, v in vars(args).items()}
    saved_args["env_kwargs_items"] = list(args.env_kwargs)
    saved_args["continues_run"] = None if continues is None else os.path.abspath(continues.root)
    atomic_write_text(paths.args, hp.dump_yaml(saved_args))
    atomic_write_text(paths.config, hp.dump_yaml(hyperparams))


def get_demonstrations(
    args: argparse.Namespace, hyperparams: Dict[str, Any], paths: RunPaths, resume: Optional[ResumePoint]
) -> Demonstrations:
    """``--demos``, else the continued run's, else freshly collected with the env's expert; cached as demos.npz."""
    env_kwargs = hyperparams.get("env_kwargs") or {}
    if args.demos is not None:
        demos = load_demonstrations(args.demos, env=None)
        source = args.demos
    elif resume is not None and os.path.isfile(resume.run.demonstrations):
        demos = load_demonstrations(resume.run.demonstrations)
        source = resume.run.demonstrations
    else:
        n_demos = int(hyperparams.get("n_demos", 1000))
        demos = collect_demonstrations(args.env, n_demos, env_kwargs=env_kwargs, seed=args.seed, progress=args.progress)
        source = f"{n_demos} steps collected with the built-in expert"
    save_demonstrations(paths.demonstrations, demos)
    returns = demos.meta.get("episode_returns")
    quality = f", expert team return {np.mean(returns):.2f}" if returns else ""
    print(f"Demonstrations: {len(demos)} joint steps ({source}{quality}) -> {paths.demonstrations}")
    return demos


def make_training_env(
    args: argparse.Namespace,
    hyperparams: Dict[str, Any],
    demos: Demonstrations,
    paths: RunPaths,
    resume: Optional[ResumePoint],
) -> VecEnv:
    """make_vec_env -> EDRDRewardWrapper -> VecNormalize (restored when continuing a run)."""
    venv, layout = make_vec_env(
        args.env,
        n_envs=int(hyperparams["n_envs"]),
        seed=args.seed,
        env_kwargs=hyperparams.get("env_kwargs") or {},
        num_cpus=args.num_cpus,
        monitor_file=paths.monitor,
        team_reward=hyperparams["edrd"]["team_reward"],
    )
    wrapper_kwargs, discriminator_kwargs, _ = hp.split_edrd(hyperparams)
    discriminator_kwargs["device"] = "cpu"
    venv = EDRDRewardWrapper(venv, demos, layout=layout, discriminator_kwargs=discriminator_kwargs, seed=args.seed, **wrapper_kwargs)
    norm_kwargs = hp.normalize_kwargs(hyperparams)
    if norm_kwargs is None:
        return venv
    if resume is not None and resume.snapshot.vecnormalize is not None:
        venv = VecNormalize.load(resume.snapshot.vecnormalize, venv)
        venv.training = True
        return venv
    return VecNormalize(venv, **norm_kwargs)


def make_model(
    args: argparse.Namespace, hyperparams: Dict[str, Any], venv: VecEnv, resume: Optional[ResumePoint]
) -> BaseAlgorithm:
    algo = hp.algo_class(args.algo)
    common = dict(device=args.device, tensorboard_log=args.tensorboard_log, verbose=args.verbose)
    if resume is not None:
        model = algo.load(resume.snapshot.model, env=venv, **common)
        model.set_random_seed(args.seed + model.num_timesteps)
        return model
    kwargs = hp.algo_kwargs(args.algo, hyperparams)
    return algo(hyperparams.get("policy", "MlpPolicy"), venv, seed=args.seed, **kwargs, **common)


# -- the run ---------------------------------------------------------------------------------------
def main(argv: Optional[Sequence[str]] = None) -> Dict[str, Any]:
    """Run the CLI; returns the summary (also printed)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = make_parser().parse_args(argv)
    resume = resume_point(args.trained_agent) if args.trained_agent else None
    hyperparams = resolve(args, resume)
    if args.num_threads > 0:
        th.set_num_threads(args.num_threads)
    n_timesteps = int(hyperparams["n_timesteps"])
    paths = new_run(args.log_folder, args.algo, args.env)
    print(f"Run folder: {paths.root}")
    write_run_files(paths, args, hyperparams, argv, continues=None if resume is None else resume.run)
    if resume is not None:
        print(f"Continuing {resume.snapshot.model} at {resume.num_timesteps} of {n_timesteps} timesteps.")
        if resume.note:
            print(f"Note: {resume.note}")

    demos = get_demonstrations(args, hyperparams, paths, resume)
    venv = make_training_env(args, hyperparams, demos, paths, resume)
    wrapper = venv.venv if isinstance(venv, VecNormalize) else venv
    assert isinstance(wrapper, EDRDRewardWrapper)
    model = make_model(args, hyperparams, venv, resume)

    if resume is not None:
        # Restored here rather than by EDRDCallback(load_path=...): that only runs inside learn().
        wrapper.discriminator.load(resume.snapshot.discriminator)
    bc_result: Optional[BCResult] = None
    bc_epochs = int(hyperparams.get("bc_epochs") or 0)
    if bc_epochs > 0 and resume is None:
        bc = hyperparams["bc"]
        start = time.time()
        bc_result = behavior_clone(
            model,
            demos,
            bc_epochs,
            batch_size=int(bc["batch_size"]),
            learning_rate=float(bc["learning_rate"]),
            val_fraction=float(bc["val_fraction"]),
            vec_normalize=venv if isinstance(venv, VecNormalize) else None,
            seed=args.seed,
        )
        print(bc_result.summary() + f" [{time.time() - start:.1f} s]")

    done_before = model.num_timesteps
    _, _, callback_kwargs = hp.split_edrd(hyperparams)
    edrd_callback = EDRDCallback(**callback_kwargs, save_path=paths.discriminator, seed=args.seed + done_before)
    eval_callback = TeamEvalCallback(
        args.env,
        env_kwargs=hyperparams.get("env_kwargs") or {},
        n_eval_episodes=args.eval_episodes,
        eval_freq=args.eval_freq,
        log_path=paths.root,
        best_model_save_path=paths.root,
        seed=args.seed + EVAL_SEED_OFFSET,
        verbose=args.verbose,
    )
    if resume is not None and os.path.isfile(resume.run.evaluations):
        eval_callback.carry_history(resume.run.evaluations, resume.num_timesteps)
    stop = StopRequest()
    stopper = StopOnRequestCallback(stop)
    callbacks = CallbackList(
        [
            edrd_callback,
            CriticWarmupCallback(int(hyperparams.get("vf_warmup_steps") or 0), verbose=args.verbose),
            SnapshotCallback(args.save_freq, paths, wrapper.discriminator, verbose=args.verbose),
            eval_callback,
            stopper,
        ]
    )
    remaining = n_timesteps - done_before
    interrupted: Optional[str] = None
    start = time.time()
    with stop:
        try:
            if remaining > 0:
                model.learn(
                    remaining,
                    callback=callbacks,
                    reset_num_timesteps=resume is None,
                    progress_bar=args.progress,
                    tb_log_name=f"{args.env}_{os.path.basename(paths.root).rpartition('_')[2]}",
                )
            else:
                print(f"The model already has {done_before} >= n_timesteps={n_timesteps} timesteps; nothing to train.")
        except KeyboardInterrupt:
            interrupted = "KeyboardInterrupt"
            discarded = stopper.discard_partial_rollout()
            if discarded:
                print(f"Discarded the {discarded} timesteps of the unfinished rollout (never trained on).")
        if stop.requested is not None and interrupted is None and model.num_timesteps < n_timesteps:
            interrupted = stop.requested
        # Still inside `with stop`: a SIGTERM now only repeats the request, and the atomic writes never
        # leave half a file even if a second Ctrl-C cuts the save short.
        wall = time.time() - start
        vec_normalize = venv if isinstance(venv, VecNormalize) else None
        model_path = paths.interrupted_model if interrupted else paths.final_model
        save_snapshot(run_snapshot(paths, model_path, vec_normalize is not None), model, wrapper.discriminator, vec_normalize)
    venv.close()

    summary: Dict[str, Any] = {
        "run_folder": paths.root,
        "model": model_path,
        "algo": args.algo,
        "env": args.env,
        "reward": hyperparams["edrd"]["mode"],
        "num_timesteps": int(model.num_timesteps),
        "n_timesteps": n_timesteps,
        "wall_time_s": round(wall, 1),
        "timesteps_per_s": round((model.num_timesteps - done_before) / max(wall, 1e-9), 1),
        "interrupted": interrupted,
        "best_mean_team_return": None if not np.isfinite(eval_callback.best_mean_reward) else eval_callback.best_mean_reward,
    }
    if bc_result is not None:
        summary["bc_val_accuracy"] = bc_result.val_accuracy
    summary.update({f"discriminator_{k}": v for k, v in edrd_callback.last_metrics.items()})
    if interrupted:
        print(
            f"\nInterrupted ({interrupted}) at {model.num_timesteps}/{n_timesteps} timesteps. Saved {model_path} with "
            f"{paths.discriminator}{' and ' + paths.vecnormalize if vec_normalize is not None else ''}.\n"
            f"Continue with: python -m edrd_sb3.train -i {paths.root}"
        )
    elif args.final_eval_episodes > 0:
        results = evaluate_team_policy(
            model,
            args.env,
            n_episodes=args.final_eval_episodes,
            env_kwargs=hyperparams.get("env_kwargs") or {},
            seed=args.seed + TEST_SEED_OFFSET,
            vecnormalize=vec_normalize,
        )
        returns = results["team_return"]
        summary["final_mean_team_return"] = float(returns.mean())
        summary["final_std_team_return"] = float(returns.std())
        summary["final_eval_episodes"] = len(returns)
    print_summary(summary)
    return summary


def print_summary(summary: Dict[str, Any]) -> None:
    lines: List[str] = ["", "Summary"]
    for key, value in summary.items():
        if value is None:
            continue
        lines.append(f"  {key:28s} {value:.4g}" if isinstance(value, float) else f"  {key:28s} {value}")
    print("\n".join(lines))


def cli() -> None:
    """Entry point: configuration mistakes end with one ``error:`` line instead of a traceback."""
    try:
        main()
    except (hp.HyperparameterError, DemonstrationError, FileNotFoundError, KeyError) as err:
        message = err.args[0] if isinstance(err, KeyError) and err.args else err
        print(f"python -m edrd_sb3.train: error: {message}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    cli()
