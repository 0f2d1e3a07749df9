"""The MPE tasks of the paper (via the ``mpe2`` package) and their evaluation metrics."""

from typing import Dict

import numpy as np
from pettingzoo.utils.env import ParallelEnv

from edrd_sb3.envs.registry import EnvSpec, register_env

COVER_RADIUS = 0.1  # a landmark counts as covered when an agent is this close (mpe2's own threshold)


def make_spread(**kwargs) -> ParallelEnv:
    from mpe2 import simple_spread_v4

    return simple_spread_v4.parallel_env(**kwargs)


def make_communication(**kwargs) -> ParallelEnv:
    from mpe2 import simple_speaker_listener_v4

    return simple_speaker_listener_v4.parallel_env(**kwargs)


def spread_metrics(env: ParallelEnv) -> Dict[str, float]:
    """Landmarks covered and colliding agent pairs at the current step."""
    world = env.unwrapped.world
    agents = np.array([a.state.p_pos for a in world.agents])
    landmarks = np.array([lm.state.p_pos for lm in world.landmarks])
    dists = np.linalg.norm(landmarks[:, None, :] - agents[None, :, :], axis=-1)
    covered = float(np.sum(dists.min(axis=1) < COVER_RADIUS))
    pair = np.linalg.norm(agents[:, None, :] - agents[None, :, :], axis=-1)
    sizes = np.array([a.size for a in world.agents])
    touching = pair < (sizes[:, None] + sizes[None, :])
    collisions = float(np.triu(touching, k=1).sum())
    return {"landmarks_covered": covered, "collisions": collisions}


def communication_metrics(env: ParallelEnv) -> Dict[str, float]:
    """Distance from the listener to the goal landmark, and whether it is within reach."""
    world = env.unwrapped.world
    listener = world.agents[1]
    goal = world.agents[0].goal_b
    distance = float(np.linalg.norm(listener.state.p_pos - goal.state.p_pos))
    return {"final_distance": distance, "reached": float(distance < COVER_RADIUS)}


register_env(
    EnvSpec(
        name="spread",
        factory=make_spread,
        default_kwargs=dict(N=3, local_ratio=0.0, max_cycles=25, continuous_actions=False),
        expert="edrd_sb3.experts.mpe_controllers:SpreadExpert",
        episode_metrics=spread_metrics,
        description="MPE cooperative navigation: 3 agents cover 3 landmarks, pure team reward",
    )
)
register_env(
    EnvSpec(
        name="communication",
        factory=make_communication,
        default_kwargs=dict(max_cycles=25, continuous_actions=False),
        expert="edrd_sb3.experts.mpe_controllers:CommunicationExpert",
        episode_metrics=communication_metrics,
        description="MPE cooperative communication: a speaker guides a listener (heterogeneous, padded)",
    )
)
