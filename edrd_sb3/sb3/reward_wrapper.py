"""``EDRDRewardWrapper``: rewrites the team reward of each slot into the agent's EDRD share."""

from typing import Any, Dict, Optional, Sequence, Union

import numpy as np
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from edrd_sb3.core.pair_buffer import PairBuffer
from edrd_sb3.core.decomposition import DEFAULT_EPS, imitation_rewards, reward_shares, rewards_from_shares, share_entropy
from edrd_sb3.data.demonstrations import Demonstrations, load_demonstrations, validate_demonstrations
from edrd_sb3.core.discriminator import Discriminator
from edrd_sb3.core.layout import TeamLayout, make_layout
from edrd_sb3.sb3.vec_env import PettingZooVecEnv, find_wrapper, team_rewards

REWARD_MODES = ("edrd", "team", "gail")


class EDRDRewardWrapper(VecEnvWrapper):
    """
    Replace each agent's reward by its share of the team reward (EDRD, paper eq. 3 and 20).

    At every step the discriminator scores each agent's (obs_t, action_t); the team reward ``R`` of
    each env copy is split as ``r_i = alpha_i * R`` with shares summing to 1, so a team's rewards
    sum to ``R``. Sits *below* ``VecNormalize`` so the discriminator sees raw observations. Every
    slot's info gets ``"team_reward"`` (the original R) and ``"reward_share"`` (alpha_i).

    :param venv: a SuperSuit-built VecEnv (e.g. from :func:`edrd_sb3.make_vec_env`)
    :param demonstrations: expert demonstrations (or the path of a ``.npz``)
    :param layout: slot layout; default: the one of :func:`make_vec_env`, else built from
        ``n_agents`` / ``agent_types``
    :param mode: ``"edrd"`` (default), ``"team"`` (no rewriting: the IPPO baseline) or ``"gail"``
        (r_i = -log(1 - D_i), team reward ignored)
    :param sign_aware: when R < 0 split by blame (least expert-like agent pays most) instead of
        literal eq. 20; see :func:`edrd_sb3.core.decomposition.reward_shares`
    :param bonus_coef: adds ``bonus_coef * zeta_i`` to every reward (0: shares sum exactly to R)
    :param team_reward: how slot rewards make the team reward, ``"mean"`` or ``"sum"``
    :param discriminator: an existing :class:`Discriminator` (default: a new one from the demos)
    :param discriminator_kwargs: keyword arguments of :class:`Discriminator`
    :param buffer_size: how many recent (obs, action) pairs are kept for discriminator training
    :param eps: clipping of D away from 0 and 1
    """

    def __init__(
        self,
        venv: VecEnv,
        demonstrations: Union[Demonstrations, str],
        layout: Optional[TeamLayout] = None,
        n_agents: Optional[int] = None,
        agent_types: Optional[Sequence[str]] = None,
        mode: str = "edrd",
        sign_aware: bool = True,
        bonus_coef: float = 0.0,
        team_reward: str = "mean",
        discriminator: Optional[Discriminator] = None,
        discriminator_kwargs: Optional[Dict[str, Any]] = None,
        buffer_size: int = 200_000,
        eps: float = DEFAULT_EPS,
        seed=None,
    ):
        super().__init__(venv)
        if mode not in REWARD_MODES:
            raise ValueError(f"Unknown reward mode {mode!r}; choose one of {REWARD_MODES}.")
        self.layout = self._resolve_layout(venv, layout, n_agents, agent_types)
        if isinstance(demonstrations, str):
            demonstrations = load_demonstrations(demonstrations)
        validate_demonstrations(
            demonstrations, venv.observation_space, venv.action_space, self.layout.n_agents, self._known_agent_names(venv)
        )
        self.demonstrations = demonstrations
        self.mode = mode
        self.sign_aware = sign_aware
        self.bonus_coef = float(bonus_coef)
        self.team_reward = team_reward
        self.eps = eps
        self.type_names = self.layout.type_names
        self.slot_type_ids = self.layout.slot_type_ids
        self.discriminator = discriminator or Discriminator(
            venv.observation_space,
            venv.action_space,
            [self.expert_pairs(t)["obs"] for t in range(len(self.type_names))],
            [self.expert_pairs(t)["actions"] for t in range(len(self.type_names))],
            **{"seed": seed, **(discriminator_kwargs or {})},
        )
        self.pairs = PairBuffer(buffer_size, venv.observation_space.shape, venv.action_space.shape, self._action_dtype())
        self._last_obs: Optional[np.ndarray] = None
        self._actions: Optional[np.ndarray] = None
        self.entropy_sum = 0.0
        self.entropy_count = 0

    @staticmethod
    def _resolve_layout(
        venv: VecEnv, layout: Optional[TeamLayout], n_agents: Optional[int], agent_types: Optional[Sequence[str]]
    ) -> TeamLayout:
        if layout is None:
            base = find_wrapper(venv, PettingZooVecEnv)
            if base is not None and n_agents is None and agent_types is None:
                layout = base.layout
            else:
                layout = make_layout(venv.num_envs, n_agents=n_agents, agent_types=agent_types)
        if layout.num_envs != venv.num_envs:
            raise ValueError(
                f"The layout describes {layout.num_envs} slots but the VecEnv has {venv.num_envs}; "
                f"pass the layout returned by make_vec_env for this VecEnv."
            )
        return layout

    def _known_agent_names(self, venv: VecEnv) -> Optional[Sequence[str]]:
        # Agent names are only known for sure when make_vec_env built the layout.
        base = find_wrapper(venv, PettingZooVecEnv)
        return list(self.layout.agent_names) if base is not None and base.layout == self.layout else None

    def _action_dtype(self) -> np.dtype:
        return np.dtype(np.int64) if self.venv.action_space.dtype.kind in "iu" else np.dtype(np.float32)

    def expert_pairs(self, type_id: int) -> Dict[str, np.ndarray]:
        """Expert (obs, action) pairs of every agent of type ``type_id``."""
        agents = np.flatnonzero(self.layout.agent_type_ids == type_id).tolist()
        return self.demonstrations.pairs_of_agents(agents)

    @property
    def uses_discriminator(self) -> bool:
        return self.mode != "team" or self.bonus_coef != 0.0

    # -- VecEnv ------------------------------------------------------------------------------------
    def reset(self) -> VecEnvObs:
        obs = self.venv.reset()
        self._last_obs = np.array(obs, copy=True)
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.array(actions, copy=True)
        self.venv.step_async(actions)

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        if self._last_obs is None:
            raise RuntimeError("Call reset() before step() on EDRDRewardWrapper.")
        team_r = team_rewards(rewards, self.layout, self.team_reward)
        if not np.isfinite(team_r).all():
            raise ValueError(f"The env returned a NaN/inf team reward ({team_r[~np.isfinite(team_r)][:3]}); fix the env's reward.")
        active = self._active_mask(infos)
        if self.uses_discriminator:
            new_rewards, shares = self._rewrite(team_r, active)
            self.pairs.add(self._last_obs, self._actions, self.slot_type_ids)
        else:
            new_rewards, shares = rewards, np.full(self.num_envs, 1.0 / self.layout.n_agents)
        for slot, info in enumerate(infos):
            info["team_reward"] = float(team_r[slot // self.layout.n_agents])
            info["reward_share"] = float(shares[slot])
        self._last_obs = np.array(obs, copy=True)
        return obs, new_rewards.astype(np.float32), dones, infos

    def _rewrite(self, team_r: np.ndarray, active: Optional[np.ndarray]):
        if not np.isfinite(self._last_obs).all():
            raise ValueError("The env returned NaN/inf observations; the discriminator cannot score them. Fix the env.")
        d = self.discriminator.predict_proba(self._last_obs, self._actions, self.slot_type_ids)
        if not np.isfinite(d).all():
            raise FloatingPointError(
                "The discriminator produced NaN/inf scores (its weights diverged): lower its learning rate "
                "or reload a saved discriminator."
            )
        d = self.layout.to_teams(d)
        if self.mode == "gail":
            rewards = imitation_rewards(d, active, self.eps)
            shares = np.full(d.shape, 1.0 / self.layout.n_agents)
        else:
            shares = reward_shares(d, team_r, self.sign_aware, active, self.eps)
            rewards = rewards_from_shares(shares, d, team_r, self.bonus_coef, active, self.eps)
            self.entropy_sum += float(share_entropy(shares).sum())
            self.entropy_count += len(shares)
        return rewards.reshape(-1), shares.reshape(-1)

    def _active_mask(self, infos) -> Optional[np.ndarray]:
        """Agents flagged ``info["active"] = False`` by the env get share 0 (default: all active)."""
        if not any("active" in info for info in infos):
            return None
        return self.layout.to_teams(np.array([bool(info.get("active", True)) for info in infos]))

    def pop_share_entropy(self) -> Optional[float]:
        """Mean entropy of the teams' shares since the last call (``None`` if nothing was split)."""
        if self.entropy_count == 0:
            return None
        mean = self.entropy_sum / self.entropy_count
        self.entropy_sum, self.entropy_count = 0.0, 0
        return mean

