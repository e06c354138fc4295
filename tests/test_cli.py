"""The command line: the group, formats, errors, exit statuses and the front door (dtcalc/cli)."""

import csv
import io
import json
import os
import subprocess
import sys

import pytest
from conftest import PAPER_HERTZ_DT, options
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dtcalc.cli import COMMANDS, all_commands

HERTZ = ["hertz", "--radius", "0.03", "--velocity", "0.5", "--error", "5"]
LINEAR = ["linear", "--radius", "0.03", "--error", "5"]


class TestHeadlineThroughTheCli:
    def test_hertz_value(self, dtcalc):
        run = dtcalc(*HERTZ, "--format", "value")
        assert run.exit_code == 0
        assert float(run.stdout) == PAPER_HERTZ_DT
        assert run.stdout.count("\n") == 1

    def test_linear_value(self, dtcalc):
        run = dtcalc(*LINEAR, "--format", "value")
        assert float(run.stdout) == pytest.approx(0.20486e-6, abs=0.000005e-6)

    def test_units_give_the_same_step(self, dtcalc):
        plain = dtcalc(*HERTZ, "--format", "value").stdout
        suffixed = dtcalc(
            "hertz",
            "--radius",
            "3cm",
            "--velocity",
            "50cm/s",
            "--error",
            "5%",
            "--youngs",
            "210GPa",
            "--density",
            "8g/cm3",
            "--format",
            "value",
        ).stdout
        assert float(plain) == pytest.approx(float(suffixed), rel=1e-15)

    def test_the_value_is_the_apis_to_the_last_digit(self, dtcalc):
        from conftest import STEEL

        from dtcalc import hertz_step

        assert float(dtcalc(*HERTZ, "--format", "value").stdout) == hertz_step(STEEL, 0.5, 5).dt

    def test_rayleigh_time_in_json(self, dtcalc):
        data = json.loads(dtcalc(*LINEAR, "--format", "json").stdout)
        assert data["contact_time"] == pytest.approx(32.048e-6, abs=0.0005e-6)


class TestFormats:
    def test_json_fields(self, dtcalc):
        data = json.loads(dtcalc(*HERTZ, "--format", "json").stdout)
        for key in (
            "dt",
            "contact_time",
            "c_dt",
            "steps_per_contact",
            "effective_mass",
            "effective_radius",
            "effective_modulus",
            "shear_modulus",
            "damping_ratio",
            "equation",
            "velocity",
            "error",
        ):
            assert key in data, key
        assert data["equation"] == "eq 23"
        assert data["contact_time_equation"] == "eq 17"
        assert data["c_dt"] == pytest.approx(data["dt"] / data["contact_time"], rel=1e-14)
        assert all(k == k.lower() and " " not in k for k in data)

    def test_csv_has_header_and_one_row(self, dtcalc):
        rows = list(csv.DictReader(io.StringIO(dtcalc(*HERTZ, "--format", "csv").stdout)))
        assert len(rows) == 1
        assert float(rows[0]["dt"]) == PAPER_HERTZ_DT

    def test_lammps_line(self, dtcalc):
        out = dtcalc(*HERTZ, "--format", "lammps").stdout
        assert out.startswith("timestep ")
        assert float(out.split()[1]) == PAPER_HERTZ_DT
        assert out.count("\n") == 1

    def test_table_says_what_and_which_unit(self, dtcalc):
        out = dtcalc(*HERTZ).stdout
        assert "2.34259" in out and "µs" in out and "eq 23" in out
        assert "\x1b[" not in out  # no colour codes when stdout is not a terminal
        for name in ("G", "m*", "R*", "E*", "ξ", "C_ΔT"):
            assert name in out

    def test_wall_in_json(self, dtcalc):
        data = json.loads(dtcalc(*HERTZ, "--wall", "--format", "json").stdout)
        assert data["wall"] is True
        assert data["effective_radius"] == 0.03
        assert data["youngs_b"] is None  # a rigid wall: infinite modulus

    def test_unequal_pair(self, dtcalc):
        data = json.loads(dtcalc(*LINEAR, "--radius-b", "1cm", "--format", "json").stdout)
        assert data["radius_b"] == pytest.approx(0.01)
        small = json.loads(dtcalc("linear", "--radius", "1cm", "--format", "json").stdout)
        assert data["dt"] == small["dt"]  # the smaller particle's Rayleigh time governs

    def test_warning_outside_the_studied_range(self, dtcalc):
        run = dtcalc("hertz", "--radius", "1mm", "--velocity", "20", "--format", "value")
        assert run.exit_code == 0
        assert "outside the range the paper studied" in run.stderr
        assert float(run.stdout) > 0

    def test_version(self, dtcalc):
        run = dtcalc("--version")
        assert run.exit_code == 0
        assert run.stdout.startswith("dtcalc, version ")


