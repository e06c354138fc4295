"""The front door: what a new user trips over, each a behaviour (dtcalc/cli)."""

import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import STEEL

from dtcalc.contact import linear_contact_duration

HERTZ = ["hertz", "--radius", "3cm", "--velocity", "0.5"]


def width(text: str) -> int:
    return max(len(line) for line in text.splitlines())


def test_dtcalc_alone_prints_the_help(dtcalc):
    run = dtcalc()
    assert run.exit_code == 0
    assert run.stdout == dtcalc("--help").stdout
    assert run.stdout.startswith("Usage: dtcalc [OPTIONS] COMMAND [ARGS]...")
    assert "Commands:" in run.stdout and run.stderr == ""


@pytest.mark.parametrize(
    "args",
    [
        ["batch", "man/example-classes.csv", "-o", "/missing/dir/out.csv"],
        ["figure", "7", "--csv", "/missing/x.csv"],
        ["figure", "4", "--png", "/missing/x.png"],
    ],
)
def test_a_file_in_a_missing_folder_is_one_line(dtcalc, monkeypatch, args):
    from pathlib import Path

    monkeypatch.chdir(Path(__file__).resolve().parent.parent)
    run = dtcalc(*args)
    assert run.exit_code == 2
    assert run.stdout == ""
    assert run.stderr.count("\n") == 1
    assert "the folder /missing" in run.stderr and "does not exist" in run.stderr
    assert run.stderr.startswith(f"dtcalc {args[0]}: error: ")


def test_an_unwritable_file_found_only_while_writing_is_one_line(dtcalc, tmp_path, monkeypatch):
    # the folder exists when the options are read, and is gone when the file is written
    import dtcalc.files as files

    real = files.tempfile.mkstemp

    def gone(*args, **kwargs):
        raise FileNotFoundError(2, "No such file or directory")

    monkeypatch.setattr(files.tempfile, "mkstemp", gone)
    run = dtcalc("figure", "7", "--csv", str(tmp_path / "fig.csv"))
    monkeypatch.setattr(files.tempfile, "mkstemp", real)
    assert run.exit_code == 2
    assert run.stderr == f"dtcalc figure: error: cannot write {tmp_path / 'fig.csv'}: No such file or directory\n"
    assert list(tmp_path.iterdir()) == []


class TestAGivenLinearStiffness:
    """With --stiffness the contact is that spring's: its damped half period is the contact time everywhere."""

    K = 1e6  # N/m: a soft LAMMPS hooke kn

    def half_period(self):
        return linear_contact_duration(self.K, STEEL.effective_mass, 0.75)

    def test_linear(self, dtcalc):
        data = json.loads(dtcalc("linear", "-r", "3cm", "--stiffness", "1e6", "-f", "json").stdout)
        assert data["contact_time"] == pytest.approx(self.half_period(), rel=1e-14)
        assert data["dt"] == pytest.approx(self.half_period() * 5.3776 / 841.25, rel=1e-14)  # eq 22's C_ΔT
        assert data["stiffness"] == self.K

    def test_verify(self, dtcalc):
        data = json.loads(dtcalc("verify", "linear", "-r", "3cm", "-k", "1e6", "-i", "verlet", "-f", "json").stdout)
        assert data["contact_time"] == pytest.approx(self.half_period(), rel=1e-14)
        assert data["steps_per_contact"] == pytest.approx(841.25 / 5.3776, rel=1e-12)
        # the simulated contact lasts the half period it is judged by (not eq 12's 32 µs, 66× shorter)
        assert data["contact_duration"] == pytest.approx(self.half_period(), rel=0.01)
        assert data["alpha_sim"] < 0.1  # velocity Verlet at 156 steps per contact

    def test_solve_scans_fractions_of_it(self, dtcalc):
        data = json.loads(
            dtcalc("solve", "linear", "-r", "3cm", "-k", "1e6", "--onset-phases", "8", "-f", "json").stdout
        )
        assert data["contact_time"] == pytest.approx(self.half_period(), rel=1e-14)
        assert data["c_dt"] == pytest.approx(data["dt"] / self.half_period(), rel=1e-14)
        default = json.loads(dtcalc("solve", "linear", "-r", "3cm", "--onset-phases", "8", "-f", "json").stdout)
        assert data["c_dt"] == pytest.approx(default["c_dt"], rel=0.02)  # the same spring physics, scaled

    def test_hertz_refuses_it_naming_the_option_and_the_text_typed(self, dtcalc):
        run = dtcalc("verify", *HERTZ, "--stiffness", "1e6")
        assert run.exit_code == 2
        assert (
            run.stderr == "dtcalc verify: error: --stiffness: 1e6 is not allowed; it applies to the linear model only\n"
        )


