"""Docs that cannot drift: the man page is generated, complete, renders, and its examples run."""

import doctest
import os
import re
import runpy
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dtcalc.cli import all_commands

ROOT = Path(__file__).resolve().parent.parent
MAN = ROOT / "man" / "dtcalc.1"


@pytest.fixture(scope="module")
def generator():
    return runpy.run_path(str(ROOT / "man" / "generate.py"))


def test_manpage_matches_the_command_tree(generator):
    assert MAN.read_text() == generator["manpage"](), "regenerate: python man/generate.py > man/dtcalc.1"


def test_manpage_sections():
    sections = re.findall(r"^\.SH (.+)$", MAN.read_text(), flags=re.M)
    assert sections == [
        "NAME",
        "SYNOPSIS",
        "DESCRIPTION",
        "COMMANDS",
        "THE COLLISION SIMULATION",
        "HOW GOOD IS THE PAPER'S STEP?",
        "FOR WHICH COLLISION DO EQS 22 AND 23 HOLD?",
        "OBLIQUE IMPACTS",
        "CONTACT LAWS",
        "CHECKING AN INPUT DECK",
        "UNITS",
        "OUTPUT FORMATS",
        "EXIT STATUS",
        "ENVIRONMENT",
        "EXAMPLES",
        "SEE ALSO",
    ]


def test_every_command_and_option_is_in_the_manpage():
    text = MAN.read_text().replace(r"\-", "-")
    for name, command in all_commands().items():
        assert f".SS dtcalc {name} " in text, name
        for param in command.params:
            for opt in param.opts:
                if opt.startswith("-"):
                    assert opt in text, f"{name} {opt}"


def test_exit_statuses_are_listed():
    text = MAN.read_text()
    block = text.split(".SH EXIT STATUS", 1)[1].split(".SH", 1)[0]
    assert re.findall(r"^\.B (\d+)$", block, flags=re.M) == ["0", "1", "2", "3", "130"]


@pytest.mark.skipif(shutil.which("groff") is None, reason="groff is not installed")
def test_groff_renders_without_warnings():
    proc = subprocess.run(["groff", "-man", "-ww", "-z", str(MAN)], capture_output=True, text=True, check=False)
    assert proc.returncode == 0
    assert proc.stderr == ""


@pytest.mark.skipif(shutil.which("man") is None, reason="man is not installed")
def test_man_renders():
    proc = subprocess.run(
        ["man", "-l", str(MAN)],
        capture_output=True,
        text=True,
        check=False,
        env={"MANPAGER": "cat", "PATH": "/usr/bin:/bin", "MANWIDTH": "100"},
    )
    assert proc.returncode == 0
    assert "EXIT STATUS" in proc.stdout


@pytest.mark.parametrize("index", range(14))
def test_examples_show_what_their_captions_claim(generator, dtcalc, monkeypatch, index):
    monkeypatch.chdir(ROOT)  # the batch example reads man/example-classes.csv
    caption, command, status, claim = generator["EXAMPLES"][index]
    argv = shlex.split(command)
    assert argv[0] == "dtcalc"
    run = dtcalc(*argv[1:])
    assert run.exit_code == status, (command, run.stderr)
    assert claim in run.stdout, (caption, command)


def test_every_example_is_checked(generator):
    assert len(generator["EXAMPLES"]) == 16


def test_readme_examples_show_real_output():
    update = runpy.run_path(str(ROOT / "man" / "update_readme.py"))
    text = (ROOT / "README.md").read_text()
    assert len(update["BLOCK"].findall(text)) >= 5
    assert update["updated"](text) == text, "README.md is stale: run python man/update_readme.py"


def test_the_readmes_table_of_oblique_errors_is_what_oblique_prints(dtcalc):
    """The steel balls' α, α_t and spin error against the angle (README, "α_t"), each cell to its printed digits,
    at the paper's step and at the normal-only step solve finds."""
    import json

    text = (ROOT / "README.md").read_text()
    table = text[text.index("| θ (°) | α, 2.34 µs |") :].split("\n\n")[0].splitlines()[2:]
    normal_only = dtcalc(
        "solve", "hertz", "--radius", "3cm", "--velocity", "0.5", "-f", "value", "--step", "accuracy"
    ).stdout.strip()
    assert normal_only.startswith("3.43")  # (the table's 34.4 µs)
    args = ("oblique", "hertz", "--radius", "3cm", "--velocity", "0.5", "--friction", "0.3", "-i", "verlet")
    args = (*args, "-f", "json")
    papers = json.loads(dtcalc(*args).stdout)["angles"]
    at_normal_only = json.loads(dtcalc(*args, "--dt", normal_only).stdout)["angles"]
    assert len(table) == len(papers) == 18
    for line, a, b in zip(table, papers, at_normal_only, strict=True):
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        assert float(cells[0]) == a["angle"] == b["angle"]
        values = [run[k] for run in (a, b) for k in ("alpha", "alpha_tangential", "spin_error")]
        for printed, value in zip(cells[1:], values, strict=True):
            if printed == "—":
                assert value is None, line
                continue
            decimals = len(printed.split(".")[1]) if "." in printed else 0
            assert abs(value - float(printed)) <= 0.5 * 10.0**-decimals * (1 + 1e-9), (line, printed, value)


def test_readme_python_examples():
    failures, tried = doctest.testfile(str(ROOT / "README.md"), module_relative=False, optionflags=doctest.ELLIPSIS)
    assert tried >= 8
    assert failures == 0


def test_nothing_cites_a_file_users_do_not_have():
    for path in [ROOT / "README.md", MAN, *sorted((ROOT / "dtcalc").rglob("*.py")), *sorted((ROOT / "docs").glob("*"))]:
        assert "SPEC" not in path.read_text(), path


def test_the_reading_notes_ship_with_the_source():
    from dtcalc.paper import READING_NOTES

    assert (ROOT / READING_NOTES).is_file()
    import tomllib

    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "docs" in pyproject["tool"]["hatch"]["build"]["targets"]["sdist"]["include"]


def test_the_paper_is_cited_one_way():
    from dtcalc.paper import TITLE

    readme = (ROOT / "README.md").read_text()
    assert TITLE in readme and TITLE in MAN.read_text().replace("\\-", "-")
    assert "Effect of the time step on the accuracy of DEM simulations" not in readme  # the old, second title


def test_the_suite_collects_without_the_plot_extra(tmp_path):
    # a matplotlib that cannot be imported, first on the path: collection must not need it
    fake = tmp_path / "matplotlib"
    fake.mkdir()
    (fake / "__init__.py").write_text("raise ImportError('no matplotlib here')\n")
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider", str(ROOT / "tests")],
        capture_output=True,
        text=True,
        check=False,
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(tmp_path)},
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "error" not in proc.stdout.lower().splitlines()[-1]
