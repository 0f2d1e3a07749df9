"""The ``edrd:``, ``bc:``, ``demo_loss:`` and ``roll_in:`` blocks of a zoo entry as typed settings.

:class:`EDRDConfig` holds the paper's settings of EDRD and those measured to matter; :class:`EDRDAblations`, a
group of it, the knobs whose other values were measured and not adopted (they stay for ablations, spelled in
the block like the rest: ``-params edrd.uniform_mix:0.5``). Defaults are read from the constructors the settings
go to, so the zoo and the Python API agree. The docs tables are made here too::

    python -m edrd_sb3.zoo.edrd_config --markdown          # print every table
    python -m edrd_sb3.zoo.edrd_config --update docs/*.md  # rewrite the tables between their markers
"""

import argparse
import dataclasses
import re
import sys
from typing import Any, Dict, List, Optional, Sequence, Type, Union

from edrd_sb3.core.decomposition import DEAD_SHARES
from edrd_sb3.core.discriminator import LOSSES, DiscriminatorSet
from edrd_sb3.core.reward_model import DEAD_EXPERT_PAIRS, EDRDRewardModel
from edrd_sb3.core.schedules import DECAYS
from edrd_sb3.sb3.behavior_cloning import behavior_clone
from edrd_sb3.sb3.callbacks import EDRDCallback
from edrd_sb3.sb3.demo_loss import DemoLossCallback
from edrd_sb3.sb3.reward_wrapper import REWARD_MODES, EDRDRewardWrapper
from edrd_sb3.sb3.roll_in import RollInSchedule
from edrd_sb3.sb3.vec_env import TEAM_REDUCTIONS
from edrd_sb3.zoo.parsing import linear_schedule_start
from edrd_sb3.zoo.settings import (
    Values,
    as_block,
    boolean,
    group,
    kwargs_for,
    layer_widths,
    markdown_table,
    null,
    number,
    one_of,
    read_block,
    setting,
    signature_defaults,
)

# The constructors the ``edrd:`` settings go to (the keys of :func:`split_edrd`'s three dicts).
WRAPPER, REWARD_MODEL, CALLBACK = "wrapper", "reward_model", "callback"
_WRAPPER = signature_defaults(EDRDRewardWrapper.__init__)
_D = {**signature_defaults(DiscriminatorSet.__init__), **signature_defaults(EDRDRewardModel.__init__)}
_FROM_DEMOS = signature_defaults(EDRDRewardModel.from_demonstrations)
_CALLBACK = signature_defaults(EDRDCallback.__init__)

SCHEDULE = Values(
    lambda v: isinstance(v, str) and linear_schedule_start(v) is not None, "a schedule such as lin_3e-4 (3e-4 to 0 over the run)"
)
RESULTS = "[results](results.md)"
UNTIL = number(0, 1, low_open=True)