BAD_INPUTS = [
    (["linear", "--radius", "abc"], "--radius"),
    (["linear", "--radius", "nan"], "--radius"),
    (["linear", "--radius", "inf"], "--radius"),
    (["linear", "--radius", "-inf"], "--radius"),
    (["linear", "--radius", "0"], "--radius"),
    (["linear", "--radius", "-0.03"], "--radius"),
    (["linear", "--radius", "3furlong"], "--radius"),
    (["linear", "--radius", "0.03", "--density", "0"], "--density"),
    (["linear", "--radius", "0.03", "--youngs", "-1GPa"], "--youngs"),
    (["hertz", "--radius", "0.03", "--velocity", "0"], "--velocity"),
    (["hertz", "--radius", "0.03", "--velocity", "-1m/s"], "--velocity"),
    (["linear", "--radius", "0.03", "--poisson", "0.51"], "--poisson"),
    (["linear", "--radius", "0.03", "--poisson", "-1"], "--poisson"),
    (["linear", "--radius", "0.03", "--restitution", "0"], "--restitution"),
    (["linear", "--radius", "0.03", "--restitution", "1.01"], "--restitution"),
    (["linear", "--radius", "0.03", "--error", "0"], "--error"),
    (["linear", "--radius", "0.03", "--error", "-5%"], "--error"),
    (["linear", "--radius", "0.03", "--format", "xml"], "--format"),
    (["linear"], "--radius"),
    (["hertz", "--radius", "0.03"], "--velocity"),
    (["linear", "--radius", "0.03", "--radius-b", "0"], "--radius-b"),
    (["linear", "--radius", "0.03", "--wall", "--radius-b", "1"], "--radius-b"),
    (["verify", "linear", "--radius", "0.03", "--dt", "0"], "--dt"),
    (["verify", "linear", "--radius", "0.03", "--dt", "-1us"], "--dt"),
    (["verify", "hertz", "--radius", "0.03"], "--velocity"),
    (["verify", "linear", "--radius", "0.03", "--onset-phase", "1"], "--onset-phase"),
    (["verify", "linear", "--radius", "0.03", "--onset-phase", "0.5", "--onset-phases", "4"], "--onset-phase"),
    (["verify", "linear", "--radius", "0.03", "--integrator", "rk4"], "--integrator"),
    (["verify", "hertz", "--radius", "0.03", "-v", "1", "--stiffness", "1e6"], "--stiffness"),
    (["solve", "linear", "--radius", "0.03", "--onset-phases", "0"], "--onset-phases"),
    (["solve", "linear", "--radius", "0.03", "--c-min", "0.1", "--c-max", "0.01"], "--c-max"),
    (["nonsense"], "nonsense"),
]


@pytest.mark.parametrize(("args", "named"), BAD_INPUTS, ids=[" ".join(a) for a, _ in BAD_INPUTS])
def test_bad_input_is_one_line_exit_2(dtcalc, args, named):
    run = dtcalc(*args)
    assert run.exit_code == 2
    assert run.stdout == ""
    assert run.stderr.count("\n") == 1, run.stderr
    assert named in run.stderr
    assert "Traceback" not in run.stderr


@pytest.mark.parametrize(
    ("args", "allowed"),
    [
        (["linear", "--radius", "-1"], "> 0 m"),
        (["linear", "--radius", "0.03", "--poisson", "0.7"], "(-1, 0.5]"),
        (["linear", "--radius", "0.03", "--restitution", "2"], "(0, 1]"),
        (["linear", "--radius", "0.03", "--error", "0"], "in (0, 50] %"),
        (["hertz", "--radius", "0.03", "--velocity", "0"], "> 0 m/s"),
    ],
)
def test_error_names_the_allowed_range(dtcalc, args, allowed):
    assert allowed in dtcalc(*args).stderr