def test_tables_honour_the_terminal_width(dtcalc, monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    for args in (["verify", *HERTZ], ["compare", "-r", "3cm", "-v", "0.5"], ["solve", *HERTZ], ["fit", *HERTZ]):
        assert width(dtcalc(*args).stdout) <= 80, args  # not a terminal: 80 columns
    monkeypatch.setenv("COLUMNS", "60")
    out = dtcalc("verify", *HERTZ).stdout
    assert width(out) <= 60
    assert "6.38715" in out  # wrapped, not cut
    monkeypatch.setenv("COLUMNS", "200")
    assert width(dtcalc("compare", "-r", "3cm", "-v", "0.5").stdout) > 120  # a wide terminal is used


def test_tables_have_no_colour_in_a_pipe():
    proc = subprocess.run([sys.executable, "-m", "dtcalc", *HERTZ], capture_output=True, text=True, check=True)
    assert "\x1b[" not in proc.stdout and "2.34259" in proc.stdout


def test_minus_e_is_not_the_error(dtcalc):
    # in DEM e is the restitution: `hertz -e 0.9` must not silently mean α = 0.9 %
    run = dtcalc(*HERTZ, "-e", "0.9")
    assert run.exit_code == 2
    assert "No such option" in run.stderr and "-e" in run.stderr


@pytest.mark.parametrize(
    ("command", "args", "warning"),
    [  # 63 Pa in a Hertz impact is refused (its overlap), so the linear step shows the warning
        (["linear", "--radius", "3cm"], ["--youngs", "63"], "did you forget the unit? 63 is 63 Pa"),
        (HERTZ, ["--error", "0.05"], "5 % is written 5"),
    ],
)
def test_implausible_bare_numbers_are_warned_about(dtcalc, command, args, warning):
    run = dtcalc(*command, *args, "-f", "value")
    assert run.exit_code == 0
    assert warning in run.stderr
    assert run.stderr.startswith(f"dtcalc {command[0]}: warning: ")
    assert dtcalc(*command, args[0], args[1] + ("Pa" if args[0] == "--youngs" else "%"), "-f", "value").stderr == ""


def test_a_modulus_with_its_unit_forgotten_is_refused_in_a_hertz_impact_naming_the_units(dtcalc):
    run = dtcalc(*HERTZ, "--youngs", "63", "-f", "value")
    assert run.exit_code == 2 and run.stderr.count("\n") == 1 and "units of the speed and the modulus" in run.stderr


def test_an_input_refused_gets_one_line_not_a_warning_too(dtcalc):
    run = dtcalc(*HERTZ, "--youngs", "1e-320")
    assert run.exit_code == 2
    assert run.stderr.count("\n") == 1 and "error" in run.stderr


@pytest.mark.parametrize("quiet", [["-q"], ["--quiet"], "env"])
def test_quiet_silences_warnings(dtcalc, monkeypatch, quiet):
    args = ["hertz", "--radius", "1mm", "--velocity", "0.5", "-f", "value"]
    assert "outside the range the paper studied" in dtcalc(*args).stderr
    if quiet == "env":
        monkeypatch.setenv("DTCALC_QUIET", "1")
        run = dtcalc(*args)
    else:
        run = dtcalc(*args, *quiet)
        assert dtcalc(*quiet, *args).stderr == ""  # before the command too
    assert run.exit_code == 0 and run.stderr == "" and float(run.stdout) > 0


def test_quiet_never_silences_an_error(dtcalc):
    run = dtcalc("hertz", "--radius", "-1", "-q")
    assert run.exit_code == 2 and "error" in run.stderr


def test_a_step_above_the_stability_limit_is_not_a_restitution(dtcalc):
    run = dtcalc("verify", *HERTZ, "--dt", "1", "-f", "json")
    assert run.exit_code == 1
    data = json.loads(run.stdout)
    assert data["stable"] is False
    assert data["restitution_sim"] is None and data["alpha_sim"] is None
    assert data["dt"] > data["stability_limit"]
    assert "above the stability limit" in run.stderr
    table = dtcalc("verify", *HERTZ, "--dt", "1").stdout
    assert "unstable" in table and "2.9e+10" not in table
    assert dtcalc("verify", *HERTZ, "--dt", "1", "-f", "value").stdout == "inf\n"


def test_the_plot_hint_names_both_installs(dtcalc, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib raises ImportError
    run = dtcalc("figure", "4", "--png", str(tmp_path / "f.png"))
    assert run.exit_code == 2
    assert "pip install 'dtcalc[plot]'" in run.stderr and "pip install '.[plot]'" in run.stderr
    assert run.stderr.count("\n") == 1


def test_solve_says_how_its_step_compares_with_the_rules(dtcalc, monkeypatch):
    data = json.loads(dtcalc("solve", *HERTZ, "-f", "json").stdout)
    assert data["steps_per_contact"] == pytest.approx(5.29, abs=0.01)  # 3 cm steel at 5 %
    assert data["rayleigh_time"] == pytest.approx(32.048e-6, abs=5e-10)
    assert data["rayleigh_fraction"] == pytest.approx(data["dt"] / data["rayleigh_time"], rel=1e-14)
    assert data["stability_fraction"] == pytest.approx(data["dt"] / data["stability_limit"], rel=1e-14)
    assert 0 < data["stability_fraction"] < 1
    monkeypatch.setenv("COLUMNS", "300")
    out = dtcalc("solve", *HERTZ).stdout
    assert "is 5.29 steps per contact, 1.07 × the Rayleigh time" in out
    assert "× the stability limit" in out


def test_the_readme_counts_its_own_numbers():
    from pathlib import Path

    readme = (Path(__file__).resolve().parent.parent / "README.md").read_text()
    assert "30–40 times" not in readme
    assert "about 40 times" in readme and "43× and 39×" in readme
    from dtcalc.studies import verify

    for model, ratio in (("hertz", 43), ("linear", 39)):  # the engine's own errors at the paper's 5 % steps
        a = verify(model, STEEL, velocity=0.5).alpha_by_integrator
        assert round(a["euler"] / a["verlet"]) == ratio


def test_every_error_names_the_command(dtcalc):
    assert dtcalc("verify", "linear", "-r", "-3cm").stderr.startswith("dtcalc verify: error: ")
    run = dtcalc("solve", "linear", "-r", "3cm", "--c-min", "0.1", "--c-max", "0.01")
    assert run.stderr.startswith("dtcalc solve: error: --c-max: 0.01 is not allowed")
    assert dtcalc("nonsense").stderr.startswith("dtcalc: error: ")


def test_stability_limit_of_a_linear_spring_by_hand():
    from dtcalc.relations import paper_law

    law = paper_law("linear", STEEL, 0.75)
    omega = math.sqrt(law.stiffness / law.effective_mass)
    xi = -math.log(0.75) / math.sqrt(math.pi**2 + math.log(0.75) ** 2)
    assert float(law.stability_limit(1.0)) == pytest.approx(2 / omega * (math.sqrt(1 + xi * xi) - xi), rel=1e-14)


# ---------------------------------------------------------------- issue 16: the front door, second round


class TestThePapersStepSaysItIsEulers:
    """linear and hertz give explicit Euler's step; the table and the lammps line name the command for Verlet."""

    @pytest.mark.parametrize("args", [["linear", "--radius", "0.03"], HERTZ])
    def test_table(self, dtcalc, args):
        out = dtcalc(*args).stdout
        note = [line for line in out.splitlines() if "explicit Euler" in line]
        assert note, out
        assert f"dtcalc solve {args[0]}" in out.replace("\n", " ")

    @pytest.mark.parametrize("args", [["linear", "--radius", "0.03"], HERTZ])
    def test_lammps_comment(self, dtcalc, args):
        out = dtcalc(*args, "--format", "lammps").stdout
        assert out.count("\n") == 1 and out.startswith("timestep ")
        assert "explicit Euler" in out and f"dtcalc solve {args[0]}" in out

    @pytest.mark.parametrize("args", [["linear", "--radius", "0.03"], HERTZ])
    def test_value_and_json_unchanged(self, dtcalc, args):
        value = dtcalc(*args, "--format", "value").stdout
        data = json.loads(dtcalc(*args, "--format", "json").stdout)
        assert value == f"{data['dt']!r}\n"
        assert "explicit" not in json.dumps(data)


class TestAForgottenDensityUnit:
    def test_warns_below_100(self, dtcalc):
        run = dtcalc("hertz", "-r", "3cm", "-v", "0.5", "--density", "7.8", "-f", "value")
        assert run.exit_code == 0
        assert "--density" in run.stderr and "7.8g/cm3" in run.stderr and "kg/m3" in run.stderr

    @pytest.mark.parametrize("density", ["7.8g/cm3", "7800", "100"])
    def test_silent_with_a_unit_or_plausible(self, dtcalc, density):
        run = dtcalc("hertz", "-r", "3cm", "-v", "0.5", "--density", density, "-f", "value")
        assert run.exit_code == 0 and run.stderr == ""

    def test_density_b_too(self, dtcalc):
        run = dtcalc("linear", "-r", "3cm", "--density-b", "2.5", "-f", "value")
        assert "--density-b" in run.stderr


class TestScaleCsvIsFlat:
    def test_one_value_per_cell(self, dtcalc):
        import csv
        import io

        out = dtcalc("scale", "--radius", "5cm", "--to-radius", "1m", "-f", "csv").stdout
        rows = list(csv.DictReader(io.StringIO(out)))
        assert [r["model"] for r in rows] == ["linear", "hertz"]
        for r in rows:
            for cell in r.values():
                assert "{" not in cell and "[" not in cell
            float(r["factor"])
        assert float(rows[0]["radius_from"]) == 0.05 and float(rows[0]["radius_to"]) == 1.0
        assert float(rows[1]["factor"]) == pytest.approx(20)
        assert float(rows[0]["exponent_radius"]) == 1.0


DECKS = Path(__file__).resolve().parent / "decks"


class TestCheckForScripts:
    def failing(self, dtcalc, *extra):
        # the mill deck fails at --error 0.1: its step gives up to 0.5 %
        return dtcalc("check", str(DECKS / "mill.liggghts"), "--error", "0.1", "--no-friction", "-q", *extra)

    def test_fails_with_1_by_default(self, dtcalc):
        assert self.failing(dtcalc, "-f", "lammps").exit_code == 1

    def test_exit_zero(self, dtcalc):
        run = self.failing(dtcalc, "-f", "lammps", "--exit-zero")
        assert run.exit_code == 0 and run.stdout.startswith("timestep ")

    def test_exit_zero_keeps_bad_input_2(self, dtcalc, tmp_path):
        assert dtcalc("check", str(tmp_path / "missing.in"), "--exit-zero").exit_code == 2

    def test_value(self, dtcalc):
        run = dtcalc("check", str(DECKS / "mill.liggghts"), "--no-friction", "-q", "-f", "value")
        data = json.loads(dtcalc("check", str(DECKS / "mill.liggghts"), "--no-friction", "-q", "-f", "json").stdout)
        assert run.stdout == f"{data['recommended_dt']!r}\n"


def test_oblique_value_is_the_worst_judged_error(dtcalc):
    args = ["oblique", "hertz", "-r", "3cm", "-v", "0.5", "--friction", "0.3", "--angles", "10,40", "-q"]
    data = json.loads(dtcalc(*args, "-f", "json").stdout)
    worst = max(max(r["alpha"], r["alpha_tangential"] or 0.0) for r in data["angles"])
    assert dtcalc(*args, "-f", "value").stdout == f"{worst!r}\n"


class TestBatchRowsAsExcelWritesThem:
    def test_an_empty_row_is_a_blank_line(self, dtcalc, tmp_path):
        path = tmp_path / "classes.csv"
        path.write_text("radius,velocity,density\n0.01,1,2500\n,,\n0.02,2,2500\n , ,\n")
        run = dtcalc("batch", str(path))
        assert run.exit_code == 0, run.stderr
        assert run.stdout.count("\n") == 3
        assert "2 classes" in run.stderr

    def test_semicolons_and_decimal_commas(self, dtcalc, tmp_path):
        comma = tmp_path / "comma.csv"
        comma.write_text("radius,velocity,density,restitution\n0.02,1.5,2500,0.75\n0.04,2,7800,0.5\n")
        semi = tmp_path / "semi.csv"
        semi.write_text("radius;velocity;density;restitution\n0,02;1,5;2500;0,75\n0,04;2;7800;0,5\n;;;\n")
        tab = tmp_path / "tab.tsv"
        tab.write_text("radius\tvelocity\tdensity\trestitution\n0.02\t1.5\t2500\t0.75\n0.04\t2\t7800\t0.5\n")
        want = dtcalc("batch", str(comma))
        for path in (semi, tab):
            run = dtcalc("batch", str(path))
            assert run.exit_code == 0, run.stderr
            assert [row.split(",")[-3:] for row in run.stdout.splitlines()] == [
                row.split(",")[-3:] for row in want.stdout.splitlines()
            ]

    def test_a_semicolon_file_with_a_bad_cell_names_its_line(self, dtcalc, tmp_path):
        semi = tmp_path / "semi.csv"
        semi.write_text("radius;velocity\n0,02;1\n0,02;fast\n")
        run = dtcalc("batch", str(semi))
        assert run.exit_code == 2 and f"{semi}:3: velocity: 'fast'" in run.stderr


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("4.002mm", "length", "0.004002"),
        ("0.1mm", "length", "0.0001"),
        ("3cm", "length", "0.03"),
        ("7.8g/cm3", "density", "7800.0"),
        ("2.1MPa", "pressure", "2100000.0"),
        ("0.3us", "time", "3e-07"),
        ("1.7e-3km", "length", "1.7"),
    ],
)
def test_a_unit_adds_no_representation_noise(text, kind, si):
    from dtcalc.units import parse_quantity

    assert repr(float(parse_quantity(text, kind))) == si


