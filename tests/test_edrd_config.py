"""The typed blocks of a zoo entry (edrd_sb3/zoo/edrd_config.py, settings.py): defaults, checks and docs tables."""

import glob
import inspect
import math
import os

import pytest

from edrd_sb3.core.discriminator import DiscriminatorSet
from edrd_sb3.core.reward_model import EDRDRewardModel
from edrd_sb3.sb3.callbacks import EDRDCallback
from edrd_sb3.sb3.reward_wrapper import EDRDRewardWrapper
from edrd_sb3.zoo import edrd_config as ec
from edrd_sb3.zoo import hyperparams as hp
from edrd_sb3.zoo import settings

DOCS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs")


def test_the_docs_tables_are_the_ones_the_config_makes():
    # after a change to a setting: python -m edrd_sb3.zoo.edrd_config --update docs/*.md
    found = []
    for path in sorted(glob.glob(os.path.join(DOCS, "*.md"))):
        with open(path, encoding="utf-8") as file:
            text = file.read()
        assert ec.update_tables(text) == text, f"{path}: a settings table is stale; run the --update command above"
        found += ec.tables_in(text)
    assert sorted(found) == sorted(ec.tables()), "every block and group has exactly one table in docs/"


def test_update_rewrites_a_stale_table_and_leaves_the_rest(tmp_path, capsys):
    page = tmp_path / "page.md"
    page.write_text(f"# Title\n\n{ec.marker_lines('edrd.ablations')}\n\nAfter.\n")
    assert ec.main(["--update", str(page)]) == 0
    text = page.read_text()
    assert "| `uniform_mix` | `0.0` | a number in [0, 1] |" in text and "| `mode` |" not in text
    assert text.startswith("# Title\n\n") and text.endswith("\n\nAfter.\n") and ec.update_tables(text) == text
    ec.main(["--markdown"])
    assert "| `grad_penalty` | `10.0` | a number >= 0 |" in capsys.readouterr().out


def test_every_setting_reaches_a_constructor_that_takes_it_with_that_default():
    takes = {
        ec.WRAPPER: [EDRDRewardWrapper.__init__],
        ec.REWARD_MODEL: [EDRDRewardModel.from_demonstrations, DiscriminatorSet.__init__, EDRDRewardModel.__init__],  # buffer_size=None there: the class default
        ec.CALLBACK: [EDRDCallback.__init__],
    }
    defaults = settings.defaults(ec.EDRDConfig)
    for to, kwargs in ec.split_edrd({}).items():
        params = {n: p.default for f in takes[to] for n, p in inspect.signature(f).parameters.items()}
        for key, value in kwargs.items():
            assert key in params, (to, key)
            assert value == (list(params[key]) if isinstance(params[key], tuple) else params[key]) == defaults[key]
    assert sorted(k for kw in ec.split_edrd({}).values() for k in kw) == sorted(defaults)  # each goes somewhere, once


def test_the_ablations_are_a_group_spelled_in_the_block():
    assert set(settings.defaults(ec.EDRDAblations)) == {
        "sign_aware", "loss", "min_feature_std", "uniform_mix", "dead_shares", "dead_expert_pairs",
        "train_until", "max_accuracy",
    }
    config = settings.read_block(ec.EDRDConfig, "edrd", {"uniform_mix": 0.5, "n_updates": 20})
    assert config.ablations.uniform_mix == 0.5 and config.n_updates == 20 and ec.EDRDConfig().ablations.uniform_mix == 0.0
    block = settings.as_block(config)
    assert "ablations" not in block and block["uniform_mix"] == 0.5
    assert settings.as_block(settings.read_block(ec.EDRDConfig, "edrd", block)) == block
    with pytest.raises(settings.SettingError, match=r"Unknown edrd settings \['uniform_mixx'\]. Did you mean uniform_mix\?"):
        settings.read_block(ec.EDRDConfig, "edrd", {"uniform_mixx": 0.5})
    with pytest.raises(settings.SettingError, match=r"Unknown edrd settings \['ablations'\]"):
        settings.read_block(ec.EDRDConfig, "edrd", {"ablations": {"uniform_mix": 0.5}})
    with pytest.raises(hp.HyperparameterError, match="`edrd` must be a mapping of settings, got 3"):
        hp.load_hyperparams("ppo", "spread", overrides={"edrd": 3})


def test_a_read_block_shares_no_list_with_the_defaults_or_the_mapping():
    given = {"net_arch": [32]}
    config = settings.read_block(ec.EDRDConfig, "edrd", given)
    config.net_arch.append(16)
    assert given == {"net_arch": [32]} and ec.EDRDConfig().net_arch == [64, 64]


@pytest.mark.parametrize(
    "values, good, bad",
    [
        (settings.number(0, whole=True), [0, 3, 2.5e6], [2.5, -1, True, "3", math.nan, math.inf]),
        (settings.number(0.5, 1, low_open=True), [0.9, 1], [0.5, 1.1, False]),
        (settings.number(0, 0.5, high_open=True), [0, 0.25], [0.5, -0.1]),
        (settings.boolean(), [True, False], ["false", 0, None]),
        (settings.one_of(("a", "b")), ["a"], ["c", None, 1]),
        (settings.layer_widths(), [[64, 64], (8,), []], [64, [64, 0], [1.5], "64"]),
        (settings.number(0, whole=True) | settings.null("never"), [None, 5], [-5, "never"]),
        (ec.SCHEDULE, ["lin_3e-4", "lin_1"], ["lin_", "lin_fast", "exp_1e-3", 3e-4]),
    ],
)
def test_what_each_kind_of_setting_takes(values, good, bad):
    assert all(values.accepts(v) for v in good) and not any(values.accepts(v) for v in bad)


def test_the_words_of_a_setting_are_its_error_and_its_docs():
    assert settings.number(0, 1, low_open=True).says == "a number in (0, 1]"
    assert (settings.number(0, whole=True, unit="timesteps") | settings.null("never")).says == (
        "a whole number of timesteps >= 0 or null (never)"
    )
    with pytest.raises(settings.SettingError, match=r"^`roll_in.stages` must be a whole number >= 1, got 0\.$"):
        ec.resolve_block("roll_in", {"stages": 0})