class TestVerifyAndSolveCli:
    def test_verify_exit_1_when_the_target_is_missed(self, dtcalc):
        run = dtcalc("verify", *HERTZ, "--format", "json")
        assert run.exit_code == 1
        data = json.loads(run.stdout)
        assert round(data["alpha_sim"], 3) == 6.387
        assert data["passed"] is False

    def test_verify_exit_0_when_within(self, dtcalc):
        run = dtcalc("verify", *LINEAR, "--format", "value")
        assert run.exit_code == 0
        assert round(float(run.stdout), 3) == 3.301

    def test_verify_table_names_the_integrator_on_dependent_lines(self, dtcalc, monkeypatch):
        monkeypatch.setenv("COLUMNS", "200")  # one line a row
        out = dtcalc("verify", *HERTZ, "--integrator", "verlet").stdout
        for line in out.splitlines():
            if "simulated restitution" in line or "steps in contact" in line or "within the target" in line:
                assert "[verlet]" in line, line
        assert "[euler]" in out and "[symplectic-euler]" in out

    def test_verify_onset_phases_lane_equals_single_phase(self, dtcalc):
        many = json.loads(dtcalc("verify", *HERTZ, "--onset-phases", "8", "-i", "verlet", "-f", "json").stdout)
        worst = many["onset_phase"]
        one = json.loads(dtcalc("verify", *HERTZ, "--onset-phase", str(worst), "-i", "verlet", "-f", "json").stdout)
        assert one["alpha_sim"] == many["alpha_sim"]

    def test_verify_step_budget_exit_3(self, dtcalc):
        run = dtcalc("verify", "linear", "--radius", "0.03", "--dt", "1e-13")
        assert run.exit_code == 3
        assert "steps" in run.stderr and "--max-steps" in run.stderr
        assert run.stdout == ""

    def test_verify_far_above_stability_exit_3(self, dtcalc):
        run = dtcalc("verify", "hertz", "--radius", "0.03", "-v", "0.5", "--dt", "1e100")
        assert run.exit_code == 3
        assert "non-finite" in run.stderr
        assert run.stderr.count("\n") == 1

    def test_solve_json(self, dtcalc):
        run = dtcalc("solve", *HERTZ, "--format", "json")
        assert run.exit_code == 0
        data = json.loads(run.stdout)
        for key in ("dt", "dt_exceeds", "c_dt", "onset_phases", "integrator", "dt_paper", "ratio_to_paper"):
            assert key in data
        assert data["integrator"] == "verlet"
        assert data["onset_phases"] == 64
        assert data["dt"] < data["dt_exceeds"] <= data["dt"] * 1.0051  # the next step of the 0.5 % grid

    def test_solve_lammps_line(self, dtcalc):
        run = dtcalc("solve", *LINEAR, "--format", "lammps")
        assert run.stdout.startswith("timestep ")

    def test_solve_exit_1_when_nothing_meets(self, dtcalc):
        run = dtcalc(
            "solve",
            "linear",
            "--radius",
            "0.03",
            "--error",
            "0.01",
            "-i",
            "euler",
            "--onset-phases",
            "2",
            "--format",
            "value",
        )
        assert run.exit_code == 1
        assert run.stdout == ""
        assert "smallest step" in run.stderr


@pytest.mark.parametrize("command", list(COMMANDS))
def test_every_command_has_help(dtcalc, command):
    assert all_commands()[command].help
    run = dtcalc(command, "--help")
    assert run.exit_code == 0
    assert "Usage: dtcalc " + command in run.stdout


def test_python_dash_m():
    proc = subprocess.run(
        [sys.executable, "-m", "dtcalc", *HERTZ, "--format", "value"], capture_output=True, text=True, check=False
    )
    assert proc.returncode == 0
    assert float(proc.stdout) == PAPER_HERTZ_DT


