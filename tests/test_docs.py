"""Docs that cannot drift: the man page is generated, complete, renders, and its examples run; the README
and every page under docs/ show what their commands really print."""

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
README = ROOT / "README.md"
PAGES = [README, *sorted((ROOT / "docs").rglob("*.md"))]  # every page whose examples are run
MAN_EXAMPLES = runpy.run_path(str(ROOT / "man" / "generate.py"))["EXAMPLES"]


def _name(page: Path) -> str:
    return str(page.relative_to(ROOT))


def _prose(page: Path) -> list[str]:
    """The page's lines outside its fenced code blocks."""
    lines, inside = [], False
    for line in page.read_text().splitlines():
        if line.startswith("```"):
            inside = not inside
        elif not inside:
            lines.append(line)
    return lines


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


@pytest.mark.parametrize("index", range(len(MAN_EXAMPLES)), ids=[e[1] for e in MAN_EXAMPLES])
def test_examples_show_what_their_captions_claim(generator, dtcalc, monkeypatch, index):
    monkeypatch.chdir(ROOT)  # the batch example reads man/example-classes.csv
    caption, command, status, claim = generator["EXAMPLES"][index]
    argv = shlex.split(command)
    assert argv[0] == "dtcalc"
    run = dtcalc(*argv[1:])
    assert run.exit_code == status, (command, run.stderr)
    assert claim in run.stdout, (caption, command)


def test_every_example_of_the_manpage_is_one_that_runs():
    block = MAN.read_text().split(".SH EXAMPLES", 1)[1].split(".SH", 1)[0]
    shown = [line.replace("\\-", "-") for line in re.findall(r"^\\fB(dtcalc .*)\\fR$", block, flags=re.M)]
    assert shown == [command for _caption, command, _status, _claim in MAN_EXAMPLES]
    assert {"check", "batch"} <= {shlex.split(command)[1] for command in shown}


@pytest.fixture(scope="module")
def updater():
    return runpy.run_path(str(ROOT / "man" / "update_docs.py"))


@pytest.mark.slow
@pytest.mark.parametrize("page", PAGES, ids=_name)
def test_the_examples_of_every_page_show_real_output(updater, page):
    text = page.read_text()
    assert updater["updated"](text) == text, f"{_name(page)} is stale: run python man/update_docs.py"


@pytest.mark.parametrize("page", PAGES, ids=_name)
def test_every_shell_example_is_one_that_runs(updater, page):
    """A `$ dtcalc` line outside a console block of its own would never be run: there is none."""
    text = page.read_text()
    shown = re.findall(r"^\$ (dtcalc .*)$", text, flags=re.M)
    run = [match.group(1) for match in updater["BLOCK"].finditer(text)]
    assert shown == run
    for match in updater["BLOCK"].finditer(text):
        assert "\n$ " not in "\n" + match.group(2), match.group(1)  # one command a block


def test_the_readme_shows_five_commands_and_stays_short():
    text = README.read_text()
    assert len(text.splitlines()) <= 200
    commands = {shlex.split(m)[1] for m in re.findall(r"^\$ (dtcalc .*)$", text, flags=re.M)}
    assert len(commands) >= 5


def test_the_readmes_install_commands_are_the_ones_ci_runs():
    """The README's two blocks (install and run; install the test extra and test) are what .ci/run does."""
    ci = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    blocks = re.findall(r"```sh\n(.*?)```", README.read_text().split("## Install", 1)[1], flags=re.S)[:2]
    assert len(blocks) == 2
    for block in blocks:
        for command in block.strip().splitlines():
            as_ci_runs = command.replace("pip install ", "python -m pip install --quiet ", 1)
            assert as_ci_runs in ci, command


def test_the_readmes_quick_round_is_the_one_ci_runs():
    quick = re.findall(r"the quick round[^`]*`(python -m pytest [^`]+)`", README.read_text().replace("\n", " "))
    assert len(quick) == 1 and "not slow" in quick[0]
    assert quick[0] in (ROOT / ".ci" / "run").read_text().splitlines()


def test_every_command_has_its_page():
    index = (ROOT / "docs" / "README.md").read_text()
    for name in all_commands():
        page = ROOT / "docs" / "commands" / f"{name}.md"
        assert page.read_text().startswith(f"# dtcalc {name}\n"), name
        assert f"(commands/{name}.md)" in index, name


@pytest.mark.parametrize("page", [*PAGES, ROOT / "benchmarks" / "PERFORMANCE.md"], ids=_name)
def test_links_lead_somewhere(page):
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text()):
        if "://" in target:
            continue
        path = (page.parent / target).resolve()
        assert path.exists(), (_name(page), target)


def test_every_page_is_reached_from_the_readme_or_the_index():
    linked = set()
    for page in (README, ROOT / "docs" / "README.md"):
        for target in re.findall(r"\]\(([^)#\s]+)", page.read_text()):
            linked.add((page.parent / target).resolve())
    for page in PAGES:
        assert page in linked or page == README, _name(page)


