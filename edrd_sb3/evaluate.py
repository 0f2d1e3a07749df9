"""Evaluate a trained run on the true team reward (rl-zoo3's ``enjoy``).

``python -m edrd_sb3.evaluate --algo ppo --env spread -f logs --exp-id 0 -n 10 [--load-best] [--gif out.gif]``
loads ``logs/<algo>/<env>_<id>/`` (model, ``vecnormalize.pkl``; the env, the modules that register
it and its kwargs from ``args.yml`` / ``config.yml``), plays whole team episodes with the shared
policy and prints mean +- std of the team return, the per-agent return, the episode length and the
env's metrics. ``--gif`` records one episode with the step, the team return so far and, for runs
with a discriminator, each agent's share alpha_i and discriminator score D_i drawn beside the frame.
"""

import argparse
import os
import sys
from typing import Any, Dict, List, Optional, Sequence, TextIO, Tuple

import numpy as np

from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.core.atomic import atomic_path
from edrd_sb3.core.decomposition import reward_shares
from edrd_sb3.core.layout import TeamLayout
from edrd_sb3.core.reward_model import EDRDRewardModel
from edrd_sb3.data.demonstrations import load_demonstrations
from edrd_sb3.envs.registry import env_agent_types, import_env_modules, make_parallel_env
from edrd_sb3.sb3.policies import load_model
from edrd_sb3.sb3.team_evaluation import (
    EP_LENGTH, TEAM_RETURN, TEST_SEED_OFFSET, evaluate_team_policy, nan_mean, nan_std, record_team_episode,
)
from edrd_sb3.zoo.parsing import parse_key_values
from edrd_sb3.zoo.runs import RunPaths, find_run, run_env_kwargs, run_ids, vecnormalize_for_model
from edrd_sb3.zoo.errors import run_cli


def select_model_path(
    paths: RunPaths, load_best: bool = False, load_checkpoint: Optional[int] = None, load_last_checkpoint: bool = False
) -> str:
    """
    The model zip of a run to load: the final model by default, else ``best_model.zip`` or a checkpoint.

    :param paths: the run folder
    :param load_best: the best model kept by the evaluation callback
    :param load_checkpoint: the checkpoint saved at that many timesteps
    :param load_last_checkpoint: the newest checkpoint
    """
    if sum([load_best, load_checkpoint is not None, load_last_checkpoint]) > 1:
        raise ValueError("Use at most one of --load-best, --load-checkpoint and --load-last-checkpoint.")
    if load_best:
        path, what = paths.best_model, "best model (train with --eval-freq > 0 to keep one)"
    elif load_checkpoint is not None:
        path, what = paths.checkpoint(load_checkpoint), f"checkpoint at {load_checkpoint} steps"
    elif load_last_checkpoint:
        checkpoints = paths.checkpoints()
        if not checkpoints:
            raise FileNotFoundError(f"No checkpoints in {paths.root} (train with --save-freq > 0 to save some).")
        path, what = checkpoints[-1], "last checkpoint"
    else:
        path, what = paths.final_model, "final model"
    if not os.path.isfile(path):
        present = sorted(name for name in os.listdir(paths.root) if name.endswith(".zip"))
        raise FileNotFoundError(
            f"No {what} at {path}. Models in {paths.root}: {present or 'none'}"
            " (--load-best, --load-checkpoint N or --load-last-checkpoint pick another)."
        )
    return path


def _summary_cells(name: str, values: np.ndarray) -> Tuple[str, str, str, str]:
    values = np.asarray(values, dtype=np.float64)
    if not np.isfinite(values).any():
        return name, "n/a", "n/a", "n/a"
    return name, f"{nan_mean(values):.3f} +- {nan_std(values):.3f}", f"{np.nanmin(values):.3f}", f"{np.nanmax(values):.3f}"