@dataclasses.dataclass
class EDRDAblations:
    """Settings of ``edrd:`` whose other values were measured and not adopted: none was better than the default
    on every seed run, nor better than the team reward or uniform shares on the same cells (docs/results.md).
    For ablations."""

    sign_aware: bool = setting(
        _WRAPPER["sign_aware"],
        "When R < 0, split by blame (the least expert-like agent pays most); `false` is eq. 20 for every sign. "
        "`false` on formation-32-0.15 (rmappo, 2M): 0 % success, every episode a collision after 5 steps (sign-aware: "
        f"0 %, 46 % collisions) ({RESULTS})",
        boolean(), WRAPPER,
    )
    loss: str = setting(
        _D["loss"],
        "D's loss. A sharp `bce` D (40 updates, lr 1e-3) saturated at 0.99 / 0.017 and scored −32.1 against the "
        f"team reward's −31.9 at the same PPO settings (spread, 1M, BC) ({RESULTS})",
        one_of(LOSSES), REWARD_MODEL,
    )
    min_feature_std: float = setting(
        _D["min_feature_std"],
        "Floor of the demonstrations' feature std in D's input normalisation. `1.0` left EDRD at 0 % success on "
        f"formation-32-0.05 and at 9.4 % won on SMAX 3m (dead pairs out), as 0.01 did (one seed each) ({RESULTS})",
        number(0, low_open=True), REWARD_MODEL,
    )
    uniform_mix: float = setting(
        _WRAPPER["uniform_mix"],
        "Mode `edrd`: weight `m` of uniform shares mixed into D's, `alpha_i = (1 - m) zeta_i / sum_j zeta_j + m / n`. "
        f"`0.5` on formation-32-0.15: 0 % success, 98 % collisions, where uniform shares reach 64 % ({RESULTS})",
        number(0, 1), WRAPPER,
    )
    dead_shares: str = setting(
        _WRAPPER["dead_shares"],
        "A dead agent's part of R: `redistribute` (the living split all of R) or `drop` (paid to no one; modes "
        "`edrd`, `uniform`). `drop` on SMAX 3m (MAPPO, seeds 0 / 1): EDRD won 66 / 41 % at 3M (59 / 78 % "
        f"redistributed, at 6M), 22 and 41 points under uniform shares with `drop` ({RESULTS})",
        one_of(DEAD_SHARES), WRAPPER,
    )
    dead_expert_pairs: str = setting(
        _FROM_DEMOS["dead_expert_pairs"],
        "Where the pairs of dead expert units go: D's input statistics and training set (`keep`), neither (`drop`) "
        "or one (`normalise_only`, `train_only`). SMAX 3m (MAPPO, seeds 0 / 2): `keep` won 59 / 44 %, `drop` 9 / 6 %, "
        f"`train_only` 50 / 38 %, `normalise_only` 66 / 9 % ({RESULTS})",
        one_of(DEAD_EXPERT_PAIRS), REWARD_MODEL,
    )
    train_until: Optional[int] = setting(
        _CALLBACK["train_until"],
        "Freeze D once the run has this many timesteps. Frozen at 2.5M on formation-64-0.15 (rmappo, 5M): 0.25 "
        "held-out success against plain EDRD's 0.08 and uniform shares' 0.36 on seed 0; on seed 1, which never "
        f"learns to finish, agents on goal at the end fell from 0.12 to 0.01 ({RESULTS})",
        number(0, whole=True, unit="timesteps") | null("never freeze"), CALLBACK,
    )
    max_accuracy: Optional[float] = setting(
        _CALLBACK["max_accuracy"],
        "Skip a round of D's training while D already tells the rollout's pairs from the expert's with this "
        "accuracy. `0.9` on formation-64-0.15 (3 seeds): 0.28 success against plain EDRD's 0.17, intervals "
        f"overlapping, and MAPPO + team's 0.39 ({RESULTS})",
        number(0.5, 1, low_open=True) | null("always train"), CALLBACK,
    )


