"""``EDRDRewardWrapper``: rewrites the team reward of each slot into the agent's EDRD share."""

import dataclasses
import warnings
from typing import Any, Dict, List, Optional, Sequence, Set, Union

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper, VecNormalize
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from edrd_sb3.core.decomposition import (
    DEFAULT_EPS,
    DEAD_SHARES,
    check_uniform_mix,
    drop_dead_shares,
    imitation_rewards,
    normalize_weights,
    potential_shaping,
    reward_shares,
    rewards_from_shares,
)
from edrd_sb3.core.layout import TeamLayout, make_layout
from edrd_sb3.core.reward_model import EDRDRewardModel
from edrd_sb3.core.schedules import check_decay, decay_weight
from edrd_sb3.envs.action_mask import strip_action_mask, unmasked_space
from edrd_sb3.data.demonstrations import Demonstrations, load_demonstrations, validate_demonstrations
from edrd_sb3.sb3.vec_env import DEFAULT_TEAM_REDUCTION, PettingZooVecEnv, active_mask, find_wrapper, team_rewards

REPAIR_HINT = (
    "build the VecEnv with edrd_sb3.make_vec_env, or pass SuperSuit's concat_vec_envs_v1(...) output through "
    "edrd_sb3.repair_vec_env(venv, n_agents=...) before wrapping it"
)

# edrd: shares from the discriminator; team: R unchanged (IPPO); uniform: every share 1/n (the
# scale of EDRD without its information); gail: -log(1 - D), R ignored; potential: R unchanged plus
# potential-based shaping from a state-only discriminator (issue 47: add to the team reward, don't split it).
REWARD_MODES = ("edrd", "team", "uniform", "gail", "potential")
# the mode whose discriminator scores observations only (its action input is one constant)
STATE_ONLY_MODES = ("potential",)


def uses_discriminator(mode: str, bonus_coef: float) -> bool:
    """Whether reward ``mode`` (with an imitation bonus of ``bonus_coef``) needs a reward model."""
    return mode in ("edrd", "gail", "potential") or bonus_coef != 0.0


def state_only(demonstrations: Demonstrations) -> Demonstrations:
    """The demonstrations with every action replaced by the one action of ``spaces.Discrete(1)``: what a
    discriminator of observations alone trains on."""
    return dataclasses.replace(demonstrations, actions=np.zeros(demonstrations.obs.shape[:2], dtype=np.int64))


def resolve_layout(
    venv: VecEnv,
    layout: Optional[TeamLayout] = None,
    n_agents: Optional[int] = None,
    agent_types: Optional[Sequence[str]] = None,
    demonstrations: Optional[Demonstrations] = None,
) -> TeamLayout:
    """
    The slot layout of ``venv``: ``layout`` if given, else the one :func:`make_vec_env` recorded, else
    built from ``n_agents`` / ``agent_types``. Without ``agent_types`` (and without a recorded layout),
    the agent names and types come from the demonstrations' ``meta`` when they list one per agent.
    """
    if layout is None:
        base = find_wrapper(venv, PettingZooVecEnv)
        if base is not None and n_agents is None and agent_types is None:
            layout = base.layout
        else:
            names = None
            meta = demonstrations.meta if demonstrations is not None else {}
            count = n_agents if n_agents is not None else (len(agent_types) if agent_types is not None else None)
            if count is None and base is not None:
                count = base.layout.n_agents
            saved_names, saved_types = meta.get("agent_names"), meta.get("agent_types")
            if saved_names is not None and len(saved_names) == count:
                names = list(saved_names)
            if agent_types is None and saved_types is not None and len(saved_types) == count:
                agent_types = list(saved_types)
            if agent_types is not None and names is None and count is not None:
                names = [f"agent_{i}" for i in range(count)]
            layout = make_layout(venv.num_envs, n_agents=count, agent_names=names, agent_types=agent_types)
    if layout.num_envs != venv.num_envs:
        raise ValueError(
            f"The layout describes {layout.num_envs} slots but the VecEnv has {venv.num_envs}; "
            f"pass the layout returned by make_vec_env for this VecEnv."
        )
    return layout