def format_table(results: Dict[str, np.ndarray], title: str) -> str:
    """
    A plain-text table of mean +- std, min and max of every result over the episodes.

    The team return is the mean over agents of the step rewards summed over the episode, so the
    per-agent return equals it; the header says so.
    """
    rows = [
        (TEAM_RETURN.replace("_", " "), results[TEAM_RETURN]),
        ("per-agent return (= team return)", results[TEAM_RETURN]),
        ("episode length", results[EP_LENGTH]),
    ]
    rows += [(name, values) for name, values in results.items() if name not in (TEAM_RETURN, EP_LENGTH)]
    header = ("metric", "mean +- std", "min", "max")
    cells = [header] + [_summary_cells(name, values) for name, values in rows]
    widths = [max(len(row[i]) for row in cells) for i in range(len(header))]
    lines = ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths))) for row in cells]
    rule = "  ".join("-" * w for w in widths)
    note = (
        "team return = sum over steps of the mean of the agents' env rewards (never the decomposed reward); "
        "under this mean convention the per-agent return equals the team return"
    )
    return "\n".join([title, note, rule, lines[0], rule, *lines[1:], rule])


def save_gif(frames: List[np.ndarray], path: str, fps: float = 10.0) -> str:
    """Write ``frames`` (H x W x 3 uint8) as a looping GIF, atomically; needs Pillow (extra ``gif``)."""
    try:
        from PIL import Image
    except ImportError as err:
        raise ImportError("Writing a GIF needs Pillow: pip install 'edrd_sb3[gif]' (or pip install pillow).") from err
    if not frames:
        raise ValueError("No frames to write.")
    images = [Image.fromarray(np.asarray(frame, dtype=np.uint8)) for frame in frames]
    with atomic_path(path, suffix=".gif") as tmp:
        images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0)
    return path


SHARE_COLOR = (31, 119, 180)
SCORE_COLOR = (255, 127, 14)
MIN_FRAME_HEIGHT = 240  # smaller renders are scaled up (nearest neighbour) so the overlay text is legible


