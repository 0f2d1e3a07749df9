"""The README's example runs as written (and matches examples/quickstart.py)."""

import os
import re
import runpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def readme_example() -> str:
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks, "README has no python example"
    return blocks[0]


def test_readme_example_is_the_quickstart_script():
    script = open(os.path.join(ROOT, "examples", "quickstart.py"), encoding="utf-8").read()
    assert readme_example().strip() in script


def test_readme_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "example.py"
    path.write_text(readme_example())
    runpy.run_path(str(path), run_name="__main__")
    assert (tmp_path / "ppo_spread_edrd.zip").exists()


def test_readme_commands_match_ci():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    ci = open(os.path.join(ROOT, ".ci", "run"), encoding="utf-8").read()
    assert "python -m pytest" in text and "python -m pytest" in ci
    assert "python -m edrd_sb3.train --algo ppo --env spread" in text