def test_batch_writes_the_si_number_a_user_would_have_written(dtcalc, tmp_path):
    path = tmp_path / "classes.csv"
    path.write_text("radius,velocity\n4.002mm,1\n0.3mm,36km/h\n")
    rows = dtcalc("batch", str(path)).stdout.splitlines()
    assert rows[1].startswith("0.004002,1.0,") and rows[2].startswith("0.0003,10.0,")


class TestAnObliqueImpactEchoesTheVelocityTyped:
    ARGS = ("verify", "hertz", "-r", "3cm", "-v", "0.5", "--angle", "30")

    @pytest.mark.parametrize("friction", [[], ["--friction", "0.3"]])
    def test_json(self, dtcalc, friction):
        data = json.loads(dtcalc(*self.ARGS, *friction, "-f", "json").stdout)
        assert data["velocity"] == 0.5
        assert data["velocity_normal"] == pytest.approx(0.5 * math.cos(math.radians(30)), rel=1e-15)

    def test_head_on_normal_is_the_velocity(self, dtcalc):
        data = json.loads(dtcalc("verify", "hertz", "-r", "3cm", "-v", "0.7", "-f", "json").stdout)
        assert data["velocity"] == data["velocity_normal"] == 0.7

    def test_table_and_warning(self, dtcalc):
        run = dtcalc(*self.ARGS)
        rows = {line.split("│")[1].strip(): line.split("│")[3].strip() for line in run.stdout.splitlines()
                if line.count("│") == 5}  # fmt: skip
        assert rows["relative impact velocity"] == "0.5"
        assert rows["normal impact velocity v·cos θ"] == "0.433013"
        assert rows["impact angle from the normal"] == "30"
        assert "normal velocity" in run.stderr and "0.433013 m/s" in run.stderr and "0.5 m/s at 30°" in run.stderr