def test_value_format_does_not_import_numpy_or_rich():
    code = (
        "import sys; from dtcalc.cli import main; main(['hertz','-r','0.03','-v','0.5','-f','value']);"
        "print(sorted(m for m in ('numpy','rich','scipy') if m in sys.modules))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert proc.stdout.splitlines()[-1] == "[]"


@pytest.mark.parametrize("given", [None, "4"])
def test_numpy_starts_with_one_blas_thread_unless_told(given):
    """The command line starts numpy's BLAS with one thread (its import is then cheaper), keeping a user's value."""
    code = (
        "import os; from dtcalc.cli import main; main(['verify','hertz','-r','0.03','-v','0.5','-f','value']);"
        "import numpy, sys; print(os.environ['OPENBLAS_NUM_THREADS'], os.environ['OMP_NUM_THREADS'])"
    )
    env = {k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}
    if given is not None:
        env["OPENBLAS_NUM_THREADS"] = given
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False, env=env)
    assert proc.stdout.splitlines()[-1] == f"{given or '1'} 1"


# ---------------------------------------------------------------- what a command imports (its start-up cost)

# what `verify hertz` must not load: the other studies, laws and views, solve's command, click's "did you mean"
NOT_FOR_VERIFY = (
    "difflib",
    "rich",
    "dtcalc.studies.compare",
    "dtcalc.studies.figures",
    "dtcalc.studies.fit",
    "dtcalc.studies.scale",
    "dtcalc.studies.solve",
    "dtcalc.models.linear",
    "dtcalc.models.dmt",
    "dtcalc.models.jkr",
    "dtcalc.models.sjkr",
    "dtcalc.cli.solve",
    "dtcalc.output.steps",
    "dtcalc.output.solve",
    "dtcalc.output.studies",
    "dtcalc.output.check",
)


def _modules_after(args: list[str], modules) -> tuple[str, list[str]]:
    """The stdout of ``dtcalc args`` run in a fresh interpreter, and which of ``modules`` it had imported."""
    code = (
        "import io, json, sys; from dtcalc.cli import main\n"
        "out, sys.stdout = sys.stdout, io.StringIO(); main(json.loads(sys.argv[1])); printed = sys.stdout.getvalue()\n"
        "sys.stdout = out; print(json.dumps([printed, sorted(m for m in json.loads(sys.argv[2]) if m in sys.modules)]))"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code, json.dumps(args), json.dumps(list(modules))],
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    printed, imported = json.loads(proc.stdout.splitlines()[-1])
    return printed, imported


@pytest.mark.parametrize("short", [False, True], ids=["long options", "short options"])
def test_verify_imports_only_what_it_runs(short):
    args = (
        ["-r", "0.03", "-v", "0.5", "-f", "value"]
        if short
        else ["--radius", "0.03", "--velocity", "0.5", "--format", "value"]
    )
    printed, imported = _modules_after(["verify", "hertz", *args], (*NOT_FOR_VERIFY, "dtcalc.studies.verify", "numpy"))
    assert float(printed) > 0
    assert imported == ["dtcalc.studies.verify", "numpy"]  # what it does need, to show the check can see a module


def test_solve_and_check_still_find_their_views(dtcalc):
    """The views verify no longer loads are found when their records are rendered (each in a fresh process)."""
    printed, imported = _modules_after([*HERTZ, "--format", "json"], ("dtcalc.output.steps", "dtcalc.output.simulate"))
    assert json.loads(printed)["dt"] == PAPER_HERTZ_DT and imported == ["dtcalc.output.steps"]
    args = ["solve", "hertz", "-r", "0.03", "-v", "0.5", "--integrator", "verlet", "--onset-phases", "1", "-f", "json"]
    printed, imported = _modules_after(args, ("dtcalc.output.solve", "dtcalc.studies.solve", "dtcalc.studies.fit"))
    assert json.loads(printed)["dt"] > 0 and imported == ["dtcalc.output.solve", "dtcalc.studies.solve"]


def test_solve_without_friction_loads_no_oblique_engine():
    # the scan is written as steps (for check, which runs many in lockstep): run alone and head-on it needs no
    # oblique collision, so not the oblique engine's modules either (17 ms of start-up)
    args = ["solve", "hertz", "-r", "0.03", "-v", "0.5", "--onset-phases", "1", "-f", "value"]
    printed, imported = _modules_after(args, ("dtcalc.sim.oblique", "dtcalc.sim.steps", "dtcalc.studies.tangential"))
    assert float(printed) > 0 and imported == ["dtcalc.sim.steps"]


