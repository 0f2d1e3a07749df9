"""GIFs of evaluation episodes: frames with the step, the team return so far and, for EDRD runs, each
agent's share alpha_i and discriminator score D_i drawn beside the frame (Pillow, extra ``gif``).
"""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from edrd_sb3.core.atomic import atomic_path
from edrd_sb3.core.decomposition import reward_shares
from edrd_sb3.core.layout import TeamLayout
from edrd_sb3.core.reward_model import EDRDRewardModel
from edrd_sb3.data.demonstrations import load_demonstrations
from edrd_sb3.envs.action_mask import strip_action_mask, unmasked_space
from edrd_sb3.envs.registry import make_parallel_env
from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.zoo.runs import RunPaths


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
    reward_model = run_reward_model(paths, model_path, env, agent_types)
    if reward_model is None:
        return None
    wrapper_kwargs = hp.split_edrd(paths.read_config())[0]
    return episode_shares(reward_model, episode, bool(wrapper_kwargs["sign_aware"]), float(wrapper_kwargs["uniform_mix"]),
                          env.observation_space(env.possible_agents[0]))


def run_reward_model(
    paths: RunPaths, model_path: str, env: Any, agent_types: Optional[Sequence[str]] = None
) -> Optional[EDRDRewardModel]:
    """The run's discriminator as it was when ``model_path`` was saved (``None`` for runs without one)."""
    discriminator = paths.discriminator
    steps = os.path.basename(model_path)
    if steps.startswith("rl_model_") and steps.endswith("_steps.zip"):
        own = paths.checkpoint_discriminator(int(steps[len("rl_model_"):-len("_steps.zip")]))
        discriminator = own if os.path.isfile(own) else discriminator
    if not (os.path.isfile(discriminator) and os.path.isfile(paths.demonstrations)):
        return None
    _, model_kwargs, _ = hp.split_edrd(paths.read_config())
    model_kwargs.pop("buffer_size", None)
    names = list(env.possible_agents)
    layout = TeamLayout(tuple(names), len(names), tuple(agent_types or ()))
    first = names[0]
    reward_model = EDRDRewardModel.from_demonstrations(
        load_demonstrations(paths.demonstrations), layout, unmasked_space(env.observation_space(first)), env.action_space(first),
        buffer_size=1, **model_kwargs,
    )
    reward_model.load(discriminator)
    return reward_model


def episode_shares(
    reward_model: EDRDRewardModel, episode: Dict[str, Any], sign_aware: bool, uniform_mix: float = 0.0,
    observation_space: Optional[Any] = None,
) -> Tuple[np.ndarray, np.ndarray]:
    """
    Shares alpha_i and scores D_i, each ``[T, n_agents]``, of a recorded episode (``obs``, ``actions``,
    ``team_rewards`` and, if the env reports it, ``active``: agents that died get share 0, as in training).

    :param observation_space: the env's per-agent observation space; an action mask it declares is cut off the
        observations before scoring, as in training (the discriminator never sees masks)
    """
    observations = strip_action_mask(episode["obs"], observation_space)  # [T, n_agents, dim], once for the episode
    scores = np.stack([reward_model.score(obs, actions) for obs, actions in zip(observations, episode["actions"])])
    team_r = np.asarray(episode["team_rewards"], dtype=np.float64)
    # the T steps as T one-team rows: reward_shares splits every row on its own
    shares = reward_shares(scores, team_r, sign_aware, episode.get("active"), uniform_mix=uniform_mix)
    return shares, scores


def make_render_env(env_name: str, env_kwargs: Dict[str, Any]) -> Any:
    """The registered env with ``render_mode="rgb_array"`` (padded like training), for recording."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")  # pygame-based renderers need no display
    return make_parallel_env(env_name, {**env_kwargs, "render_mode": "rgb_array"})