class TestCheckSaysWhenTheLawChangesTheRestitution:
    def test_tsuji(self, dtcalc):
        # by hand: LAMMPS' damping tsuji is η = α(e)·√(m*·k_n), α(e) the polynomial LAMMPS fits to Tsuji et al.
        # (1992)'s chart; it is eq 14's damping for ξ = α/√5, whose restitution is exp(−πξ/√(1 − ξ²)) (eq 10).
        # drop.lammps asks e = 0.8 (test_lammps: LAMMPS' own collision rebounds at this e)
        e = 0.8
        alpha = 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6
        xi = alpha / math.sqrt(5.0)
        gives = math.exp(-math.pi * xi / math.sqrt(1.0 - xi * xi))
        assert f"{gives:.4g}" == "0.8534"
        run = dtcalc("check", str(DECKS / "drop.lammps"), "-q", "--no-friction")
        text = " ".join(run.stdout.split())
        assert "asks e = 0.8" in text and "gives e = 0.8534" in text, run.stdout
        data = json.loads(dtcalc("check", str(DECKS / "drop.lammps"), "-q", "--no-friction", "-f", "json").stdout)
        beads = [p["restitution"] for p in data["pairs"] if p["radius_b"] is not None]
        assert beads == [pytest.approx(gives, rel=1e-12)] * 3  # 1–1, 1–2, 2–2
        assert all(p["restitution"] == pytest.approx(gives, rel=1e-5) for p in data["pairs"])  # the walls' too
        assert {p["restitution_deck"] for p in data["pairs"]} == {0.8}

    def test_silent_when_the_law_keeps_it(self, dtcalc):
        run = dtcalc("check", str(DECKS / "mill.liggghts"), "--no-friction", "-q")
        assert "asks e =" not in " ".join(run.stdout.split())

    def test_tsuji_of_0_6(self):
        from dtcalc.check import restitution_for, tsuji_eta

        assert restitution_for(tsuji_eta(0.6) / math.sqrt(5.0)) == pytest.approx(0.699, abs=5e-4)


DECKS_ALL = sorted(DECKS.glob("*.l*"))
CHECK_HALF = ((), ("--no-friction",))  # the whole judgement, the normal half
TABLES = {
    "linear": ["linear", "-r", "3cm"],
    "hertz wall": ["hertz", "-r", "3cm", "-v", "0.5", "--wall", "--youngs-b", "70GPa"],
    "verify": ["verify", "hertz", "-r", "3cm", "-v", "0.5", "--radius-b", "5cm"],
    "verify oblique": ["verify", "hertz", "-r", "3cm", "-v", "0.5", "--angle", "30", "--friction", "0.3"],
    "solve": ["solve", "linear", "-r", "3cm", "--onset-phases", "4"],
    "solve oblique": ["solve", "hertz", "-r", "3cm", "-v", "0.5", "--friction", "0.3", "--angles", "10,40"],
    "fit": ["fit", "hertz", "-r", "3cm", "-v", "0.5", "--points", "5"],
    "compare": ["compare", "-r", "3cm", "-v", "0.5"],
    "compare dt": ["compare", "-r", "3cm", "-v", "0.5", "--dt", "0.3us"],
    "scale": ["scale", "-r", "5cm", "--to-radius", "1m", "--to-youngs", "2.1MPa", "--to-density", "2500"],
    "oblique": ["oblique", "hertz", "-r", "3cm", "-v", "0.5", "--friction", "0.3", "--angles", "10,40"],
    # the mill's table with its friction columns; the other decks' normal half (the same columns but α_t's)
    **{f"check {deck.name}": ["check", str(deck), *CHECK_HALF[deck.name != "mill.liggghts"]] for deck in DECKS_ALL},
}


