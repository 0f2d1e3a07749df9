"""``ExperimentManager``: everything ``python -m edrd_sb3.train`` does, as steps (rl-zoo3's pattern).

1. :meth:`~ExperimentManager.setup`: resolve the hyperparameters, get the demonstrations, build
   make_vec_env -> EDRDRewardWrapper (with its reward model) -> VecNormalize and the model. All of
   it is checked *before* the run folder exists, so a rejected start leaves nothing behind; then
   the run folder is created and ``command.txt``, ``args.yml``, ``config.yml``, ``demos.npz`` written.
2. :meth:`~ExperimentManager.learn`: optional behaviour-cloning warm start, then ``model.learn``
   with the EDRD, critic warm-up, snapshot, evaluation and stop-request callbacks; on a stop
   request or Ctrl-C a consistent snapshot is saved (the reward model saved once, by its owner).
3. :meth:`~ExperimentManager.finish`: the final evaluation on held-out episodes and the summary.
"""

import argparse
import os
import shlex
import subprocess
import sys
import time
from typing import Any, Callable, Dict, Optional, Sequence

import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import CallbackList
from stable_baselines3.common.logger import CSVOutputFormat, Logger
from stable_baselines3.common.utils import configure_logger
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from edrd_sb3.core.atomic import atomic_write_text
from edrd_sb3.core.reward_model import EDRDRewardModel
from edrd_sb3.data.demonstrations import DemonstrationError, Demonstrations, load_demonstrations, save_demonstrations
from edrd_sb3.data.recorder import collect_demonstrations, successful_note
from edrd_sb3.envs.registry import (
    evaluation_env_kwargs,
    env_folder_name,
    get_env_spec,
    import_env_modules,
    list_envs,
    make_parallel_env,
    resolved_env_kwargs,
)
from edrd_sb3.envs.action_mask import mask_slice
from edrd_sb3.sb3.action_mask import ActionMaskMixin, ActionMaskVecNormalize
from edrd_sb3.sb3.behavior_cloning import BCResult, CriticWarmupCallback, behavior_clone
from edrd_sb3.sb3.callbacks import EDRDCallback
from edrd_sb3.sb3.central_state import CentralStateVecEnv
from edrd_sb3.sb3.demo_loss import demo_loss_callback
from edrd_sb3.sb3.internals import check_dependency_internals
from edrd_sb3.sb3.recurrent import chunk_training_sequences
from edrd_sb3.sb3.reward_wrapper import STATE_ONLY_MODES, EDRDRewardWrapper, build_reward_model, uses_discriminator
from edrd_sb3.sb3.roll_in import (
    RollInCallback, RollInSchedule, attach_roll_in, attached_schedule, expert_episode_length, load_roll_in_state,
    roll_in_wrapper,
)
from edrd_sb3.sb3.shared_policy import SharedPolicyTeam
from edrd_sb3.sb3.training_state import TrainingState, exact_resume_blocker
from edrd_sb3.sb3.team_evaluation import (
    EVAL_SEED_OFFSET, TEAM_RETURN, TEST_SEED_OFFSET, TeamEvalCallback, evaluate_team_policy, map_pool_size, nan_mean, nan_std,
)
from edrd_sb3.sb3.vec_env import PettingZooVecEnv, TeamVecMonitor, find_wrapper, make_vec_env
from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.zoo.errors import ConfigurationError, explained
from edrd_sb3.zoo.runs import DEFAULT_LOG_FOLDER, RunPaths, new_run, read_run_yaml, run_log_folder, vecnormalize_for_model
from edrd_sb3.zoo.snapshots import (
    ResumePoint,
    SnapshotCallback,
    StopOnRequestCallback,
    StopRequest,
    resume_point,
    run_snapshot,
    save_snapshot,
)

# what the final evaluation also measures on the training maps of a map-pool env (summary's final_metrics train_maps_*)
TRAIN_MAPS_METRICS = (TEAM_RETURN, "success", "collision")