def test_short_options_parse_as_long_ones_without_an_exception():
    """`-r 0.03` is matched as a short option at once: the same step as `--radius 0.03`, and no difflib (click
    imports it for the "did you mean" of the NoSuchOption it would otherwise raise and catch)."""
    long = _modules_after([*HERTZ, "--format", "value"], ["difflib"])
    for args in (
        ["-r", "0.03", "-v", "0.5", "-f", "value"],
        ["-r0.03", "-v0.5", "-fvalue"],
        ["-qr", "0.03", "-v", "0.5", "-f", "value"],
    ):
        printed, imported = _modules_after(["hertz", *args], ["difflib"])
        assert (float(printed), imported) == (PAPER_HERTZ_DT, [])
    assert long == (f"{PAPER_HERTZ_DT!r}\n", [])


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["-Z", "3"], "dtcalc hertz: error: No such option '-Z'.\n"),
        (
            ["--radiuss", "3"],
            "dtcalc hertz: error: No such option '--radiuss'. (Did you mean one of: '--radius', '--radius-b', "
            "'--wall-radius'?)\n",
        ),
    ],
)
def test_unknown_options_are_still_named(dtcalc, args, message):
    run = dtcalc("hertz", *args)
    assert (run.exit_code, run.stderr) == (2, message)


def test_a_command_line_looks_up_no_translation():
    """click's --help text is translated through gettext, whose catalogue search (1 ms at every start-up)
    finds nothing: dtcalc's own --help option is not looked up, and its text is click's."""
    code = (
        "import gettext, io, sys\n"
        "calls = []\n"
        "real = gettext.dgettext\n"
        "gettext.dgettext = lambda *a: calls.append(a) or real(*a)\n"
        "from dtcalc.cli import main\n"
        "out, sys.stdout = sys.stdout, io.StringIO()\n"
        "main(['hertz', '-r', '0.03', '-v', '0.5', '-f', 'value'])\n"
        "main(['verify', 'hertz', '-r', '0.03', '-v', '0.5', '-f', 'value'])\n"
        "sys.stdout = out; print(len(calls))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert proc.stdout.splitlines()[-1] == "0"


def test_help_option_reads_as_clicks(dtcalc):
    for args in (["--help"], ["hertz", "-h"], ["verify", "--help"]):
        assert "  -h, --help" in dtcalc(*args).stdout and "Show this message and exit." in dtcalc(*args).stdout


def test_studies_names_stay_the_study_functions():
    """dtcalc.studies imports its modules on first use; a submodule named as its study (solve.py, solve)
    imported first does not put the module in the function's place."""
    code = (
        "import sys, dtcalc.studies as s\n"
        "loaded = sorted(m for m in sys.modules if m.startswith('dtcalc.studies.'))\n"
        "import dtcalc.studies.solve, dtcalc.studies.fit\n"
        "from dtcalc.studies import solve, fit, verify, settings, Solution\n"
        "print(loaded, callable(solve), callable(fit), callable(verify), settings.__name__, Solution.__module__)\n"
        "print(sorted(set(s.__all__) - set(dir(s))), all(getattr(s, n) is not None for n in s.__all__))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert proc.stdout.splitlines() == [
        "[] True True True dtcalc.studies.settings dtcalc.studies.solve",
        "[] True",
    ]


def test_models_registry_imports_a_law_on_first_use():
    code = (
        "import sys; from dtcalc.models import NORMAL_MODELS, COHESION_MODELS\n"
        "names = (list(NORMAL_MODELS), 'jkr' in NORMAL_MODELS, 'hooke' in NORMAL_MODELS, len(COHESION_MODELS))\n"
        "parts = ('linear', 'hertz', 'dmt', 'jkr', 'sjkr')\n"
        "laws = lambda: sorted(m for m in sys.modules if m.split('.')[-1] in parts)\n"
        "before = laws(); cls = NORMAL_MODELS['hertz']\n"
        "print(names, before, laws(), cls.__name__, NORMAL_MODELS['hertz'] is cls)"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert proc.stdout.splitlines()[-1] == (
        "(['linear', 'hertz', 'dmt', 'jkr'], True, False, 1) [] ['dtcalc.models.hertz'] Hertz True"
    )
    from dtcalc.models import NORMAL_MODELS

    with pytest.raises(KeyError):
        NORMAL_MODELS["hooke"]


# ---------------------------------------------------------------- fuzz

TOKENS = [
    "linear",
    "hertz",
    "verify",
    "solve",
    "--radius",
    "-r",
    "--velocity",
    "-v",
    "--error",
    "--density",
    "--youngs",
    "--poisson",
    "--restitution",
    "--radius-b",
    "--density-b",
    "--youngs-b",
    "--poisson-b",
    "--wall",
    "--format",
    "json",
    "csv",
    "value",
    "lammps",
    "table",
    "--dt",
    "--integrator",
    "euler",
    "verlet",
    "symplectic-euler",
    "--contact-end",
    "force",
    "overlap",
    "--onset-phase",
    "--onset-phases",
    "--stiffness",
    "--tolerance",
    "--max-steps",
    "0.03",
    "3cm",
    "0.5",
    "5",
    "5%",
    "-1",
    "0",
    "nan",
    "inf",
    "1e300",
    "1e-300",
    "0.3",
    "0.75",
    "1",
    "2",
    "3furlong",
    "",
    "--",
    "-x",
    "210GPa",
    "2.3us",
    "1e-13",
    "100",
    "8",
    "0.99",
    "fit",
    "compare",
    "scale",
    "figure",
    "batch",
    "--to-radius",
    "--to-youngs",
    "--to-velocity",
    "--points",
    "--c-min",
    "--c-max",
    "3",
    "4",
    "7",
    "--model",
    "linear",
    "--verify",
    "--help",
    "--version",
    "oblique",
    "--angle",
    "--angles",
    "--friction",
    "--spin-a",
    "--spin-b",
    "--sliding",
    "lammps",
    "liggghts",
    "--tangential-stiffness",
    "--tangential-damping",
    "90",
    "-0.1",
    "0,95",
    "0,30",
    "--fixed-b",
    "--paper-setting",
    "-q",
]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(TOKENS), max_size=12))
def test_fuzz_never_tracebacks(dtcalc, argv):
    run = dtcalc(*argv)
    assert 0 <= run.exit_code <= 3
    assert "Traceback" not in run.stderr
    if run.exit_code == 2:
        assert run.stdout == ""