def build_reward_model(
    venv: VecEnv,
    demonstrations: Union[Demonstrations, str],
    layout: TeamLayout,
    seed: Optional[int] = None,
    observations_only: bool = False,
    **reward_model_kwargs: Any,
) -> EDRDRewardModel:
    """
    Check ``demonstrations`` against ``venv`` and build the :class:`EDRDRewardModel` that scores it.

    :param venv: the VecEnv whose slots will be scored (raw observations: below any VecNormalize)
    :param demonstrations: expert demonstrations (or the path of a ``.npz``)
    :param layout: slot layout of ``venv``
    :param seed: seed of the initial weights and of the minibatch sampling
    :param observations_only: a discriminator of observations alone (reward mode ``potential``): every action
        is the one action of ``Discrete(1)``
    :param reward_model_kwargs: ``buffer_size``, ``dead_expert_pairs`` and the keyword arguments of
        :class:`~edrd_sb3.core.discriminator.DiscriminatorSet`
    """
    if isinstance(demonstrations, str):
        demonstrations = load_demonstrations(demonstrations)
    base = find_wrapper(venv, PettingZooVecEnv)
    known_names = list(layout.agent_names) if base is not None and base.layout == layout else None
    validate_demonstrations(demonstrations, venv.observation_space, venv.action_space, layout.n_agents, known_names)
    action_space = venv.action_space
    if observations_only:
        demonstrations, action_space = state_only(demonstrations), spaces.Discrete(1)
    return EDRDRewardModel.from_demonstrations(  # the discriminator never sees an action mask
        demonstrations, layout, unmasked_space(venv.observation_space), action_space, seed=seed, **reward_model_kwargs
    )


