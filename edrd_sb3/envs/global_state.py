"""``StateInInfo``: a PettingZoo env's global ``state()`` in every agent's info, for a centralised critic.

SuperSuit's vectorised envs pass infos through (also from subprocess copies), so the state reaches
the VecEnv level without ``env_method``. After a reset every agent's info holds
``info[RESET_STATE_KEY]``, after a step ``info[STATE_KEY]``: two keys, because SuperSuit merges the
reset infos of an automatic reset into the infos of the step that ended the episode, so the
terminal state and the next episode's first state arrive together.
"""

from typing import Any, Dict, Optional

import numpy as np
from gymnasium import spaces
from pettingzoo.utils.env import ParallelEnv
from pettingzoo.utils.wrappers import BaseParallelWrapper

STATE_KEY = "state"
RESET_STATE_KEY = "reset_state"


def env_state_space(env: ParallelEnv) -> Optional[spaces.Box]:
    """
    The space of ``env.state()`` as a flat ``Box``, or ``None`` when the env has no global state.
    Calls ``state()`` once, so ``env`` must have been reset.

    :param env: a PettingZoo ParallelEnv (reset at least once)
    """
    try:
        state = np.asarray(env.state(), dtype=np.float32)
    except (NotImplementedError, AttributeError):
        return None
    space = getattr(env, "state_space", None)
    if isinstance(space, spaces.Box) and space.shape == state.shape and state.ndim == 1:
        return spaces.Box(space.low.astype(np.float32), space.high.astype(np.float32), dtype=np.float32)
    return spaces.Box(-np.inf, np.inf, shape=(state.size,), dtype=np.float32)


class StateInInfo(BaseParallelWrapper):
    """
    Put ``env.state()`` (flattened, float32) into every agent's info: ``info["reset_state"]`` after
    :meth:`reset`, ``info["state"]`` after :meth:`step`.

    :param env: a PettingZoo ParallelEnv that implements ``state()``
    """

    def __init__(self, env: ParallelEnv):
        super().__init__(env)
        self.metadata = getattr(env, "metadata", {})
        self.render_mode = getattr(env, "render_mode", None)

    def _with_state(self, infos: Dict[str, Any], key: str) -> Dict[str, Any]:
        state = np.asarray(self.env.state(), dtype=np.float32).reshape(-1)
        return {agent: {**infos.get(agent, {}), key: state} for agent in self.possible_agents}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        observations, infos = self.env.reset(seed=seed, options=options)
        return observations, self._with_state(infos, RESET_STATE_KEY)

    def step(self, actions: Dict[str, Any]):
        observations, rewards, terminations, truncations, infos = self.env.step(actions)
        return observations, rewards, terminations, truncations, self._with_state(infos, STATE_KEY)