def annotate_frames(
    frames: Sequence[np.ndarray],
    agent_names: Sequence[str],
    team_rewards: Sequence[float],
    shares: Optional[np.ndarray] = None,
    scores: Optional[np.ndarray] = None,
) -> List[np.ndarray]:
    """
    Draw a panel beside every frame: the step, the team return so far and, when given, each
    agent's share alpha_i and discriminator score D_i as small bars next to its label. Needs Pillow.

    :param frames: one rendered frame per step (H x W x 3 uint8)
    :param agent_names: the agents, in ``possible_agents`` order
    :param team_rewards: the team reward of every step
    :param shares: alpha of every step and agent, ``[T, n_agents]`` (``None``: no bars)
    :param scores: D of every step and agent, ``[T, n_agents]``
    :return: the annotated frames (wider than the originals)
    """
    try:
        from PIL import Image, ImageDraw, ImageFont
    except ImportError as err:
        raise ImportError("Writing a GIF needs Pillow: pip install 'edrd_sb3[gif]' (or pip install pillow).") from err
    returns = np.cumsum(np.asarray(team_rewards, dtype=np.float64))
    out = []
    for t, frame in enumerate(frames):
        image = Image.fromarray(np.asarray(frame, dtype=np.uint8)).convert("RGB")
        if image.height < MIN_FRAME_HEIGHT:
            scale = -(-MIN_FRAME_HEIGHT // image.height)
            image = image.resize((image.width * scale, image.height * scale), Image.NEAREST)
        size = max(10, image.height // 30)
        font = ImageFont.load_default(size=size)
        line = size + 4
        bar_w = 6 * size
        label_w = max(int(font.getlength(name)) for name in agent_names) + size
        bars_w = label_w + bar_w + int(font.getlength("share 0.00")) + size
        panel_w = max(bars_w, int(font.getlength("team return -0000.00")) + size)
        rows = 2 + (2 * len(agent_names) if shares is not None else len(agent_names))
        canvas = Image.new("RGB", (image.width + panel_w, max(image.height, (rows + 2) * line)), "white")
        canvas.paste(image, (0, 0))
        draw = ImageDraw.Draw(canvas)
        x, y = image.width + size // 2, size // 2
        draw.text((x, y), f"step {t + 1}/{len(frames)}", fill="black", font=font)
        draw.text((x, y + line), f"team return {returns[t]:.2f}", fill="black", font=font)
        y += 2 * line + size // 2
        for i, name in enumerate(agent_names):
            draw.text((x, y), name, fill="black", font=font)
            if shares is not None:
                bars = [("share", shares[t, i], SHARE_COLOR)] + ([("D", scores[t, i], SCORE_COLOR)] if scores is not None else [])
                for k, (symbol, value, color) in enumerate(bars):
                    top = y + k * line
                    left = x + label_w
                    draw.rectangle([left, top + 2, left + bar_w, top + size], outline=(200, 200, 200))
                    draw.rectangle([left, top + 2, left + int(round(bar_w * float(np.clip(value, 0, 1)))), top + size], fill=color)
                    draw.text((left + bar_w + size // 2, top), f"{symbol} {value:.2f}", fill=color, font=font)
                y += 2 * line
            else:
                y += line
        out.append(np.asarray(canvas))
    return out


def edrd_overlay(
    paths: RunPaths, model_path: str, env: Any, episode: Dict[str, Any], agent_types: Optional[Sequence[str]] = None
) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """
    Shares alpha_i and discriminator scores D_i of every step of a recorded episode, from the run's
    ``discriminator.pt`` (a checkpoint's own when ``model_path`` is one) and ``demos.npz``; ``None`` for
    runs without a discriminator.

    :param paths: the run folder
    :param model_path: the model the episode was played with
    :param env: the (padded) ParallelEnv the episode was played in
    :param episode: what :func:`record_team_episode` returned
    :param agent_types: the types the run was trained with (default: the env's registration, else the names)
    :return: ``(shares, scores)``, each ``[T, n_agents]``
    """
    discriminator = paths.discriminator
    steps = os.path.basename(model_path)
    if steps.startswith("rl_model_") and steps.endswith("_steps.zip"):
        own = paths.checkpoint_discriminator(int(steps[len("rl_model_"):-len("_steps.zip")]))
        discriminator = own if os.path.isfile(own) else discriminator
    if not (os.path.isfile(discriminator) and os.path.isfile(paths.demonstrations)):
        return None
    wrapper_kwargs, model_kwargs, _ = hp.split_edrd(paths.read_config())
    model_kwargs.pop("buffer_size", None)
    names = list(env.possible_agents)
    layout = TeamLayout(tuple(names), len(names), tuple(agent_types or ()))
    first = names[0]
    reward_model = EDRDRewardModel.from_demonstrations(
        load_demonstrations(paths.demonstrations), layout, env.observation_space(first), env.action_space(first),
        buffer_size=1, **model_kwargs,
    )
    reward_model.load(discriminator)
    scores = np.stack([reward_model.score(obs, actions) for obs, actions in zip(episode["obs"], episode["actions"])])
    team_r = np.asarray(episode["team_rewards"], dtype=np.float64)
    shares = np.concatenate(
        [reward_shares(scores[t : t + 1], team_r[t : t + 1], sign_aware=bool(wrapper_kwargs["sign_aware"])) for t in range(len(scores))]
    )
    return shares, scores


def make_render_env(env_name: str, env_kwargs: Dict[str, Any]) -> Any:
    """The registered env with ``render_mode="rgb_array"`` (padded like training), for recording."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")  # pygame-based renderers need no display
    return make_parallel_env(env_name, {**env_kwargs, "render_mode": "rgb_array"})


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m edrd_sb3.evaluate", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--algo", required=True, help="algorithm of the run: ppo, a2c, recurrent_ppo (alias ppo_lstm), mappo, rmappo")
    parser.add_argument(
        "--env", required=True,
        help="the env the run was trained on: registry name (spread), import path (my_pkg.my_module:make_env) or the "
             "env part of the run folder's name",
    )
    parser.add_argument(
        "--import", dest="imports", action="append", default=[], metavar="MODULE",
        help="import this module (which registers envs) first; the run's own --import modules are imported anyway",
    )
    parser.add_argument("-f", "--log-folder", default="logs", help="root of the run folders")
    parser.add_argument("--exp-id", type=int, default=0, help="run id (0: the latest)")
    parser.add_argument("--load-best", action="store_true", help="load best_model.zip")
    parser.add_argument("--load-checkpoint", type=int, default=None, metavar="N", help="load rl_model_N_steps.zip")
    parser.add_argument("--load-last-checkpoint", action="store_true", help="load the newest checkpoint")
    parser.add_argument("-n", "--n-episodes", type=int, default=10, help="number of team episodes")
    parser.add_argument("--seed", type=int, default=None,
                        help="episode k is reset with seed + k (default: the run's --seed + 10000, the episodes of "
                             "train's final evaluation, never those of the demonstrations)")
    parser.add_argument("--stochastic", action="store_true", help="sample actions instead of the most likely one")
    parser.add_argument("--gif", default=None, metavar="OUT.gif", help="also record one episode to this GIF")
    parser.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY:VALUE",
                        help="env overrides on top of the run's own, e.g. N:4")
    parser.add_argument("--no-norm", action="store_true",
                        help="act on raw observations even if the run was trained on normalised ones")
    parser.add_argument("--device", default="auto", help="torch device of the policy")
    return parser


def main(argv: Optional[Sequence[str]] = None, out: TextIO = sys.stdout) -> Dict[str, np.ndarray]:
    args = make_parser().parse_args(argv)
    if args.n_episodes < 1:
        raise ValueError(f"-n/--n-episodes must be at least 1, got {args.n_episodes}.")
    try:
        args.algo = hp.canonical_algo(args.algo)
    except hp.HyperparameterError as err:
        raise ValueError(str(err)) from None
    paths = find_run(args.log_folder, args.algo, args.env, args.exp_id)
    if not args.exp_id:  # the latest run that holds the model asked for
        for run_id in reversed(run_ids(args.log_folder, args.algo, args.env)):
            paths = find_run(args.log_folder, args.algo, args.env, run_id)
            try:
                select_model_path(paths, args.load_best, args.load_checkpoint, args.load_last_checkpoint)
                break
            except FileNotFoundError:
                print(f"Skipping {paths.root}: it holds no such model (a run that was stopped or refused).", file=out)
    saved = paths.read_args()
    # The env as train saw it: the modules that registered it, its name or import path, its kwargs.
    import_env_modules(list(dict.fromkeys([*(saved.get("imports") or []), *args.imports])))
    env = str(saved.get("env") or args.env)
    model_path = select_model_path(paths, args.load_best, args.load_checkpoint, args.load_last_checkpoint)
    env_kwargs = {**run_env_kwargs(paths), **parse_key_values(args.env_kwargs)}
    vecnormalize = None if args.no_norm else vecnormalize_for_model(model_path)
    model = load_model(model_path, args.algo, device=args.device)
    deterministic = not args.stochastic
    if args.seed is None:
        args.seed = int(saved.get("seed") or 0) + TEST_SEED_OFFSET
    results = evaluate_team_policy(
        model, env, n_episodes=args.n_episodes, env_kwargs=env_kwargs, seed=args.seed,
        deterministic=deterministic, vecnormalize=vecnormalize,
    )
    title = (
        f"{args.algo} on {env}: {model_path}"
        f"{' (+ ' + os.path.basename(vecnormalize) + ')' if vecnormalize else ''}, {args.n_episodes} "
        f"{'deterministic' if deterministic else 'stochastic'} episodes, seeds {args.seed}..{args.seed + args.n_episodes - 1}"
    )
    print(format_table(results, title), file=out)
    if args.gif is not None:
        render_env = make_render_env(env, env_kwargs)
        try:
            episode = record_team_episode(model, render_env, seed=args.seed, deterministic=deterministic, vecnormalize=vecnormalize)
            names = list(render_env.possible_agents)
            overlay = edrd_overlay(paths, model_path, render_env, episode, env_agent_types(env, names, saved.get("agent_types")))
        finally:
            render_env.close()
        shares, scores = overlay if overlay is not None else (None, None)
        frames = annotate_frames(episode["frames"], names, episode["team_rewards"], shares, scores)
        fps = float(render_env.metadata.get("render_fps", 10) or 10)
        save_gif(frames, args.gif, fps=fps)
        what = "step, team return" + (", alpha_i and D_i per agent" if overlay is not None else "")
        print(
            f"Saved {len(frames)} frames ({what}; team return {episode[TEAM_RETURN]:.2f}) to {args.gif}", file=out
        )
    return results


def cli() -> None:
    """Entry point: a mistake ends with one ``error:`` line and exit code 2 (``EDRD_TRACEBACK=1`` shows the traceback)."""
    run_cli(main, "python -m edrd_sb3.evaluate")


if __name__ == "__main__":
    cli()