class EDRDRewardWrapper(VecEnvWrapper):
    """
    Replace each agent's reward by its share of the team reward (EDRD, paper eq. 3 and 20).

    At every step the reward model scores each agent's (obs_t, action_t); the team reward ``R`` of
    each env copy is split as ``r_i = alpha_i * R`` with shares summing to 1, so a team's rewards
    sum to ``R``. Sits *below* ``VecNormalize`` so the discriminator sees raw observations. Every
    slot's info gets ``"team_reward"`` (the original R) and ``"reward_share"`` (alpha_i).

    :param venv: a SuperSuit-built VecEnv (e.g. from :func:`edrd_sb3.make_vec_env`)
    :param demonstrations: expert demonstrations (or the path of a ``.npz``) to build the reward
        model from; not needed with ``reward_model=`` or in the ``team``/``uniform`` modes
    :param layout: slot layout; default: the one of :func:`make_vec_env`, else built from
        ``n_agents`` / ``agent_types``
    :param mode: ``"edrd"`` (default), ``"team"`` (no rewriting: the IPPO baseline), ``"uniform"``
        (every share 1/n: the reward's scale without the decomposition's information) or
        ``"gail"`` (r_i = -log(1 - D_i), team reward ignored)
    :param sign_aware: when R < 0 split by blame (least expert-like agent pays most) instead of
        literal eq. 20; see :func:`edrd_sb3.core.decomposition.reward_shares`
    :param bonus_coef: adds ``bonus_coef * zeta_i`` to every reward (0: shares sum exactly to R); with
        ``mode="uniform"`` this is the additive form of EDRD, ``r_i = R / n + eta_t * zeta_i``
    :param bonus_decay: how the bonus's weight ``eta_t`` falls from ``bonus_coef`` to 0 at ``bonus_until``
        (``"constant"``, ``"linear"``, ``"exponential"``; see :func:`edrd_sb3.core.schedules.decay_weight`), so the
        run can hand over to R alone; :class:`~edrd_sb3.sb3.callbacks.EDRDCallback` moves it along the run
    :param bonus_until: fraction of the run after which the bonus is 0 (1: never)
    :param team_reduction: how slot rewards make the team reward, ``"mean"`` or ``"sum"``
    :param uniform_mix: with ``mode="edrd"``, the weight of uniform shares mixed into the
        discriminator's (0: the paper's shares; see :func:`edrd_sb3.core.decomposition.mix_with_uniform`)
    :param shaping_coef: with ``mode="potential"``, the weight ``beta`` of the shaping term: ``r_i = R_i + beta *
        (gamma * Phi(o'_i) - Phi(o_i))``, ``Phi = D(o)`` of a state-only discriminator, bounded in [0, 1] and flat
        where D has saturated (see
        :func:`edrd_sb3.core.decomposition.potential_shaping`)
    :param gamma: the learner's discount, which the shaping term must use to leave the optimal policies unchanged
    :param dead_shares: ``"redistribute"`` (default: the living split all of R, so shares sum to 1) or
        ``"drop"`` (modes ``edrd``/``uniform``: a dead agent's part of R is paid to no one, see
        :func:`edrd_sb3.core.decomposition.drop_dead_shares`)
    :param reward_model: an existing :class:`~edrd_sb3.core.reward_model.EDRDRewardModel`
    :param eps: clipping of D away from 0 and 1
    :param seed: seed of a reward model built here
    :param verbose: 1 to print the resolved layout (agent types and their slots)
    :param reward_model_kwargs: for a reward model built here: ``buffer_size``, ``dead_expert_pairs`` and the arguments
        of :class:`~edrd_sb3.core.discriminator.DiscriminatorSet` (``grad_penalty``, ``net_arch``, ...)
    """

    def __init__(
        self,
        venv: VecEnv,
        demonstrations: Optional[Union[Demonstrations, str]] = None,
        layout: Optional[TeamLayout] = None,
        n_agents: Optional[int] = None,
        agent_types: Optional[Sequence[str]] = None,
        mode: str = "edrd",
        sign_aware: bool = True,
        bonus_coef: float = 0.0,
        bonus_decay: str = "constant",
        bonus_until: float = 1.0,
        team_reduction: str = DEFAULT_TEAM_REDUCTION,
        uniform_mix: float = 0.0,
        dead_shares: str = "redistribute",
        shaping_coef: float = 1.0,
        gamma: float = 0.99,
        reward_model: Optional[EDRDRewardModel] = None,
        eps: float = DEFAULT_EPS,
        seed: Optional[int] = None,
        verbose: int = 0,
        **reward_model_kwargs: Any,
    ):
        super().__init__(venv)
        if mode not in REWARD_MODES:
            raise ValueError(f"Unknown reward mode {mode!r}; choose one of {REWARD_MODES}.")
        if isinstance(demonstrations, str):
            demonstrations = load_demonstrations(demonstrations)
        self.layout = resolve_layout(venv, layout, n_agents, agent_types, demonstrations)
        self.verbose = verbose
        if verbose >= 1:
            print(self.layout.describe())
        self._warned: Set[str] = set()
        self._check_chain()
        self.mode = mode
        self.sign_aware = sign_aware
        self.bonus_coef = float(bonus_coef)
        check_decay(bonus_decay, bonus_until)
        self.bonus_decay = bonus_decay
        self.bonus_until = float(bonus_until)
        self.bonus_weight = 1.0  # the schedule's factor at the current rollout (set_progress)
        self.team_reduction = team_reduction
        self.uniform_mix = check_uniform_mix(uniform_mix)  # now, not at the first step
        if dead_shares not in DEAD_SHARES:
            raise ValueError(f"dead_shares must be one of {DEAD_SHARES}, got {dead_shares!r}.")
        self.dead_shares = dead_shares
        self.shaping_coef = float(shaping_coef)
        self.gamma = float(gamma)
        self.eps = eps
        if reward_model is not None and (demonstrations is not None or reward_model_kwargs):
            raise ValueError("Pass either reward_model= or demonstrations (with its settings), not both.")
        if reward_model is None and self.uses_discriminator:
            if demonstrations is None:
                raise ValueError(
                    f"Reward mode {mode!r}{' with bonus_coef' if mode in ('team', 'uniform') else ''} needs a "
                    "discriminator: pass demonstrations (see edrd_sb3.collect_demonstrations) or reward_model=."
                )
            reward_model = build_reward_model(
                venv, demonstrations, self.layout, seed=seed, observations_only=mode in STATE_ONLY_MODES, **reward_model_kwargs
            )
        if reward_model is not None and reward_model.layout.num_envs != venv.num_envs:
            raise ValueError(
                f"The reward model scores {reward_model.layout.num_envs} slots but the VecEnv has {venv.num_envs}."
            )
        self.reward_model = reward_model
        self._last_obs: Optional[np.ndarray] = None
        self._actions: Optional[np.ndarray] = None
        self._phi: Optional[np.ndarray] = None  # potential of every slot's last observation (mode potential)

    @property
    def uses_discriminator(self) -> bool:
        return uses_discriminator(self.mode, self.bonus_coef)

    @property
    def bonus_coef_now(self) -> float:
        """The imitation bonus's weight ``eta_t`` at the current rollout."""
        return self.bonus_coef * self.bonus_weight

    def set_progress(self, progress: float) -> None:
        """Move the bonus's schedule to ``progress`` (the fraction of the run done)."""
        self.bonus_weight = decay_weight(self.bonus_decay, progress, self.bonus_until)

    def state(self) -> Dict[str, Any]:
        """What the next step reads: the slots' last observations and actions, the potentials (mode ``potential``),
        and the running state of the reward model (:meth:`EDRDRewardModel.state`)."""
        reward_model = None if self.reward_model is None else self.reward_model.state()
        return {"last_obs": self._last_obs, "actions": self._actions, "phi": self._phi, "reward_model": reward_model}

    def load_state(self, state: Dict[str, Any]) -> None:
        self._last_obs, self._actions, self._phi = state["last_obs"], state["actions"], state["phi"]
        if (state["reward_model"] is None) != (self.reward_model is None):
            raise ValueError("The saved reward wrapper state and this wrapper disagree on having a reward model.")
        if self.reward_model is not None:
            self.reward_model.load_state(state["reward_model"])

    # -- warnings about the VecEnv below -------------------------------------------------------------
    def _warn_once(self, key: str, message: str) -> None:
        if key not in self._warned:
            self._warned.add(key)
            warnings.warn(message, UserWarning, stacklevel=4)  # the caller of the wrapper or of step()

    def _check_chain(self) -> None:
        """Warn about a VecNormalize below the wrapper and a VecEnv without a working ``seed``."""
        if find_wrapper(self.venv, VecNormalize) is not None:
            self._warn_once(
                "vecnormalize",
                "A VecNormalize sits below EDRDRewardWrapper: the discriminator scores normalised observations "
                "against raw demonstrations. Put it above: VecNormalize(EDRDRewardWrapper(venv, demos)).",
            )
        base = self.venv
        while isinstance(base, VecEnvWrapper):
            base = base.venv
        if not isinstance(base, VecEnv) or not callable(getattr(base, "seed", None)):
            self._warn_once(
                "seed",
                f"The VecEnv below EDRDRewardWrapper ({type(base).__name__}) has no working seed(): PPO(seed=...) "
                f"cannot seed its episodes, so runs are not reproducible. Fix: {REPAIR_HINT}.",
            )

    def _check_step(self, dones: np.ndarray, infos: List[dict]) -> None:
        dones = np.asarray(dones)
        if dones.dtype != np.bool_:
            self._warn_once(
                "dones",
                f"The VecEnv returns dones of dtype {dones.dtype}, not bool (SuperSuit's stable_baselines3 "
                f"wrapper does this). Fix: {REPAIR_HINT}.",
            )
        ended = np.flatnonzero(dones)
        if len(ended) and any("TimeLimit.truncated" not in infos[slot] for slot in ended):
            self._warn_once(
                "truncated",
                "An episode ended without info['TimeLimit.truncated']: SB3 then treats time-limit cut-offs as "
                f"terminal and never bootstraps there. Fix: {REPAIR_HINT}.",
            )

    def seed(self, seed: Optional[int] = None) -> Sequence[Optional[int]]:
        """Seed the VecEnv below; one without a working ``seed`` gets a warning (once) instead of an error."""
        try:
            return self.venv.seed(seed)
        except AttributeError:
            if "seed" not in self._warned:
                raise
            return [None] * self.num_envs

    # -- VecEnv ------------------------------------------------------------------------------------
    def reset(self) -> VecEnvObs:
        obs = self.venv.reset()
        self._last_obs = np.array(obs, copy=True)
        self._phi = self._scores(self._last_obs) if self.mode in STATE_ONLY_MODES else None
        return obs

    def _scores(self, obs: np.ndarray) -> np.ndarray:
        """D of every slot's observation under the state-only discriminator (mode ``potential``)."""
        assert self.reward_model is not None
        return self.reward_model.score(strip_action_mask(obs, self.observation_space), np.zeros(self.num_envs, dtype=np.int64))

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.array(actions, copy=True)
        self.venv.step_async(actions)

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        if self._last_obs is None:
            raise RuntimeError("Call reset() before step() on EDRDRewardWrapper.")
        self._check_step(dones, infos)
        active = active_mask(infos)
        team_r = team_rewards(rewards, self.layout, self.team_reduction, active)
        if not np.isfinite(team_r).all():
            raise ValueError(f"The env returned a NaN/inf team reward ({team_r[~np.isfinite(team_r)][:3]}); fix the env's reward.")
        active = None if active is None else self.layout.to_teams(active)
        if self.mode in STATE_ONLY_MODES:
            new_rewards, shares = self._shape(rewards, obs, dones, active)
        else:
            new_rewards, shares = self._rewrite(rewards, team_r, active)
        for slot, info in enumerate(infos):
            info["team_reward"] = float(team_r[slot // self.layout.n_agents])
            info["reward_share"] = float(shares[slot])
        self._last_obs = np.array(obs, copy=True)
        return obs, new_rewards.astype(np.float32), dones, infos

    def _shape(self, rewards: np.ndarray, obs: np.ndarray, dones: np.ndarray, active: Optional[np.ndarray]):
        """Mode ``potential``: every slot keeps its reward, plus ``beta * (gamma * D(o') - D(o))``; the
        state-only discriminator records the observations the slots acted on. A truncated episode also takes
        ``D(o') = 0`` (the reset observation is all the VecEnv returns), which costs a little of the guarantee."""
        assert self.reward_model is not None and self._phi is not None
        slot_active = None if active is None else active.reshape(-1)
        previous = strip_action_mask(self._last_obs, self.observation_space)
        self.reward_model.record(previous, np.zeros(self.num_envs, dtype=np.int64), slot_active)
        d_next = self._scores(np.asarray(obs))  # of the reset observation where a slot's episode ended
        shaping = potential_shaping(self._phi, d_next, np.asarray(dones, dtype=bool), self.gamma, slot_active)
        self._phi = d_next
        shares = normalize_weights(np.ones((self.layout.n_teams, self.layout.n_agents)), active)
        self.reward_model.record_shares(shares, self.layout.to_teams(d_next))  # logs the mean D of living agents
        return np.asarray(rewards, np.float64) + self.shaping_coef * shaping, shares.reshape(-1)

    def _drop_dead(self, shares: np.ndarray, active: Optional[np.ndarray]) -> np.ndarray:
        return drop_dead_shares(shares, active) if self.dead_shares == "drop" else shares

    def _rewrite(self, rewards: np.ndarray, team_r: np.ndarray, active: Optional[np.ndarray]):
        n_agents = self.layout.n_agents
        if not self.uses_discriminator:
            shares = normalize_weights(np.ones((self.layout.n_teams, n_agents)), active)
            if self.mode == "team":
                return rewards, shares.reshape(-1)
            shares = self._drop_dead(shares, active)
            return (shares * team_r[:, None]).reshape(-1), shares.reshape(-1)
        assert self.reward_model is not None
        obs = strip_action_mask(self._last_obs, self.observation_space)
        d = self.layout.to_teams(self.reward_model.score(obs, self._actions))
        self.reward_model.record(obs, self._actions, None if active is None else active.reshape(-1))
        if self.mode == "gail":
            new_rewards = imitation_rewards(d, active, self.eps)
            shares = normalize_weights(np.ones_like(d), active)
        elif self.mode == "edrd":
            split = reward_shares(d, team_r, self.sign_aware, active, self.eps, self.uniform_mix)
            self.reward_model.record_shares(split, d)  # D's split among the living, before any drop
            shares = self._drop_dead(split, active)
            new_rewards = rewards_from_shares(shares, d, team_r, self.bonus_coef_now, active, self.eps)
        else:  # team or uniform, with an imitation bonus on top
            shares = normalize_weights(np.ones_like(d), active)
            base = self.layout.to_teams(np.asarray(rewards, np.float64)) if self.mode == "team" else shares * team_r[:, None]
            new_rewards = base + rewards_from_shares(np.zeros_like(d), d, team_r, self.bonus_coef_now, active, self.eps)
        return new_rewards.reshape(-1), shares.reshape(-1)