@dataclasses.dataclass
class EDRDConfig:
    """The ``edrd:`` block: the reward mode and decomposition (``EDRDRewardWrapper``), the discriminator and its
    pair buffer (``DiscriminatorSet``, ``EDRDRewardModel``) and its training (``EDRDCallback``)."""

    mode: str = setting(
        _WRAPPER["mode"],
        "How each agent's reward is made: `edrd` splits R by D's shares (paper eq. 20), `team` keeps R (IPPO), "
        "`uniform` pays R / n, `gail` pays `-log(1 - D)` alone, `potential` keeps R and adds shaping from a "
        "state-only D ([demonstrations](demonstrations.md)). Also `--reward`",
        one_of(REWARD_MODES), WRAPPER,
    )
    team_reduction: str = setting(
        _WRAPPER["team_reduction"],
        "How a team's slot rewards make R: `mean` (MPE gives every agent R) or `sum` (an env that splits R already)",
        one_of(TEAM_REDUCTIONS), WRAPPER,
    )
    shaping_coef: float = setting(
        _WRAPPER["shaping_coef"],
        "Mode `potential`: the weight beta of the shaping term `beta (gamma D(o') - D(o))`; `train -optimize` "
        "searches 0.1–10",
        number(), WRAPPER,
    )
    bonus_coef: float = setting(
        _WRAPPER["bonus_coef"],
        "Adds `eta_t zeta_i` (`eta_0 = bonus_coef`, `zeta_i = -log(1 - D_i)`) to every reward, in any mode (the rewards "
        "then no longer sum to R); with `--reward uniform` the additive form of EDRD, `R / n + eta_t zeta_i` "
        f"([demonstrations](demonstrations.md)). `0.3` (20 D updates): −31.3 against the team reward's −30.5 (spread, "
        f"1M, BC) ({RESULTS})",
        number(), WRAPPER,
    )
    bonus_decay: str = setting(
        _WRAPPER["bonus_decay"], "How the bonus's weight `eta_t` falls from `bonus_coef` to 0 at `bonus_until`", one_of(DECAYS), WRAPPER
    )
    bonus_until: float = setting(_WRAPPER["bonus_until"], "Fraction of the run after which the bonus is 0", UNTIL, WRAPPER)
    net_arch: List[int] = setting(_D["net_arch"], "D's hidden layers (one MLP per agent type; paper: two of 64)", layer_widths(), REWARD_MODEL)
    learning_rate: Union[float, str] = setting(
        _D["learning_rate"],
        "D's Adam learning rate, or a schedule that decays it with the policy's progress (spread's zoo entry: 5.8e-4)",
        number(0, low_open=True) | SCHEDULE, REWARD_MODEL,
    )
    max_grad_norm: float = setting(_D["max_grad_norm"], "Clip of D's gradient norm", number(0, low_open=True), REWARD_MODEL)
    grad_penalty: float = setting(
        _D["grad_penalty"],
        "R1 gradient penalty on the expert pairs, which keeps D from saturating. 0 → 10: spread 5M with BC −30.6 → "
        f"−25.2, formation-32-0.15 27.9 → 41.6, but formation-64-0.15 103.1 → 50.2 (one seed each) ({RESULTS})",
        number(0), REWARD_MODEL,
    )
    label_smoothing: float = setting(
        _D["label_smoothing"],
        "D's targets become `1 - eps` / `eps`, a less certain D (spread's Optuna-tuned zoo entry: 0.25)",
        number(0, 0.5, high_open=True), REWARD_MODEL,
    )
    buffer_size: int = setting(_D["buffer_size"], "Recent agent (obs, action) pairs kept for D's training", number(1, whole=True), REWARD_MODEL)
    n_updates: int = setting(
        _CALLBACK["n_updates"], "D's minibatch steps per agent type after a rollout (spread's zoo entry: 20)",
        number(0, whole=True), CALLBACK,
    )
    batch_size: int = setting(_CALLBACK["batch_size"], "Agent pairs and expert pairs (each) per D step", number(1, whole=True), CALLBACK)
    train_every: int = setting(
        _CALLBACK["train_every"], "Train D every that many rollouts (the pairs accumulate in between)", number(1, whole=True), CALLBACK
    )
    ablations: EDRDAblations = group(EDRDAblations)


@dataclasses.dataclass
class BCConfig:
    """The ``bc:`` block: the behaviour-cloning warm start (``bc_epochs`` > 0 switches it on)."""

    batch_size: int = setting(signature_defaults(behavior_clone)["batch_size"], "Demonstration pairs per step", number(1, whole=True))
    learning_rate: float = setting(signature_defaults(behavior_clone)["learning_rate"], "Adam learning rate", number(0, low_open=True))
    val_fraction: float = setting(
        signature_defaults(behavior_clone)["val_fraction"], "Share of the demonstrations held out to report accuracy",
        number(0, 1, high_open=True),
    )


_DEMO_LOSS = signature_defaults(DemoLossCallback.__init__)
_ROLL_IN = signature_defaults(RollInSchedule.__init__)


@dataclasses.dataclass
class DemoLossConfig:
    """The ``demo_loss:`` block: PPO's update also minimises ``coef_t * -log pi(a_E | o_E)``
    (docs/demonstrations.md); off while ``coef`` is 0."""

    coef: float = setting(0.0, "Weight of the demonstrations' log-likelihood at the start (0: off)", number(0))
    decay: str = setting(_DEMO_LOSS["decay"], "How the weight falls to 0 at `until`", one_of(DECAYS))
    until: float = setting(_DEMO_LOSS["until"], "Fraction of the run at which the weight reaches 0", UNTIL)
    batch_size: int = setting(_DEMO_LOSS["batch_size"], "Demonstration pairs per minibatch", number(1, whole=True))
    seq_length: int = setting(
        _DEMO_LOSS["seq_length"], "Recurrent learners: consecutive demonstration steps per window", number(1, whole=True)
    )