@pytest.mark.parametrize("page", [*PAGES, ROOT / "benchmarks" / "PERFORMANCE.md"], ids=_name)
def test_tables_and_prose_stay_readable(page):
    """No line outside a code block over 400 characters: a wide table is split, not stretched."""
    for line in _prose(page):
        assert len(line) <= 400, (_name(page), line[:80])


@pytest.mark.slow
def test_the_table_of_oblique_errors_is_what_oblique_prints(dtcalc):
    """The steel balls' α, α_t and spin error against the angle (docs/commands/oblique.md), each cell to its
    printed digits, at the paper's step and at the normal-only step solve finds."""
    import json

    text = (ROOT / "docs" / "commands" / "oblique.md").read_text()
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


def test_python_examples_of_the_readme_and_the_docs():
    tried = {}
    for page in PAGES:
        result = doctest.testfile(str(page), module_relative=False, optionflags=doctest.ELLIPSIS)
        assert result.failed == 0, _name(page)
        tried[_name(page)] = result.attempted
    assert tried["docs/python-api.md"] >= 8


def test_nothing_cites_a_file_users_do_not_have():
    for path in [*PAGES, MAN, *sorted((ROOT / "dtcalc").rglob("*.py")), *sorted((ROOT / "benchmarks").glob("*.md"))]:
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


@pytest.mark.slow  # (a second pytest that imports every test module)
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
        # (a pytest of its own: not one of pytest-xdist's workers, when this test runs in one)
        env={**{k: v for k, v in os.environ.items() if not k.startswith("PYTEST_XDIST")}, "PYTHONPATH": str(tmp_path)},
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "error" not in proc.stdout.lower().splitlines()[-1]


def _printed(pattern: str, page: Path = README) -> list[str]:
    """The numbers the groups of ``pattern`` capture in the page's prose (lines joined), found there once."""
    prose = " ".join(" ".join(_prose(page)).split())
    found = re.findall(pattern, prose)
    assert len(found) == 1, (_name(page), pattern, found)
    return list(found[0]) if isinstance(found[0], tuple) else [found[0]]


def _agrees(printed: str, value: float) -> bool:
    """Whether ``value`` rounds to ``printed`` at its printed decimals."""
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    return abs(value - float(printed)) <= 0.5 * 10.0**-decimals * (1 + 1e-9)


README_BALLS = ["--radius", "3cm", "--velocity", "0.5", "--error", "5"]


def _json(dtcalc, *args):
    import json

    return json.loads(dtcalc(*args, "-f", "json", "-q").stdout)


def _value(dtcalc, *args) -> float:
    return float(dtcalc(*args, "-f", "value", "-q").stdout)


def test_the_readmes_figures_for_hertz_and_verify_are_what_the_commands_print(dtcalc):
    (step,) = _printed(r"The step is ([\d.]+) µs\.")
    assert _agrees(step, _json(dtcalc, "hertz", *README_BALLS)["dt"] * 1e6)
    (linear,) = _printed(r"\(eq 22, ([\d.]+) µs here\)")
    assert _agrees(linear, _json(dtcalc, "linear", *README_BALLS)["dt"] * 1e6)
    euler = {model: _value(dtcalc, "verify", model, *README_BALLS) for model in ("hertz", "linear")}
    verlet = {model: _value(dtcalc, "verify", model, *README_BALLS, "-i", "verlet") for model in ("hertz", "linear")}
    (errs,) = _printed(r"explicit Euler errs by ([\d.]+) %")
    assert _agrees(errs, euler["hertz"])
    hertz, linear = _printed(r"is ([\d.]+) % for Hertz–Mindlin and ([\d.]+) % for the linear model")
    assert _agrees(hertz, verlet["hertz"]) and _agrees(linear, verlet["linear"])
    ratios = _printed(r"\((\d+)× and (\d+)×\)")
    for printed, model in zip(ratios, ("hertz", "linear"), strict=True):
        assert _agrees(printed, euler[model] / verlet[model]), (model, euler[model] / verlet[model])