def words(text: str) -> list[str]:
    """The words of a drawn table: box-drawing characters dropped, trailing separators stripped."""
    plain = "".join(" " if "\u2500" <= ch <= "\u257f" else ch for ch in text)
    return [word.rstrip(";,:") for word in plain.split()]


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(TABLES))
def test_at_80_columns_no_number_or_word_is_broken(dtcalc, monkeypatch, name):
    monkeypatch.setenv("COLUMNS", "1000")
    wide = dtcalc(*TABLES[name], "-q")
    monkeypatch.setenv("COLUMNS", "80")
    narrow = dtcalc(*TABLES[name], "-q")
    assert narrow.exit_code == wide.exit_code in (0, 1), narrow.stderr
    assert max(len(line) for line in narrow.stdout.splitlines()) <= 80
    have = set(words(narrow.stdout))
    broken = [word for word in words(wide.stdout) if word not in have]
    assert not broken, f"split across lines at 80 columns: {broken[:10]}\n{narrow.stdout}"


@pytest.mark.parametrize(
    "text",
    [
        "radius,velocity\r0.01,1\r\r0.02,2\r",  # old Mac line ends
        "radius,velocity\r\n0.01,1\r\n,\r\n0.02,2\r\n\r\n",
        "\n\nradius,velocity\n0.01,1\n0.02,2",
        "radius,velocity\n0.01,1\n\u20280.02,2\n",
        "radius,velocity\n0.01,1\n0.02,2\n ,\n\n",
    ],
)
def test_batch_line_numbers_with_any_line_ends_and_blank_rows(text):
    from dtcalc.studies.batch import read_classes

    classes = read_classes(text)
    assert len(classes) == 2
    numbered = [i + 1 for i, line in enumerate(text.splitlines()) if line.strip(' \t,;"')]
    assert classes.lines.tolist() == numbered[1:]


@pytest.mark.parametrize(
    ("text", "warned"),
    [
        ("radius,velocity,density\n0.03,1,7.8\n0.03,1,7800\n0.03,1,2.5\n", "in 2 rows (first at line 2)"),
        ("radius,velocity,density\n3cm,1,7.8g/cm3\n0.03,1,7.8\n", "in 1 row (first at line 3)"),
        ("radius,velocity,density\n3cm,1,7.8g/cm3\n0.03,1,2500\n", None),
    ],
)
def test_batch_warns_of_a_density_with_a_forgotten_unit(dtcalc, tmp_path, text, warned):
    path = tmp_path / "classes.csv"
    path.write_text(text)
    run = dtcalc("batch", str(path))
    assert run.exit_code == 0
    lines = [line for line in run.stderr.splitlines() if "density" in line]
    if warned is None:
        assert lines == []
    else:
        assert len(lines) == 1 and warned in lines[0] and "g/cm3" in lines[0]


def test_check_with_no_step_to_recommend_fails_even_with_exit_zero(dtcalc):
    mill = ["check", str(DECKS / "mill.liggghts"), "--error", "0.001", "--no-friction", "-q"]
    run = dtcalc(*mill, "-f", "lammps", "--exit-zero")
    assert run.exit_code == 1 and run.stdout == ""
    table = dtcalc(*mill).stdout
    assert "None" not in table and "no timestep to recommend" in " ".join(table.split())


def test_batch_reads_excels_sep_line(dtcalc, tmp_path):
    path = tmp_path / "classes.csv"
    path.write_text("sep=;\nradius;velocity\n0,02;1,5\n")
    run = dtcalc("batch", str(path))
    assert run.exit_code == 0, run.stderr
    assert run.stdout.splitlines()[1].startswith("0.02,1.5,") and "at line 3" in run.stderr
    path.write_text("sep=|\nradius|velocity\n0.02|1.5\n")
    run = dtcalc("batch", str(path))
    assert run.exit_code == 2 and f"{path}:1: sep=|" in run.stderr


def test_solve_csv_with_angles_is_one_value_per_cell(dtcalc):
    import csv
    import io

    args = ["solve", "hertz", "-r", "3cm", "-v", "0.5", "--onset-phases", "4", "--friction", "0.3", "--angles", "10,40"]
    (row,) = csv.DictReader(io.StringIO(dtcalc(*args, "-f", "csv", "-q").stdout))
    assert "angles" not in row and (row["angles_1"], row["angles_2"]) == ("10.0", "40.0")
    assert not [cell for cell in row.values() if cell.startswith(("[", "{"))]


@pytest.mark.parametrize("text", ["radius,velocity\n0.02,1,3\n0.03,1,3\n", "radius;velocity\n0,02;1;3\n"])
def test_batch_refuses_rows_that_all_have_a_field_too_many(dtcalc, tmp_path, text):
    path = tmp_path / "classes.csv"
    path.write_text(text)
    run = dtcalc("batch", str(path))
    assert run.exit_code == 2 and run.stdout == ""
    assert run.stderr == f"dtcalc batch: error: {path}:2: expected 2 fields (radius,velocity), found 3\n"


# ---------------------------------------------------------------- a script gets the safe step (issue 30)