@dataclasses.dataclass
class RollInConfig:
    """The ``roll_in:`` block: the env's expert plays the first ``0..h`` steps of each training episode
    (docs/demonstrations.md); off unless ``enabled``."""

    enabled: bool = setting(False, "Switch the roll-in guide on", boolean())
    horizon: Optional[int] = setting(
        _ROLL_IN["horizon"], "The largest roll-in at the start, in joint steps",
        number(0, whole=True) | null("the guide's mean episode length"),
    )
    target: float = setting(_ROLL_IN["target"], "Training success at which the horizon shrinks a stage", number(0, 1))
    stages: int = setting(_ROLL_IN["stages"], "How many stages the horizon shrinks in", number(1, whole=True))
    until: float = setting(_ROLL_IN["until"], "Fraction of the run by which the horizon is 0 at the latest", UNTIL)


# The typed blocks of a zoo entry, by their key.
BLOCKS: Dict[str, Type[Any]] = {"edrd": EDRDConfig, "bc": BCConfig, "demo_loss": DemoLossConfig, "roll_in": RollInConfig}


def resolve_block(name: str, block: Any) -> Dict[str, Any]:
    """The block ``name`` (a key of :data:`BLOCKS`) with every default filled in, checked
    (:class:`~edrd_sb3.zoo.settings.SettingError` otherwise)."""
    return as_block(read_block(BLOCKS[name], name, block))


def split_edrd(block: Any) -> Dict[str, Dict[str, Any]]:
    """The ``edrd:`` block's keyword arguments of the reward wrapper (incl. ``mode``), the reward model and the
    callback, by :data:`WRAPPER`, :data:`REWARD_MODEL` and :data:`CALLBACK`."""
    config = read_block(EDRDConfig, "edrd", block)
    return {to: kwargs_for(config, to) for to in (WRAPPER, REWARD_MODEL, CALLBACK)}


# -- the docs tables -----------------------------------------------------------------------------------
def tables() -> Dict[str, str]:
    """The markdown table of every block and group, by the name its markers use (``edrd``, ``edrd.ablations``, ...)."""
    out: Dict[str, str] = {}
    for name, config_class in BLOCKS.items():
        out[name] = markdown_table(config_class)
        for field in (f for f in dataclasses.fields(config_class) if "group" in f.metadata):
            out[f"{name}.{field.name}"] = markdown_table(field.metadata["group"])
    return out


def _markers(name: str) -> "re.Pattern[str]":
    return re.compile(
        rf"(<!-- settings table {re.escape(name)}: made by python -m edrd_sb3\.zoo\.edrd_config --update -->\n)"
        rf"(.*?)(<!-- end of settings table {re.escape(name)} -->)",
        re.DOTALL,
    )


def marker_lines(name: str) -> str:
    """The opening and closing markers of table ``name`` in a docs page, with nothing between."""
    return (
        f"<!-- settings table {name}: made by python -m edrd_sb3.zoo.edrd_config --update -->\n"
        f"<!-- end of settings table {name} -->"
    )


def update_tables(text: str) -> str:
    """``text`` with each table between its markers made anew."""
    for name, table in tables().items():
        text = _markers(name).sub(lambda m: m.group(1) + table + m.group(3), text)
    return text


def tables_in(text: str) -> List[str]:
    """The names of the tables ``text`` has markers for."""
    return [name for name in tables() if _markers(name).search(text)]


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m edrd_sb3.zoo.edrd_config", description=__doc__.splitlines()[0])
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--markdown", action="store_true", help="print the table of every block and group")
    action.add_argument("--update", nargs="+", metavar="FILE", help="rewrite the tables between their markers in FILE")
    args = parser.parse_args(argv)
    if args.markdown:
        for name, table in tables().items():
            print(f"`{name}`:\n\n{table}")
        return 0
    for path in args.update:
        with open(path, encoding="utf-8") as file:
            text = file.read()
        new = update_tables(text)
        if new != text:
            with open(path, "w", encoding="utf-8") as file:
                file.write(new)
        print(f"{path}: {', '.join(tables_in(text)) or 'no table markers'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