def git_commit() -> Optional[str]:
    """Short commit of the source tree this package runs from (``None`` outside a git checkout)."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=os.path.dirname(os.path.abspath(__file__)),
            capture_output=True, text=True, timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return (out.stdout.strip() or None) if out.returncode == 0 else None


def training_logger(
    paths: RunPaths, verbose: int, tensorboard_log: Optional[str], tb_log_name: str, fresh: bool
) -> Logger:
    """SB3's own logger for these settings (stdout when verbose, TensorBoard when asked), also writing every
    logged row to the run folder's ``progress.csv``, so the discriminator's and PPO's training statistics of a
    run stay with it whatever the verbosity (``plot --key`` draws them)."""
    logger = configure_logger(verbose, tensorboard_log, tb_log_name, reset_num_timesteps=fresh)
    logger.output_formats.append(CSVOutputFormat(paths.progress))
    return logger


def sb3_expert(
    model_path: str, vecnormalize: Optional[str] = None, deterministic: bool = True, no_norm: bool = False
) -> SharedPolicyTeam:
    """
    A saved SB3 model as the demonstrator of a whole team (``--expert model.zip``).

    :param model_path: the model zip
    :param vecnormalize: its ``vecnormalize.pkl``; default: the one saved beside it (see
        :func:`~edrd_sb3.zoo.runs.vecnormalize_for_model`, which refuses when the run was trained on
        normalised observations and none is there)
    :param deterministic: take the policy's most likely action instead of sampling
    :param no_norm: act on raw observations whatever the run was trained on
    """
    if not os.path.isfile(model_path):
        raise FileNotFoundError(f"No model at --expert {model_path!r}: give the path of a saved SB3 model .zip.")
    found = None if no_norm else vecnormalize_for_model(model_path, vecnormalize)
    if found is not None and vecnormalize is None:
        print(f"Expert {model_path} observes through {found} (found beside it).")
    return SharedPolicyTeam(model_path, deterministic=deterministic, vecnormalize=found)


def resolve_hyperparams(args: argparse.Namespace, resume: Optional[ResumePoint]) -> Dict[str, Any]:
    """Fill ``args.algo``/``args.env`` (from the run being continued, if any), import ``args.imports``
    (the continued run's too) and return the hyperparameters."""
    base = None
    args.imports = list(getattr(args, "imports", None) or [])
    args.agent_types = getattr(args, "agent_types", None)
    if resume is not None:
        saved = resume.run.read_args()
        for name in ("algo", "env"):
            given, stored = getattr(args, name), saved.get(name)
            if given is not None and stored is not None:
                if (hp.canonical_algo(given) if name == "algo" else given) != stored:
                    raise hp.HyperparameterError(
                        f"--{name} {given} does not match the run being continued ({stored}); leave --{name} out."
                    )
            setattr(args, name, given if given is not None else stored)
        if getattr(args, "seed", None) is None:  # the seed of the run being continued, so it goes on as it would have
            args.seed = saved.get("seed")
        if not args.env_kwargs and saved.get("env_kwargs_items"):
            args.env_kwargs = list(saved["env_kwargs_items"])
        # The modules that registered the env and the agent types: as the continued run had them.
        args.imports = list(dict.fromkeys([*(saved.get("imports") or []), *args.imports]))
        if args.agent_types is None and saved.get("agent_types"):
            args.agent_types = list(saved["agent_types"])
        base = resume.run.read_config() or None
    import_env_modules(args.imports)
    if getattr(args, "seed", None) is None:
        args.seed = 0
    if args.algo is None:
        args.algo = "ppo"
    if args.env is None:
        raise hp.HyperparameterError(
            f"Pass --env (one of {', '.join(list_envs())}, or your own my_pkg.my_module:make_env) or -i <run folder>."
        )
    args.algo = hp.canonical_algo(args.algo)
    get_env_spec(args.env)  # an unknown name or unusable import path fails here, saying what to pass
    overrides = hp.parse_overrides(args.hyperparams)
    if args.env_kwargs:
        overrides = hp.merge(overrides, {"env_kwargs": hp.parse_overrides(args.env_kwargs)})
    for key, value in (("n_timesteps", args.n_timesteps), ("n_envs", args.n_envs), ("bc_epochs", args.bc_epochs)):
        if value is not None:
            overrides[key] = value
    if args.reward is not None:
        overrides = hp.merge(overrides, {"edrd": {"mode": args.reward}})
    return hp.load_hyperparams(args.algo, args.env, args.conf_file, overrides, base=base)


def env_failures(env: str, env_kwargs: Dict[str, Any]) -> Any:
    """The context that reports an error raised while building or resetting ``env`` as the env's failure."""
    return explained(
        f"cannot build env {env!r} with env kwargs {env_kwargs}",
        f"check --env-kwargs against the env's defaults {get_env_spec(env).default_kwargs}",
    )


def check_env(env: str, env_kwargs: Dict[str, Any], seed: int) -> None:
    """
    Build ``env`` with ``env_kwargs`` and reset it once, before anything else builds it: a bad env kwarg is then
    reported as the env's failure, not as the failure of whatever built the env first (e.g. collecting the
    demonstrations). Registered envs draw no global random numbers, so the extra reset changes no run.
    """
    with env_failures(env, env_kwargs):
        par_env = make_parallel_env(env, env_kwargs)
        try:
            par_env.reset(seed=seed)
        finally:
            par_env.close()


class ExperimentManager:
    """
    One training run of the CLI.

    :param args: the parsed command line of ``python -m edrd_sb3.train``
    :param argv: the raw arguments (written to ``command.txt``)
    """

    #: the periodic evaluation callback's class (``zoo/optimize.py`` swaps in one that reports to a trial)
    eval_callback_class: Callable[..., TeamEvalCallback] = TeamEvalCallback

    def __init__(self, args: argparse.Namespace, argv: Sequence[str]):
        self.args = args
        self.argv = list(argv)
        self.resume: Optional[ResumePoint] = None
        self.hyperparams: Dict[str, Any] = {}
        self.paths: Optional[RunPaths] = None
        self.demonstrations: Optional[Demonstrations] = None
        self.demo_source = ""
        self.venv: Optional[VecEnv] = None
        self.wrapper: Optional[EDRDRewardWrapper] = None
        self.reward_model: Optional[EDRDRewardModel] = None
        self.model: Optional[BaseAlgorithm] = None
        self.bc_result: Optional[BCResult] = None
        self.roll_in: Optional[RollInSchedule] = None
        self.exact_blocker: Optional[str] = None  # why this run's snapshots cannot continue exactly
        self.resume_state: Optional[TrainingState] = None  # what a run continued exactly restores
        self.exact_resume = False  # the summary's exact_resume, known once learn() has saved the last snapshot
        self.summary: Dict[str, Any] = {}
        self.commit = git_commit()  # now: the checkout may move on while the run trains

    @property
    def n_timesteps(self) -> int:
        return int(self.hyperparams["n_timesteps"])

    @property
    def env_kwargs(self) -> Dict[str, Any]:
        return self.hyperparams.get("env_kwargs") or {}

    @property
    def vec_normalize(self) -> Optional[VecNormalize]:
        return self.venv if isinstance(self.venv, VecNormalize) else None

    # -- 1. setup ------------------------------------------------------------------------------------
    def setup(self) -> None:
        """Resolve, build and check everything; only then create the run folder and its files."""
        args = self.args
        check_dependency_internals()
        with explained("cannot continue that run", "pass a run folder or a model zip written by train (-i)"):
            self.resume = resume_point(args.trained_agent) if args.trained_agent else None
        if args.log_folder is None:  # a continued run goes next to the run it continues
            args.log_folder = run_log_folder(self.resume.run) if self.resume is not None else DEFAULT_LOG_FOLDER
        with explained("bad configuration", "fix the flag, -params, --conf-file or zoo entry named above"):
            self.hyperparams = resolve_hyperparams(args, self.resume)
        check_env(args.env, self.env_kwargs, args.seed)
        eval_kwargs = evaluation_env_kwargs(args.env, self.env_kwargs)
        if eval_kwargs != self.env_kwargs:  # held-out maps: the evaluations' env is built only during training
            check_env(args.env, eval_kwargs, args.seed)
        edrd = self.hyperparams["edrd"]
        needs_demos = (
            uses_discriminator(edrd["mode"], edrd["bonus_coef"]) or self.hyperparams["bc_epochs"] > 0
            or float(self.hyperparams["demo_loss"]["coef"]) > 0
        )
        with explained(
            "unusable demonstrations",
            "pass an .npz written by python -m edrd_sb3.collect for this env, or leave --demos out to collect them",
        ):
            self.demonstrations = self._get_demonstrations() if needs_demos or args.demos else None
        unused = [f"--{name.replace('_', '-')}" for name in ("expert", "min_return", "top_frac") if getattr(args, name, None) is not None]
        if unused and self.demonstrations is None:
            print(f"Note: --reward {edrd['mode']} without --bc-epochs uses no demonstrations; {', '.join(unused)} ignored.")
        self.venv = self._make_training_env()
        with explained(
            f"cannot build {args.algo} from these hyperparameters",
            "fix the algorithm's values (-params, --conf-file or the zoo entry)",
        ):
            self.model = self._make_model()
        if self.resume is not None and self.reward_model is not None:
            with explained("cannot restore the discriminator of the run being continued", "continue from a run folder instead"):
                self.reward_model.load(self.resume.snapshot.discriminator)
        self.exact_blocker = exact_resume_blocker(self.venv)
        if self.exact_blocker is not None:
            print(
                f"Warning: exact resume off ({self.exact_blocker}): a run continued from this run's snapshots ends at "
                "the same step budget, not with the same model."
            )
        if self.resume is not None and self.exact_blocker is None and self.resume.snapshot.training_state is not None:
            with explained("cannot read the training state of the run being continued", "continue from another snapshot"):
                self.resume_state = TrainingState.load(self.resume.snapshot.training_state)

        with explained("cannot create the run folder", "pass a writable log folder with -f"):
            self.paths = new_run(args.log_folder, args.algo, args.env)
            print(f"Run folder: {self.paths.root}")
            self._write_run_files()
        monitor = find_wrapper(self.venv, TeamVecMonitor)
        assert monitor is not None
        monitor.open_log(self.paths.monitor)
        if self.demonstrations is not None:
            save_demonstrations(self.paths.demonstrations, self.demonstrations)
            returns = self.demonstrations.meta.get("episode_returns")
            quality = f", expert team return {np.mean(returns):.2f}" if returns else ""
            quality += successful_note(self.demonstrations.meta)
            print(
                f"Demonstrations: {len(self.demonstrations)} joint steps ({self.demo_source}{quality}) "
                f"-> {self.paths.demonstrations}"
            )
        if self.resume is not None:
            print(f"Continuing {self.resume.snapshot.model} at {self.resume.num_timesteps} of {self.n_timesteps} timesteps.")
            if self.resume_state is None and self.exact_blocker is None and self.resume.num_timesteps < self.n_timesteps:
                print(
                    "Note: this snapshot has no training state (an older run, or an interruption during an update): "
                    "the continued run will not equal an uninterrupted one."
                )
            if self.resume.note:
                print(f"Note: {self.resume.note}")

    def _get_demonstrations(self) -> Demonstrations:
        """``--demos``, else the continued run's, else collected (``n_demos`` steps, ``--min-return`` /
        ``--top-frac`` filters) with ``--expert model.zip`` or the env's registered expert."""
        args, resume = self.args, self.resume
        expert_path = getattr(args, "expert", None)
        min_return, top_frac = getattr(args, "min_return", None), getattr(args, "top_frac", None)
        if args.demos is not None:
            if expert_path is not None or min_return is not None or top_frac is not None:
                raise DemonstrationError(
                    "--demos is used as it is: drop --expert/--min-return/--top-frac, or leave --demos out to collect "
                    "with them (or filter with python -m edrd_sb3.collect ... --min-return/--top-frac)."
                )
            self.demo_source = args.demos
            return load_demonstrations(args.demos, env=None)
        if resume is not None and os.path.isfile(resume.run.demonstrations):
            self.demo_source = resume.run.demonstrations
            return load_demonstrations(resume.run.demonstrations)
        n_demos = int(self.hyperparams["n_demos"])
        expert, kind = None, None
        if expert_path is not None:
            expert, kind = sb3_expert(expert_path), f"sb3:{expert_path}"
        elif get_env_spec(args.env).expert is None:
            edrd = self.hyperparams["edrd"]
            why = f"--reward {edrd['mode']}" if uses_discriminator(edrd["mode"], edrd["bonus_coef"]) else "--bc-epochs"
            raise DemonstrationError(
                f"{why} needs expert demonstrations and the env {args.env!r} has no built-in expert. Pass --demos "
                f"demos.npz (python -m edrd_sb3.collect --env {args.env} --expert model.zip -o demos.npz) or --expert "
                "model.zip (a trained SB3 model), register the env with EnvSpec(expert=...), or train without "
                "demonstrations: --reward team or --reward uniform (and no --bc-epochs)."
            )
        filters = "".join(
            f", {name} {value}" for name, value in (("--min-return", min_return), ("--top-frac", top_frac)) if value is not None
        )
        self.demo_source = f"{n_demos} steps collected with {'--expert ' + expert_path if expert_path else 'the built-in expert'}{filters}"
        return collect_demonstrations(
            args.env, n_demos, expert=expert, env_kwargs=self.env_kwargs, seed=args.seed, min_return=min_return,
            top_frac=top_frac, progress=args.progress, expert_kind=kind,
            successful_only=False if getattr(args, "all_episodes", False) else None,
        )

    def _make_training_env(self) -> VecEnv:
        """make_vec_env -> EDRDRewardWrapper (-> CentralStateVecEnv with ``central_state``) -> VecNormalize
        (restored when continuing a run)."""
        args, hyperparams = self.args, self.hyperparams
        wrapper_kwargs, model_kwargs, _ = hp.split_edrd(hyperparams)
        central_state = bool(hyperparams["central_state"])
        roll_in = dict(hyperparams["roll_in"])
        with explained("cannot use roll_in", "give the env a built-in expert and a success metric, or leave roll_in off"):
            par_env_wrapper = roll_in_wrapper(get_env_spec(args.env)) if roll_in.pop("enabled") else None
        with env_failures(args.env, self.env_kwargs):
            venv, layout = make_vec_env(
                args.env,
                n_envs=int(hyperparams["n_envs"]),
                seed=args.seed,
                env_kwargs=self.env_kwargs,
                num_cpus=args.num_cpus,
                agent_types=args.agent_types,
                team_reduction=wrapper_kwargs["team_reduction"],
                state_info=central_state,
                par_env_wrapper=par_env_wrapper,
                vec_backend=getattr(args, "vec_backend", "batched"),
            )
            if par_env_wrapper is not None:
                self._attach_roll_in(venv, roll_in)
            venv.reset()  # some envs check their arguments only here
        if uses_discriminator(wrapper_kwargs["mode"], wrapper_kwargs["bonus_coef"]):
            with explained("cannot build the discriminator", "fix the edrd.* settings or the demonstrations"):
                self.reward_model = build_reward_model(
                    venv, self.demonstrations, layout, seed=args.seed, device="cpu",
                    observations_only=wrapper_kwargs["mode"] in STATE_ONLY_MODES, **model_kwargs
                )
        with explained("cannot build the reward wrapper", "fix the edrd.* settings"):
            self.wrapper = EDRDRewardWrapper(
                venv, layout=layout, reward_model=self.reward_model, verbose=args.verbose,
                gamma=float(hyperparams.get("gamma", 0.99)), **wrapper_kwargs
            )
        observed: VecEnv = CentralStateVecEnv(self.wrapper, layout) if central_state else self.wrapper
        norm_kwargs = hp.normalize_kwargs(hyperparams)
        if norm_kwargs is None:
            return observed
        if self.resume is not None and self.resume.snapshot.vecnormalize is not None:
            vec_normalize = VecNormalize.load(self.resume.snapshot.vecnormalize, observed)
            vec_normalize.training = True
            return vec_normalize
        if mask_slice(observed.observation_space) is not None:  # normalise all but the action mask
            return ActionMaskVecNormalize(observed, **norm_kwargs)
        return VecNormalize(observed, **norm_kwargs)

    def _attach_roll_in(self, venv: VecEnv, settings: Dict[str, Any]) -> None:
        """The roll-in schedule shared by the env copies: the continued run's, else a fresh one starting at
        ``roll_in.horizon`` (default: the guide's own mean episode length, measured here)."""
        args = self.args
        spec = get_env_spec(args.env)
        self.roll_in = RollInSchedule(**settings, seed=args.seed)
        # a snapshot with a training state brings the env copies back with the schedule they shared (in learn),
        # unless these copies cannot be restored (SMAX keeps its episodes in JAX): then roll_in.json continues it
        restored_later = (
            self.resume is not None and self.resume.snapshot.training_state is not None and exact_resume_blocker(venv) is None
        )
        if self.resume is not None and not restored_later and load_roll_in_state(self.roll_in, self.resume.run.roll_in):
            print(f"Roll-in: continuing at horizon {self.roll_in.horizon} ({self.roll_in.guide_steps} guide steps so far).")
        elif self.roll_in.start is None and not restored_later:
            env = make_parallel_env(args.env, self.env_kwargs)
            self.roll_in.start = self.roll_in.horizon = expert_episode_length(env, spec.make_expert(env), seed=args.seed)
            print(f"Roll-in: the guide plays up to {self.roll_in.start} steps (its mean episode length) at first.")
        base = find_wrapper(venv, PettingZooVecEnv)
        assert base is not None
        attach_roll_in(base.venv, self.roll_in, spec.make_expert)

    def _make_model(self) -> BaseAlgorithm:
        args, hyperparams = self.args, self.hyperparams
        algo = hp.algo_class(args.algo)
        common = dict(device=args.device, tensorboard_log=args.tensorboard_log, verbose=args.verbose)
        if self.resume is not None:
            model = algo.load(self.resume.snapshot.model, env=self.venv, **common)
            model.set_random_seed(args.seed + model.num_timesteps)
            return self._chunked(model)
        kwargs = hp.algo_kwargs(args.algo, hyperparams)
        policy = hp.policy(args.algo, hyperparams)
        if mask_slice(self.venv.observation_space) is not None and not (
            isinstance(policy, type) and issubclass(policy, ActionMaskMixin)
        ):
            raise ConfigurationError(
                f"The env's observations carry an action mask but `policy: {hyperparams.get('policy', 'MlpPolicy')}` "
                "ignores it: use MaskedMlpPolicy / MaskedMlpLstmPolicy (or --algo mappo / rmappo)."
            )
        return self._chunked(algo(policy, self.venv, seed=args.seed, **kwargs, **common))

    def _chunked(self, model: BaseAlgorithm) -> BaseAlgorithm:
        """The model, training on sequences of ``chunk_length`` steps where the zoo asks for it (not saved with it)."""
        chunk_length = self.hyperparams.get("chunk_length")
        if chunk_length:
            chunk_training_sequences(model, model.n_steps if chunk_length == hp.CHUNK_ROLLOUT else int(chunk_length))
        return model

    def _write_run_files(self) -> None:
        """``command.txt``, ``args.yml`` and ``config.yml``, atomically. A continued run records the run
        folder it continues (``continues_run``), so ``plot`` can show the two as one curve."""
        paths, args = self.paths, self.args
        assert paths is not None
        command = " ".join(shlex.quote(a) for a in [sys.executable, "-m", "edrd_sb3.train", *self.argv])
        atomic_write_text(paths.command, command + "\n")
        saved_args = dict(vars(args))
        saved_args["env_kwargs_items"] = list(args.env_kwargs)
        saved_args["continues_run"] = None if self.resume is None else os.path.abspath(self.resume.run.root)
        atomic_write_text(paths.args, hp.dump_yaml(saved_args))
        atomic_write_text(paths.config, hp.dump_yaml(self.hyperparams))

    # -- 2. learn ------------------------------------------------------------------------------------
    def learn(self) -> None:
        """Warm start (fresh runs only), then train until ``n_timesteps`` or a stop request."""
        args, hyperparams, model, paths = self.args, self.hyperparams, self.model, self.paths
        assert model is not None and paths is not None
        bc_epochs = int(hyperparams["bc_epochs"])
        if bc_epochs > 0 and self.resume is None:
            assert self.demonstrations is not None
            bc = hyperparams["bc"]
            start = time.time()
            self.bc_result = behavior_clone(
                model,
                self.demonstrations,
                bc_epochs,
                batch_size=int(bc["batch_size"]),
                learning_rate=float(bc["learning_rate"]),
                val_fraction=float(bc["val_fraction"]),
                vec_normalize=self.vec_normalize,
                seed=args.seed,
            )
            print(self.bc_result.summary() + f" [{time.time() - start:.1f} s]")

        done_before = model.num_timesteps
        _, _, callback_kwargs = hp.split_edrd(hyperparams)
        self.edrd_callback = EDRDCallback(**callback_kwargs)
        self.eval_callback = self.eval_callback_class(
            args.env,
            env_kwargs=self.env_kwargs,
            n_eval_episodes=args.eval_episodes,
            eval_freq=args.eval_freq,
            log_path=paths.root,
            best_model_save_path=paths.root,
            seed=args.seed + EVAL_SEED_OFFSET,
            verbose=args.verbose,
        )
        if self.resume is not None and os.path.isfile(self.resume.run.evaluations):
            self.eval_callback.carry_history(self.resume.run.evaluations, self.resume.num_timesteps)
        stop = StopRequest()
        stopper = StopOnRequestCallback(stop)
        demo_loss = None
        if self.demonstrations is not None:
            demo_loss = demo_loss_callback(
                self.demonstrations, hyperparams["demo_loss"], vec_normalize=self.vec_normalize, seed=args.seed
            )
        stateful = {"edrd": self.edrd_callback, **({"demo_loss": demo_loss} if demo_loss is not None else {})}
        if self.resume_state is not None:
            with explained("cannot restore the training state of the run being continued", "continue from another snapshot"):
                self.resume_state.restore(model, stateful)
            if self.roll_in is not None:  # the env copies came back with the schedule they shared
                self.roll_in = attached_schedule(find_wrapper(self.venv, PettingZooVecEnv).venv)
                print(f"Roll-in: continuing at horizon {self.roll_in.horizon} ({self.roll_in.guide_steps} guide steps so far).")
        self.roll_in_callback = None
        if self.roll_in is not None:
            n_agents = find_wrapper(self.venv, PettingZooVecEnv).layout.n_agents
            self.roll_in_callback = RollInCallback(self.roll_in, n_agents, budget=self.n_timesteps, state_path=paths.roll_in)
        mechanisms = [c for c in (demo_loss, self.roll_in_callback) if c is not None]
        snapshots = SnapshotCallback(
            args.save_freq, paths, self.reward_model, stateful=stateful if self.exact_blocker is None else None,
            resume_state=self.resume_state, verbose=args.verbose,
        )
        callbacks = CallbackList(
            [
                snapshots,  # first: it captures the training state before any other callback's rollout start
                self.edrd_callback,
                *mechanisms,
                CriticWarmupCallback(int(hyperparams["vf_warmup_steps"]), verbose=args.verbose),
                self.eval_callback,
                stopper,
            ]
        )
        remaining = self.n_timesteps - done_before
        tb_log_name = f"{env_folder_name(args.env)}_{os.path.basename(paths.root).rpartition('_')[2]}"
        model.set_logger(training_logger(paths, args.verbose, args.tensorboard_log, tb_log_name, self.resume is None))
        self.interrupted: Optional[str] = None
        start = time.time()
        with stop:
            try:
                if remaining > 0:
                    model.learn(
                        remaining,
                        callback=callbacks,
                        reset_num_timesteps=self.resume is None,
                        progress_bar=args.progress,
                        tb_log_name=tb_log_name,
                    )
                else:
                    print(f"The model already has {done_before} >= n_timesteps={self.n_timesteps} timesteps; nothing to train.")
            except KeyboardInterrupt:
                self.interrupted = "KeyboardInterrupt"
                discarded = stopper.discard_partial_rollout()
                if discarded:
                    print(f"Discarded the {discarded} timesteps of the unfinished rollout (never trained on).")
            if stop.requested is not None and self.interrupted is None and model.num_timesteps < self.n_timesteps:
                self.interrupted = stop.requested
                discarded = stopper.discard_partial_rollout()
                if discarded:
                    print(f"Dropped the {discarded} timesteps of the unfinished rollout (never trained on).")
            # Still inside `with stop`: a SIGTERM now only repeats the request, and the atomic writes never
            # leave half a file even if a second Ctrl-C cuts the save short.
            self.wall_time = time.time() - start
            self.model_path = paths.interrupted_model if self.interrupted else paths.final_model
            state = self._interrupted_state(snapshots, stateful) if self.interrupted else None
            snapshot = run_snapshot(paths, self.model_path, self.vec_normalize is not None, exact=state is not None)
            save_snapshot(snapshot, model, self.reward_model, self.vec_normalize, state)
            self.exact_resume = (
                self.exact_blocker is None and snapshots.capture_error is None
                and (self.resume is None or self.resume_state is not None) and (state is not None or not self.interrupted)
            )
        model.logger.close()
        self.venv.close()
        self.done_before = done_before

    def _interrupted_state(self, snapshots: SnapshotCallback, stateful: Dict[str, Any]) -> Optional[TrainingState]:
        """The training state of the interrupted model: the capture at the start of the rollout the stop dropped,
        with the live objects rewound to it (VecNormalize's statistics, the reward model's pairs), so the snapshot's
        other files match it; ``None`` when the stop came during an update (the model is part-trained)."""
        state = snapshots.latest
        if state is None or state.num_timesteps != self.model.num_timesteps:
            if snapshots.stateful is not None:
                print("Note: interrupted outside a rollout (during an update): this snapshot cannot be continued exactly.")
            return None
        state.restore(self.model, stateful)
        return state

    # -- 3. finish -----------------------------------------------------------------------------------
    def finish(self) -> Dict[str, Any]:
        """Evaluate the final model on held-out episodes (unless interrupted); return the summary."""
        args, model, paths = self.args, self.model, self.paths
        assert model is not None and paths is not None
        summary: Dict[str, Any] = {
            "run_folder": paths.root,
            "model": self.model_path,
            "algo": args.algo,
            "env": args.env,
            "reward": self.hyperparams["edrd"]["mode"],
            # what the env was built with, defaults included (a default may change after the run)
            "env_kwargs_resolved": resolved_env_kwargs(args.env, self.env_kwargs),
            "num_timesteps": int(model.num_timesteps),
            "n_timesteps": self.n_timesteps,
            # the whole run so far (a resumed run adds the time of the run it continues) and this process's part
            "wall_time_s": round(self.wall_time + self.earlier_wall_time(), 1),
            "process_wall_time_s": round(self.wall_time, 1),
            "timesteps_per_s": round((model.num_timesteps - self.done_before) / max(self.wall_time, 1e-9), 1),
            "interrupted": self.interrupted,
            # continued exactly (or not continued), and its snapshots continue exactly too (docs/benchmarking.md)
            "exact_resume": self.exact_resume,
            # the roll-in guide's timesteps, which count in the budget beside the learner's
            **({"guide_timesteps": self.roll_in_callback.guide_timesteps} if self.roll_in_callback is not None else {}),
            "best_mean_team_return": (
                None if not np.isfinite(self.eval_callback.best_mean_reward) else self.eval_callback.best_mean_reward
            ),
        }
        final_metrics: Dict[str, np.ndarray] = {}
        if self.bc_result is not None:
            summary["bc_val_accuracy"] = self.bc_result.val_accuracy
        summary.update({f"discriminator_{k}": v for k, v in self.edrd_callback.last_metrics.items()})
        if self.interrupted:
            saved = [self.model_path]
            saved += [paths.discriminator] if self.reward_model is not None else []
            saved += [paths.vecnormalize] if self.vec_normalize is not None else []
            print(
                f"\nInterrupted ({self.interrupted}) at {model.num_timesteps}/{self.n_timesteps} timesteps. "
                f"Saved {', '.join(saved)}.\nContinue with: python -m edrd_sb3.train -i {paths.root}"
            )
        elif args.final_eval_episodes > 0:
            eval_kwargs = evaluation_env_kwargs(args.env, self.env_kwargs)
            results = self._evaluate_final(eval_kwargs)
            returns = results["team_return"]
            if eval_kwargs != self.env_kwargs:
                summary["final_eval_env_kwargs"] = eval_kwargs
            summary["final_mean_team_return"] = float(returns.mean())
            summary["final_std_team_return"] = float(returns.std())
            summary["final_eval_episodes"] = len(returns)
            final_metrics = {k: v for k, v in results.items() if k != TEAM_RETURN}
            if map_pool_size(args.env, eval_kwargs):
                summary["final_eval_maps"] = args.final_eval_maps
                if args.final_eval_train_maps and eval_kwargs != self.env_kwargs:
                    # the same model on its own training maps: how much of the held-out score is generalisation
                    on_train = self._evaluate_final(self.env_kwargs)
                    for name in TRAIN_MAPS_METRICS:
                        if name in on_train:
                            final_metrics[f"train_maps_{name}"] = on_train[name]
                    summary["final_train_maps_team_return"] = float(on_train[TEAM_RETURN].mean())
        self.summary = summary
        # summary.yml: what benchmark/report read (a finished run has `interrupted: null`)
        record = {**summary, "seed": args.seed, "commit": self.commit}
        record["final_metrics"] = {
            k: {"mean": nan_mean(v), "std": nan_std(v)} for k, v in final_metrics.items()
        }
        atomic_write_text(paths.summary, hp.dump_yaml(record))
        return summary

    def earlier_wall_time(self) -> float:
        """Wall time of the processes before this one (0 for a fresh run): the continued run's ``wall_time_s``."""
        if self.resume is None:
            return 0.0
        try:
            earlier = read_run_yaml(self.resume.run.summary).get("wall_time_s")
        except (OSError, ValueError):
            earlier = None
        return float(earlier or 0.0)

    def _evaluate_final(self, env_kwargs: Dict[str, Any]) -> Dict[str, np.ndarray]:
        """The final model on the final evaluation's episodes of the env built with ``env_kwargs``."""
        args = self.args
        return evaluate_team_policy(
            self.model,
            args.env,
            n_episodes=args.final_eval_episodes,
            env_kwargs=env_kwargs,
            seed=args.seed + TEST_SEED_OFFSET,
            vecnormalize=self.vec_normalize,
            each_map="auto" if args.final_eval_maps == "each" else False,
        )

    def run(self) -> Dict[str, Any]:
        """:meth:`setup`, :meth:`learn`, :meth:`finish`."""
        self.setup()
        self.learn()
        return self.finish()