GLASS = ["-r", "1mm", "--density", "2500", "--youngs", "70GPa", "--poisson", "0.22", "--restitution", "0.9"]


def rayleigh_time_by_hand(radius, density, youngs, poisson):
    """Eq 12, written out here: T_R = πR√(ρ/G)/(0.1631ν + 0.8766), G = E/(2(1 + ν))."""
    shear = youngs / (2 * (1 + poisson))
    return math.pi * radius * math.sqrt(density / shear) / (0.1631 * poisson + 0.8766)


GLASS_RAYLEIGH = rayleigh_time_by_hand(1e-3, 2500, 70e9, 0.22)


def test_solve_value_and_lammps_print_the_recommended_step_and_step_accuracy_the_study(dtcalc):
    args = ["solve", "hertz", *GLASS, "-v", "1", "--onset-phases", "4"]
    data = json.loads(dtcalc(*args, "-f", "json", "-q").stdout)
    assert data["dt"] > GLASS_RAYLEIGH  # velocity Verlet's accuracy step is above T_R here
    expected = min(data["dt"], 0.4 * GLASS_RAYLEIGH, data["stability_limit"])
    value = dtcalc(*args, "-f", "value", "-q")
    assert value.exit_code == 0 and float(value.stdout) == pytest.approx(expected, rel=1e-12)
    lammps = dtcalc(*args, "-f", "lammps", "-q").stdout
    assert lammps.startswith(f"timestep {float(value.stdout)!r}  # s;") and "recommended step" in lammps
    accuracy = dtcalc(*args, "-f", "value", "--step", "accuracy")
    assert float(accuracy.stdout) == data["dt"]
    assert data["dt_accuracy"] == data["dt"]  # the table and JSON keep the study's answer


def test_hertz_value_is_capped_at_the_rayleigh_fraction(dtcalc):
    # a slow impact: eq 23's step is long, above 0.4 T_R
    args = ["hertz", *GLASS, "-v", "1mm/s", "--error", "30"]
    accuracy = float(dtcalc(*args, "-f", "value", "--step", "accuracy", "-q").stdout)
    assert accuracy > 0.4 * GLASS_RAYLEIGH
    run = dtcalc(*args, "-f", "value", "-q")
    assert float(run.stdout) == pytest.approx(0.4 * GLASS_RAYLEIGH, rel=1e-12) and run.stderr == ""
    run = dtcalc(*args, "-f", "value", "--rayleigh-limit", "0.2", "-q")
    assert float(run.stdout) == pytest.approx(0.2 * GLASS_RAYLEIGH, rel=1e-12)
    data = json.loads(dtcalc(*args, "-f", "json", "-q").stdout)
    assert data["dt"] == accuracy and data["limit"] == "rayleigh"


def test_hertz_stability_limit_is_the_engines(dtcalc):
    from dtcalc.bodies import Body, Pair
    from dtcalc.relations import paper_law

    for model, extra in (("hertz", ["-v", "2"]), ("linear", [])):
        data = json.loads(dtcalc(model, *GLASS, *extra, "-f", "json", "-q").stdout)
        pair = Pair(Body(radius=1e-3, density=2500, youngs=70e9, poisson=0.22))
        law = paper_law(model, pair, 0.9)
        assert data["stability_limit"] == pytest.approx(float(law.stability_limit(2.0)), rel=1e-12)


@pytest.mark.parametrize(
    "args",
    [
        ["solve", "hertz", *GLASS, "-v", "1", "--onset-phases", "4", "-f", "value", "--step", "accuracy"],
        ["solve", "hertz", *GLASS, "-v", "1", "--onset-phases", "4", "-f", "lammps", "--rayleigh-limit", "none"],
        ["hertz", *GLASS, "-v", "1mm/s", "--error", "30", "-f", "value", "--step", "accuracy"],
    ],
)
def test_quiet_never_silences_a_step_printed_above_0_4_rayleigh_times(dtcalc, args):
    run = dtcalc("-q", *args)
    assert run.exit_code == 0 and float(run.stdout.split()[1 if args[-1] == "none" else 0]) > 0.4 * GLASS_RAYLEIGH
    lines = run.stderr.splitlines()
    assert len(lines) == 1 and "× the Rayleigh time, above 0.4" in lines[0] and "warning" in lines[0]


def test_quiet_keeps_the_recommended_step_below_0_4_rayleigh_times_silent(dtcalc):
    run = dtcalc("-q", "solve", "hertz", *GLASS, "-v", "1", "--onset-phases", "4", "-f", "value")
    assert run.exit_code == 0 and run.stderr == ""


def test_check_with_no_step_says_why_even_when_quiet(dtcalc):
    # (the normal half alone: at 0.001 % no pair has a head-on step, and the friction half would only cost time)
    run = dtcalc("check", str(DECKS / "mill.liggghts"), "--error", "0.001", "-f", "value", "-q", "--no-friction")
    assert run.exit_code == 1 and run.stdout == ""
    lines = run.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("dtcalc check: warning: no timestep to recommend")


def test_quiet_never_silences_a_verdict_that_is_numerical_noise(dtcalc):
    run = dtcalc("-q", "verify", *HERTZ, "--dt", "1", "-f", "json")
    assert run.exit_code == 1 and "above the stability limit" in run.stderr


@pytest.mark.parametrize(("command", "metavar"), [("check", "DECK"), ("batch", "FILE")])
@pytest.mark.parametrize(
    ("path", "reason"), [("/nowhere/at/all.in", "No such file or directory"), ("/", "Is a directory")]
)
def test_a_file_that_cannot_be_read_has_one_wording(dtcalc, command, metavar, path, reason):
    run = dtcalc(command, path)
    assert run.exit_code == 2 and run.stdout == ""
    assert run.stderr == f"dtcalc {command}: error: Invalid value for '{metavar}|-': cannot read {path}: {reason}\n"