def test_no_colour_in_pipes():
    proc = subprocess.run([sys.executable, "-m", "dtcalc", *HERTZ], capture_output=True, text=True, check=True)
    assert "\x1b[" not in proc.stdout
    assert "2.34259" in proc.stdout


magnitudes = st.sampled_from(["1e-320", "1e-300", "1e-150", "1e-20", "1", "1e20", "1e150", "1e300", "1.7e308"])


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    st.sampled_from(
        [
            ["hertz"],
            ["linear"],
            ["verify", "hertz"],
            ["verify", "linear"],
            ["compare"],
            ["fit", "linear"],
            ["solve", "hertz"],
        ]
    ),
    magnitudes,
    magnitudes,
    magnitudes,
    magnitudes,
)
@pytest.mark.slow
def test_extreme_magnitudes_never_traceback(dtcalc, command, radius, velocity, density, youngs):
    args = [*command, *options(radius=radius, velocity=velocity, density=density, youngs=youngs, format="json")]
    if command[0] == "solve":
        args += ["--onset-phases", "1"]
    run = dtcalc(*args)
    assert run.exit_code in (0, 1, 2, 3), run.stderr
    assert "Traceback" not in run.stderr
    if run.exit_code in (0, 1):
        assert run.stdout.strip()  # a result (verify's 1 is a verdict, with its table)
    else:
        assert run.stdout == ""
        assert run.stderr.strip().count("\n") == 0, run.stderr  # one line


def test_shell_completion_through_click():
    env = {
        **os.environ,
        "COMP_WORDS": "dtcalc verify hertz --int",
        "COMP_CWORD": "3",
        "_DTCALC_COMPLETE": "bash_complete",
    }
    proc = subprocess.run([sys.executable, "-m", "dtcalc"], capture_output=True, text=True, env=env, check=False)
    assert "plain,--integrator" in proc.stdout.splitlines()