@pytest.mark.slow
def test_the_readmes_figures_for_solve_are_what_it_prints(dtcalc):
    found = _json(dtcalc, "solve", "hertz", *README_BALLS)
    largest, times, paper, rayleigh = _printed(
        r"The largest step within 5 % is ([\d.]+) µs, ([\d.]+) times the paper's ([\d.]+) µs, but ([\d.]+) times the "
        "Rayleigh time"
    )
    assert _agrees(largest, found["dt_accuracy"] * 1e6) and _agrees(paper, found["dt_paper"] * 1e6)
    assert _agrees(times, found["dt_accuracy"] / found["dt_paper"])
    assert _agrees(rayleigh, found["dt_accuracy"] / found["rayleigh_time"])
    (recommended,) = _printed(r"the recommended one, ([\d.]+) µs \(0\.4 T_R\)")
    assert _agrees(recommended, found["dt_recommended"] * 1e6)
    assert found["dt_recommended"] == pytest.approx(0.4 * found["rayleigh_time"], rel=1e-12)
    (accuracy,) = _printed(r"`--step accuracy` gives the ([\d.]+) µs")
    assert accuracy == largest
    (friction,) = _printed(r"by the velocity each collision hands back \(([\d.]+) µs\)")
    assert _agrees(friction, _json(dtcalc, "solve", "hertz", *README_BALLS, "--friction", "0.3")["dt_accuracy"] * 1e6)


@pytest.mark.slow
def test_the_readmes_figures_for_check_are_what_it_prints(monkeypatch):
    import json

    from conftest import check_once

    monkeypatch.chdir(ROOT)
    run = check_once("tests/decks/mill.liggghts", "-f", "json")
    data = json.loads(run.stdout)
    (runs,) = _printed(r"This ball-mill deck runs ([\d.]+) µs")
    assert _agrees(runs, data["timestep"] * 1e6) and data["passed"] is True  # "Every pair is within 5 %"
    (balls,) = _printed(r"1:15mm balls against each other: ([\d.]+) %")
    (row,) = [p for p in data["pairs"] if p["a"] == p["b"] == "1:15mm"]
    assert _agrees(balls, row["rebound_error"])
    (allow,) = _printed(r"accuracy steps allow ([\d.]+) µs")
    assert _agrees(allow, data["dt_accuracy"] * 1e6)
    (capped,) = _printed(r"capped at 0\.4 × the Rayleigh time, ([\d.]+) µs")
    assert _agrees(capped, data["recommended_dt"] * 1e6) and data["limit"] == "rayleigh"


@pytest.mark.parametrize("page", ["hertz.md", "linear.md"])
def test_the_verlet_figures_of_the_step_pages_are_what_verify_and_solve_print(dtcalc, page):
    path = ROOT / "docs" / "commands" / page
    printed = _printed(
        r"Verlet errs by ([\d.]+) % \(linear\) and ([\d.]+) % \(Hertz–Mindlin\), and `solve` gives ([\d.]+) and "
        r"([\d.]+) times the step \(([\d.]+) µs against ([\d.]+) µs, ([\d.]+) µs against ([\d.]+) µs\)", path
    )
    errs = [_value(dtcalc, "verify", model, *README_BALLS, "-i", "verlet") for model in ("linear", "hertz")]
    found = [_json(dtcalc, "solve", model, *README_BALLS, "--onset-phases", "64") for model in ("linear", "hertz")]
    values = [*errs, *(f["dt_accuracy"] / f["dt_paper"] for f in found)]
    values += [t * 1e6 for f in found for t in (f["dt_accuracy"], f["dt_paper"])]
    for text, value in zip(printed, values, strict=True):
        assert _agrees(text, value), (page, text, value)


def test_the_10_degree_figures_of_the_oblique_page_are_what_verify_prints(dtcalc):
    spin, impulse, rebound, normal = _printed(
        r"a 10° impact's spin is ([\d.]+) % off, its tangential impulse ([\d.]+) % of μJ_n off, its rebound "
        r"([\d.]+) % and its normal error ([\d.]+) %", ROOT / "docs" / "commands" / "oblique.md"
    )
    data = _json(dtcalc, "verify", "hertz", "--radius", "3cm", "--velocity", "0.5", "--angle", "10", "--friction",
                 "0.3", "--integrator", "verlet")  # fmt: skip
    for text, key in ((spin, "spin_error"), (impulse, "alpha_tangential"), (rebound, "rebound_error"),
                      (normal, "alpha_sim")):  # fmt: skip
        assert _agrees(text, data[key]), (key, text, data[key])


README_WARNINGS = {  # the README example -> the words of its prose that say why it warns
    "solve": ("The warning on stderr says so", "× the Rayleigh time, above 0.4"),
    "batch": ("after a warning that the 1 cm class lies below the radii the paper studied",
              "radius is outside the range the paper studied"),
}  # fmt: skip


@pytest.mark.slow
def test_the_readmes_examples_warn_only_where_its_prose_says_why(dtcalc, monkeypatch):
    monkeypatch.chdir(ROOT)
    prose = " ".join(" ".join(_prose(README)).split())
    for command in re.findall(r"^\$ (dtcalc .*)$", README.read_text(), flags=re.M):
        argv = shlex.split(command)
        stderr = dtcalc(*argv[1:]).stderr
        if argv[1] not in README_WARNINGS:
            assert stderr == "", (command, stderr)
            continue
        why, warning = README_WARNINGS[argv[1]]
        assert why in prose and warning in stderr, (command, stderr)