def liggghts_hertz_time_by_hand(radius, density, youngs, poisson, vmax):
    """fix check/timestep/gran's Hertz time (LIGGGHTS' docs): 2.87·(m²/(r_eff·Y_eff²·v))^0.2, for two equal
    spheres: m the particle's mass, r_eff = R/2, Y_eff = E/(2(1 − ν²)), v = 2·v_max."""
    mass = 4 / 3 * math.pi * radius**3 * density
    return 2.87 * (mass**2 / (radius / 2 * (youngs / (2 * (1 - poisson**2))) ** 2 * 2 * vmax)) ** 0.2


def parse_liggghts(text):
    timestep, fix = text.splitlines()
    words = fix.split("#")[0].split()
    assert words[0] == "fix" and words[2:5] == ["all", "check/timestep/gran", "1000"] and words[7] == "vmax", fix
    return float(timestep.split()[1]), float(words[5]), float(words[6]), float(words[8])


def test_liggghts_format_guards_the_recommended_step_with_its_own_fractions(dtcalc):
    args = ["hertz", *GLASS, "-v", "1", "-q"]
    text = dtcalc(*args, "-f", "liggghts").stdout
    assert text.splitlines()[0] + "\n" == dtcalc(*args, "-f", "lammps").stdout
    dt, fraction_r, fraction_h, vmax = parse_liggghts(text)
    assert vmax == 0.5  # each of two particles meeting at 1 m/s
    hertz_time = liggghts_hertz_time_by_hand(1e-3, 2500, 70e9, 0.22, 0.5)
    for fraction, time in ((fraction_r, GLASS_RAYLEIGH), (fraction_h, hertz_time)):
        assert dt / time <= fraction < dt / time * 1.01  # rounded up at three digits: the step itself passes


def test_liggghts_format_of_solve_is_capped_at_the_rayleigh_fraction(dtcalc):
    text = dtcalc("solve", "hertz", *GLASS, "-v", "1", "--onset-phases", "4", "-f", "liggghts", "-q").stdout
    dt, fraction_r, _, _ = parse_liggghts(text)
    assert fraction_r == 0.4 and dt == pytest.approx(0.4 * GLASS_RAYLEIGH, rel=1e-12)


@pytest.mark.parametrize(
    "args",
    [
        ["verify", *HERTZ, "--dt", "1"],  # unstable: no restitution, no verdict on the prediction
        ["solve", *HERTZ, "--error", "0.001", "--onset-phases", "4"],  # no step within the target
        ["solve", *HERTZ, "--onset-phases", "1", "--c-max", "0.002"],  # no step above it exceeded
    ],
)
def test_tables_at_80_columns_have_no_filler_lines_of_dashes(dtcalc, monkeypatch, args):
    monkeypatch.setenv("COLUMNS", "80")
    table = dtcalc(*args, "-q").stdout
    rows = [[cell.strip() for cell in line.split("│")[1:-1]] for line in table.splitlines() if line.startswith("│")]
    assert len(rows) > 10
    assert not [row for row in rows if "—" in row], table


def test_check_liggghts_format_guards_the_recommended_step_at_the_decks_particles_own_fractions(dtcalc):
    # bed_si.liggghts: one class of glass beads (R 1.5 mm, ρ 2500, E 63 GPa, ν 0.24) on a wall of type 2; LIGGGHTS'
    # fix takes each particle's own Rayleigh time and its Hertz time against itself, never the wall's
    args = ["check", str(DECKS / "bed_si.liggghts"), "--no-friction", "--velocity", "1", "-q"]
    text = dtcalc(*args, "-f", "liggghts").stdout
    assert text.splitlines()[0] + "\n" == dtcalc(*args, "-f", "lammps").stdout
    assert "governed by" in text.splitlines()[0] or "limit" in text.splitlines()[0]
    dt, fraction_r, fraction_h, vmax = parse_liggghts(text)
    assert dt == float(dtcalc(*args, "-f", "value").stdout)
    assert vmax == 0.5
    rayleigh = rayleigh_time_by_hand(1.5e-3, 2500, 63e9, 0.24)
    hertz_time = liggghts_hertz_time_by_hand(1.5e-3, 2500, 63e9, 0.24, 0.5)
    for fraction, time in ((fraction_r, rayleigh), (fraction_h, hertz_time)):
        assert dt / time <= fraction < dt / time * 1.01


def test_check_help_gives_an_lj_decks_units_wherever_it_gives_si_ones(dtcalc, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    text = " ".join(dtcalc("check", "--help").stdout.split())
    assert "(m/s; an lj deck's in σ/τ)" in text
    assert "(in s; an lj deck's in τ)" in text
    assert "every time and step in τ, lengths in σ" in text
    assert "seconds" not in text  # every time the help names carries its lj unit beside it


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("region spare block 0 1 0 1", "region spare block: XLO XHI YLO YHI ZLO ZHI expected (6 values), found 4"),
        ("region spare block 0 1 0 1 units box", "region spare block: XLO XHI YLO YHI ZLO ZHI expected (6 values), "
         "found 4: 0 1 0 1"),  # a keyword where the style's numbers should be
        ("region spare sphere 0 0 0", "region spare sphere: X Y Z RADIUS expected (4 values), found 3: 0 0 0"),
        ("region spare cylinder z 0 0 0.01", "region spare cylinder: DIM C1 C2 RADIUS LO HI expected (6 values)"),
        ("region spare cone z 0 0 1 2 0", "region spare cone: DIM C1 C2 RADLO RADHI LO HI expected (7 values)"),
        ("region spare plane 0 0 0 0 0", "region spare plane: PX PY PZ NX NY NZ expected (6 values)"),
        ("region spare union 2 a", "region spare union: N REG-ID1 … REG-IDN expected"),
        ("region spare intersect", "region spare intersect: N REG-ID1 … REG-IDN expected"),
    ],
)
def test_a_region_line_cut_short_is_refused_where_it_stands_as_the_engines_refuse_it(dtcalc, tmp_path, line, message):
    # LAMMPS: "Illegal region command" (src/region.cpp); LIGGGHTS 3.8 reads past the line's end: no region the deck
    # defines is a region the engine runs, even one nothing reads later
    lines = (DECKS / "drop.lammps").read_text().splitlines()
    at = next(k for k, text in enumerate(lines) if text.startswith("create_box")) + 1
    deck = tmp_path / "in.cut"
    deck.write_text("\n".join([*lines[:at], line, *lines[at:]]) + "\n")
    run = dtcalc("check", str(deck), "--no-friction", "-q")
    assert run.exit_code == 2 and run.stdout == ""
    assert run.stderr.startswith(f"dtcalc check: error: {deck}:{at + 1}: ")
    assert run.stderr.count("\n") == 1 and message in run.stderr, run.stderr


