"""JSON keys are a contract: no key of tests/published_keys.json ever disappears from a command's JSON.

tests/published_keys.json holds, per representative invocation of each command (head-on, oblique with
friction, wall, fixed body b), the keys released so far (nested keys dotted, list items as ``[]``).
A key that is renamed keeps its old name as an alias (dtcalc/output/fields.py: ALIASES), so it stays here.
To publish new keys, run ``python tests/test_published_keys.py``: it adds the keys the commands print
today and never removes one.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import dtcalc_once

PUBLISHED = Path(__file__).resolve().parent / "published_keys.json"
ROOT = PUBLISHED.parent.parent


def key_paths(data, prefix: str = "") -> set[str]:
    """Every key of ``data``, nested ones as ``a.b``, those of a list of objects as ``a[].b``."""
    keys = set()
    if isinstance(data, list):
        for item in data:
            keys |= key_paths(item, prefix + "[].")
        return keys
    if isinstance(data, dict):
        for key, value in data.items():
            keys.add(prefix + key)
            if isinstance(value, dict):
                keys |= key_paths(value, f"{prefix}{key}.")
            elif isinstance(value, list):
                keys |= key_paths(value, f"{prefix}{key}[].")
    return keys


def published() -> dict:
    return json.loads(PUBLISHED.read_text())


CASES = published()["invocations"]


@pytest.mark.xdist_group("invocations")  # (test_output reads the same JSON: one worker, one run)
@pytest.mark.parametrize("name", sorted(CASES))
def test_no_published_key_disappears(monkeypatch, name):
    monkeypatch.chdir(ROOT)
    case = CASES[name]
    run = dtcalc_once(*case["args"], "--format", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    have = key_paths(json.loads(run.stdout))
    gone = sorted(set(case["keys"]) - have)
    assert not gone, f"{name}: published keys missing from the JSON (keep them, as aliases if renamed): {gone}"


def test_every_command_with_json_is_pinned():
    from dtcalc.cli import all_commands

    pinned = {case["args"][0] for case in CASES.values()}
    with_json = {
        name
        for name, command in all_commands().items()
        if any(p.name == "fmt" and "json" in getattr(p.type, "choices", ()) for p in command.params)
    }
    assert with_json <= pinned


def test_aliases_carry_the_new_keys_value(dtcalc):
    from dtcalc.output.fields import ALIASES

    data = json.loads(dtcalc("verify", "hertz", "-r", "3cm", "-v", "0.5", "-f", "json").stdout)
    assert data["alpha_sim_max"] == data["alpha_sim"] and data["alpha_target"] == data["error"]
    data = json.loads(dtcalc("solve", "hertz", "-r", "3cm", "-v", "0.5", "--onset-phases", "4", "-f", "json").stdout)
    assert data["alpha_target"] == data["error"]
    for aliases in ALIASES.values():
        for old, new in aliases.items():
            assert new != old and not new.startswith(old + ".")


def update() -> None:
    """Add the keys the commands print today to the published set (never remove one)."""
    import contextlib
    import io
    import os

    from dtcalc.cli import main

    os.chdir(ROOT)
    data = published()
    for case in data["invocations"].values():
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            main([*case["args"], "--format", "json", "-q"])
        case["keys"] = sorted(set(case["keys"]) | key_paths(json.loads(buf.getvalue())))
    PUBLISHED.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    update()
