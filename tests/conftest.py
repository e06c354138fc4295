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

# Under pytest-xdist (-n) the tests are what is shared out over the cores: each test's simulations run in its
# own process (DTCALC_WORKERS=1) unless the environment says otherwise; the worker pool's tests set their own.
if os.environ.get("PYTEST_XDIST_WORKER") and "DTCALC_WORKERS" not in os.environ:
    os.environ["DTCALC_WORKERS"] = "1"


def pytest_configure(config):
    """Under pytest-xdist (-n) the tests are handed out one by one (its default, --dist load), except those of one
    ``xdist_group``, which go to one worker together: --dist loadgroup (a module's expensive fixture computed once,
    tests/test_flow.py; the published invocations run once for two files). Another --dist is kept."""
    if getattr(config.option, "dist", "no") == "load":  # the controller
        config.option.dist = "loadgroup"
    if getattr(config, "workerinput", {}).get("loadgroup"):  # a worker: its test ids carry their group's name
        config.option.loadgroup = True


@pytest.hookimpl(optionalhook=True)
def pytest_configure_node(node):
    """(A worker reads --dist from its own command line, which says load: it is told loadgroup here.)"""
    node.workerinput["loadgroup"] = node.config.getvalue("dist") == "loadgroup"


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
    key = (os.getcwd(), text, "check", str(deck), *map(str, args))
    if key not in _CHECKS:
        _CHECKS[key] = _run_here(key[2:])
    return _CHECKS[key]


def dtcalc_once(*args: str) -> Run:
    """What ``dtcalc *args`` prints, run once per working directory and arguments in the session (every command
    is deterministic): for the tests that each read one output of the same command for a fact of their own. A
    command that reads a file only if no test writes it (else :func:`check_once`)."""
    key = (os.getcwd(), None, *map(str, args))
    if key not in _CHECKS:
        _CHECKS[key] = _run_here(key[2:])
    return _CHECKS[key]


def _run_here(argv) -> Run:
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(list(argv))
    return Run(int(code), out.getvalue(), err.getvalue())


@pytest.fixture(scope="session")
def checked():
    """Call as ``checked(deck, "-f", "json", ...)``: :func:`check_once`."""
    return check_once