@pytest.mark.parametrize("workers", ["1", "2"])
def test_a_checks_progress_moves_with_its_rounds_from_an_estimate_of_its_lane_steps(monkeypatch, workers):
    # bed_si.liggghts: a check of 2–3 s (references, judgement, friction scan, re-check, rounds of engine calls,
    # with 2 workers some of them run in a worker); the bar once sat at 0 and jumped to 1 at the end
    from dtcalc.check import check_deck
    from dtcalc.decks import deck_text, read_deck
    from dtcalc.studies.settings import LANE_STEPS_PER_SECOND

    monkeypatch.setenv("DTCALC_WORKERS", workers)
    path = DECKS / "bed_si.liggghts"
    calls = []
    check_deck(read_deck(deck_text(path.read_bytes(), str(path)), str(path)),
               progress=lambda fraction, total: calls.append((fraction, total)))  # fmt: skip
    fractions = [f for f, _ in calls]
    assert fractions[0] == 0.0 and fractions[-1] == 1.0
    assert all(b >= a for a, b in itertools.pairwise(fractions)), fractions
    assert len({f for f in fractions if 0.0 < f < 1.0}) >= 10, fractions
    assert max(b - a for a, b in itertools.pairwise(fractions)) <= 0.35, fractions
    (total,) = {t for _, t in calls}  # one estimate, up front
    assert total > LANE_STEPS_PER_SECOND  # estimated over a second: the command line shows the bar


def test_a_meter_never_goes_back_and_waits_below_one_where_its_estimate_was_short():
    from dtcalc.sim.steps import Meter

    told = []
    meter = Meter(lambda fraction, total: told.append((fraction, total)), 100.0)
    part = meter.part(2.0)  # an engine call of 30 lane steps, each worth 2
    for fraction in (0.0, 0.5, 0.5, 1.0):
        part(fraction, 30.0)
    meter.add(10.0)
    meter.add(500.0)  # more than estimated
    meter.finish()
    assert told == [(0.0, 100.0), (0.3, 100.0), (0.6, 100.0), (0.7, 100.0), (Meter.WAIT_AT, 100.0), (1.0, 100.0)]


SOFT_GRAZING = ["oblique", "hertz", "--radius", "1cm", "--youngs", "50MPa", "-v", "3", "--friction", "0.5", "-q"]


@pytest.mark.slow
def test_oblique_says_why_e_n_is_negative_at_grazing_angles_where_the_table_has_one(dtcalc, monkeypatch):
    # soft 1 cm balls at 3 m/s: a long sliding contact, the line of centres turns; at 80 and 85° the rebound along
    # the first normal still points inwards (e_n < 0), at 10° it does not
    monkeypatch.setenv("COLUMNS", "200")
    args = [*SOFT_GRAZING, "--angles", "10,80,85"]
    rows = json.loads(dtcalc(*args, "-f", "json").stdout)["angles"]
    assert [r["normal_restitution"] < 0 for r in rows] == [False, True, True]
    text = " ".join(dtcalc(*args).stdout.split())
    assert text.count("e_n < 0") == 1
    note = text[text.index("e_n < 0 at 80, 85°: no energy gained.") :]
    assert "line of centres turns" in note
    assert "e_n < 0" not in dtcalc(*SOFT_GRAZING, "--angles", "10,45").stdout


@pytest.mark.slow
def test_oblique_says_why_onsets_spread_only_where_the_worst_is_over_twice_their_mean(dtcalc, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    steel = ["oblique", "hertz", "--radius", "3cm", "--velocity", "0.5", "--friction", "0.3", "--dt", "34.4us", "-q"]
    many = [*steel, "--angles", "0,20,85", "--onset-phases", "16"]
    rows = json.loads(dtcalc(*many, "-f", "json").stdout)["angles"]
    assert len(rows) == 3
    text = " ".join(dtcalc(*many).stdout.split())
    # which angles spread, from verify's own worst and mean over the same 16 onsets: the mean of max(α, ε) over the
    # onsets lies between the larger of their means and their sum
    spreads = []
    for angle in (0, 20, 85):
        v = json.loads(dtcalc("verify", *steel[1:], "--angle", str(angle), "--onset-phases", "16", "-i", "verlet",
                              "-f", "json").stdout)  # fmt: skip
        worst = max(v["alpha_sim"], v.get("rebound_error") or 0.0)  # (head on, ε = α: verify gives α alone)
        means = (v["alpha_sim_mean"], v.get("rebound_error_mean") or 0.0)
        assert worst > 2 * sum(means) or worst <= 2 * max(means)  # (no angle on the edge)
        if worst > 2 * sum(means):
            spreads.append(angle)
    assert spreads == [0, 85]
    assert text.count("onsets (the table's)") == 1
    note = text[text.index("At 0, 85° the worst of the 16 onsets (the table's) is over 2 × their mean: ") :]
    assert "first touch falls" in note and "tangential spring" in note
    assert "onsets (the table's)" not in dtcalc(*steel, "--angles", "0,20,85").stdout  # one onset: nothing spreads
