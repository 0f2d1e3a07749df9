"""``PadSpaces``: one observation and one action space for agents whose spaces differ, in the ParallelEnv API.

A shared policy needs the same spaces for every agent. SuperSuit's ``pad_observations_v0`` and
``pad_action_space_v0`` give them, but on a ParallelEnv each goes through PettingZoo's
``parallel_to_aec`` / ``aec_to_parallel`` conversions at every step (about 70 % of the env's time on
``communication``, docs/results.md#throughput). :class:`PadSpaces` gives the same spaces and the same
values (SuperSuit's own ``homogenize_ops`` build them) with one call per step.
"""

from typing import Any, Dict, Optional, Tuple

from gymnasium import spaces
from pettingzoo.utils.env import ParallelEnv
from pettingzoo.utils.wrappers import BaseParallelWrapper
from supersuit.utils.action_transforms import homogenize_ops


def paddable(all_spaces: list) -> bool:
    """Whether ``all_spaces`` can be padded to one: all Box of one rank and dtype, or all Discrete."""
    if all(isinstance(space, spaces.Discrete) for space in all_spaces):
        return True
    first = all_spaces[0]
    return all(
        isinstance(space, spaces.Box) and len(space.shape) == len(first.shape) and space.dtype == first.dtype
        for space in all_spaces
    )


class PadSpaces(BaseParallelWrapper):
    """
    Pad every agent's observation (Box: zeros at the end) and action space (Discrete: the largest ``n``,
    an action an agent does not have means action 0; Box: the extra entries are dropped) to common spaces,
    as SuperSuit's ``pad_observations_v0`` / ``pad_action_space_v0`` do.

    :param env: a PettingZoo ParallelEnv
    :param observations: pad the observations (their spaces must be Box of one rank and dtype)
    :param actions: pad the actions (all Discrete, or all Box of one rank and dtype)
    """

    def __init__(self, env: ParallelEnv, observations: bool = True, actions: bool = True):
        super().__init__(env)
        self.metadata = getattr(env, "metadata", {})
        self.render_mode = getattr(env, "render_mode", None)
        self.possible_agents = list(env.possible_agents)
        self._obs_spaces = {a: env.observation_space(a) for a in self.possible_agents}
        self._act_spaces = {a: env.action_space(a) for a in self.possible_agents}
        obs_space = homogenize_ops.homogenize_spaces(list(self._obs_spaces.values())) if observations else None
        act_space = homogenize_ops.homogenize_spaces(list(self._act_spaces.values())) if actions else None
        self._padded_obs = {a: obs_space or self._obs_spaces[a] for a in self.possible_agents}
        self._padded_act = {a: act_space or self._act_spaces[a] for a in self.possible_agents}
        self._pad_obs, self._pad_act = observations, actions

    def observation_space(self, agent: str) -> spaces.Space:
        return self._padded_obs[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._padded_act[agent]

    def _observations(self, observations: Dict[str, Any]) -> Dict[str, Any]:
        if not self._pad_obs:
            return observations
        return {a: homogenize_ops.homogenize_observations(self._padded_obs[a], obs) for a, obs in observations.items()}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None) -> Tuple[Dict[str, Any], Dict[str, Any]]:
        observations, infos = self.env.reset(seed=seed, options=options)
        return self._observations(observations), infos

    def step(self, actions: Dict[str, Any]):
        if self._pad_act:
            actions = {a: homogenize_ops.dehomogenize_actions(self._act_spaces[a], act) for a, act in actions.items()}
        observations, rewards, terminations, truncations, infos = self.env.step(actions)
        return self._observations(observations), rewards, terminations, truncations, infos
