"""Shared fixtures: run the CLI in-process and capture what it prints."""

from __future__ import annotations

import io
import os
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import settings

from dtcalc import Body, Pair, hertz_step
from dtcalc.cli import main

# The paper's case, Table 1: steel balls of R = 3 cm (ν 0.3, ρ 8000 kg/m³, E 210 GPa, ζ 0.75).
STEEL_BALL = Body(radius=0.03)
STEEL = Pair(STEEL_BALL)  # two equal balls
# The paper's Hertz–Mindlin step for them at 0.5 m/s and 5 % (2.3426 µs: pinned once, in test_relations);
# the layers above the relations print it, to the last digit.
PAPER_HERTZ_DT = hertz_step(STEEL, velocity=0.5, error=5).dt

# CI runs the property tests with a fixed seed sequence, so a run is reproducible; local runs explore.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


# The peer codes compare must show, every one of them (README: compare).
PEERS = ("EDEM", "LIGGGHTS", "Lethe", "MUSEN", "COMSOL", "Yade", "MercuryDPM", "MFiX", "Kratos", "PyGran")


def options(**values) -> list[str]:
    """Command-line options from keywords: options(radius="3cm", max_steps=5) → --radius 3cm --max-steps 5."""
    args = []
    for name, value in values.items():
        args += [f"--{name.replace('_', '-')}", str(value)]
    return args


@dataclass
class Run:
    exit_code: int
    stdout: str
    stderr: str


@pytest.fixture
def dtcalc(capsys):
    """Call as ``dtcalc("hertz", "--radius", "0.03", ...)``; returns exit code, stdout, stderr."""

    def run(*args: str) -> Run:
        capsys.readouterr()
        code = main([str(a) for a in args])
        out = capsys.readouterr()
        return Run(int(code), out.out, out.err)

    return run


_CHECKS: dict[tuple, Run] = {}


def check_once(deck, *args: str) -> Run:
    """What ``dtcalc check deck *args`` prints, run once per working directory and arguments in the session
    (check is deterministic): for the tests that each read one judgement of the same deck for a fact of their
    own. Not for a test that patches dtcalc first."""
    path = Path(deck)
    text = path.read_bytes() if path.is_file() else None  # (a test may write another deck at the same path)
    key = (os.getcwd(), text, str(deck), *map(str, args))
    if key not in _CHECKS:
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            code = main(["check", *key[2:]])
        _CHECKS[key] = Run(int(code), out.getvalue(), err.getvalue())
    return _CHECKS[key]


@pytest.fixture(scope="session")
def checked():
    """Call as ``checked(deck, "-f", "json", ...)``: :func:`check_once`."""
    return check_once
