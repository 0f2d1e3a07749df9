"""Where a training run keeps its files: ``<log_folder>/<algo>/<env>_<run id>/`` (rl-zoo3 layout)."""

import glob
import os
import re
from dataclasses import dataclass
from typing import List, Optional


@dataclass(frozen=True)
class RunPaths:
    """Every file of one run folder."""

    root: str
    env: str

    @property
    def final_model(self) -> str:
        return os.path.join(self.root, f"{self.env}.zip")

    @property
    def best_model(self) -> str:
        return os.path.join(self.root, "best_model.zip")

    @property
    def best_vecnormalize(self) -> str:
        """The VecNormalize statistics at the time :meth:`best_model` was saved."""
        return os.path.join(self.root, "best_model_vecnormalize.pkl")

    def checkpoint(self, timesteps: int) -> str:
        return os.path.join(self.root, f"rl_model_{timesteps}_steps.zip")

    def checkpoint_discriminator(self, timesteps: int) -> str:
        """The discriminator saved with :meth:`checkpoint` at the same timestep."""
        return os.path.join(self.root, f"rl_model_discriminator_{timesteps}_steps.pt")

    def checkpoint_vecnormalize(self, timesteps: int) -> str:
        """The VecNormalize statistics saved with :meth:`checkpoint` (SB3 CheckpointCallback's name)."""
        return os.path.join(self.root, f"rl_model_vecnormalize_{timesteps}_steps.pkl")

    def checkpoints(self) -> List[str]:
        """Checkpoint zips, oldest first."""
        found = glob.glob(os.path.join(self.root, "rl_model_*_steps.zip"))
        return sorted(found, key=lambda p: int(re.findall(r"rl_model_(\d+)_steps", p)[-1]))

    @property
    def interrupted_model(self) -> str:
        """Saved on Ctrl-C / SIGTERM, with the matching discriminator and VecNormalize."""
        return os.path.join(self.root, "interrupted.zip")

    @property
    def vecnormalize(self) -> str:
        return os.path.join(self.root, "vecnormalize.pkl")

    def vecnormalize_of(self, model_path: str) -> Optional[str]:
        """The VecNormalize statistics saved with ``model_path`` (a checkpoint's or the best model's own),
        else the run's final ``vecnormalize.pkl``; ``None`` when none exists."""
        match = re.fullmatch(r"rl_model_(\d+)_steps\.zip", os.path.basename(model_path))
        candidates = [self.checkpoint_vecnormalize(int(match.group(1)))] if match else []
        if os.path.abspath(model_path) == os.path.abspath(self.best_model):
            candidates.append(self.best_vecnormalize)
        candidates.append(self.vecnormalize)
        return next((path for path in candidates if os.path.isfile(path)), None)

    @property
    def discriminator(self) -> str:
        return os.path.join(self.root, "discriminator.pt")

    @property
    def demonstrations(self) -> str:
        return os.path.join(self.root, "demos.npz")

    @property
    def config(self) -> str:
        return os.path.join(self.root, "config.yml")

    @property
    def args(self) -> str:
        return os.path.join(self.root, "args.yml")

    @property
    def command(self) -> str:
        return os.path.join(self.root, "command.txt")

    @property
    def monitor(self) -> str:
        return os.path.join(self.root, "monitor.csv")

    @property
    def evaluations(self) -> str:
        return os.path.join(self.root, "evaluations.npz")

    @property
    def summary(self) -> str:
        """Written by ``ExperimentManager.finish``: its presence with ``interrupted: null`` marks a finished run."""
        return os.path.join(self.root, "summary.yml")

    @property
    def tensorboard(self) -> str:
        return os.path.join(self.root, "tb")


def run_ids(log_folder: str, algo: str, env: str) -> List[int]:
    """Ids of the existing runs of ``algo`` on ``env``, ascending."""
    pattern = os.path.join(log_folder, algo, f"{glob.escape(env)}_*")
    ids = []
    for path in glob.glob(pattern):
        suffix = os.path.basename(path)[len(env) + 1 :]
        if suffix.isdigit() and os.path.isdir(path):
            ids.append(int(suffix))
    return sorted(ids)


def new_run(log_folder: str, algo: str, env: str) -> RunPaths:
    """Create the next run folder (id = last id + 1, starting at 1)."""
    ids = run_ids(log_folder, algo, env)
    root = os.path.join(log_folder, algo, f"{env}_{(ids[-1] if ids else 0) + 1}")
    os.makedirs(root, exist_ok=False)
    return RunPaths(root, env)


def find_run(log_folder: str, algo: str, env: str, exp_id: Optional[int] = 0) -> RunPaths:
    """An existing run: ``exp_id`` 0 or ``None`` means the latest."""
    ids = run_ids(log_folder, algo, env)
    if not ids:
        raise FileNotFoundError(
            f"No runs of {algo} on {env} under {log_folder!r}. Train one: python -m edrd_sb3.train --algo {algo} --env {env}"
        )
    if not exp_id:
        exp_id = ids[-1]
    if exp_id not in ids:
        raise FileNotFoundError(f"No run {env}_{exp_id} of {algo} under {log_folder!r}; existing ids: {ids}.")
    return RunPaths(os.path.join(log_folder, algo, f"{env}_{exp_id}"), env)
