"""batch: a CSV of particle classes → steps (dtcalc/studies/batch.py)."""

import csv
import io
import json

import numpy as np
import pytest
from conftest import PAPER_HERTZ_DT, options

from dtcalc.studies.batch import BadInputFile, BatchResult, compute, read_classes

CLASSES = """radius,velocity,density,youngs,poisson,restitution,model
0.03,0.5,8000,210e9,0.3,0.75,hertz
5cm,5,7.8g/cm3,200GPa,0.29,0.6,linear
0.01,2,2500,70e9,0.22,0.9,hertz
0.2,10m/s,8000,210e9,0.3,0.75,hertz
"""


MATERIAL = ("radius", "velocity", "density", "youngs", "poisson", "restitution")
STEPS = ["contact_time", "dt", "c_dt", "dt_paper", "alpha_sim", "dt_recommended", "limit"]
# The paper's case (Table 1, R = 3 cm): its Rayleigh time (eq 12, 32.048 µs) and velocity Verlet's 5 % step
# (34.4 µs, 1.07 T_R), which the paper's headline numbers and the solve study record
PAPER_RAYLEIGH_TIME = 32.048e-6
PAPER_VERLET_DT = 34.4e-6


def single(dtcalc, command, row, *extra):
    """The single command's JSON for one row of the table."""
    run = dtcalc(*command, row["model"], *options(**{k: row[k] for k in MATERIAL}), *extra, "--format", "json")
    assert run.exit_code in ((0, 1) if command == ["verify"] else (0,)), run.stderr  # verify: 1 is a verdict
    return json.loads(run.stdout)


def batch_rows(dtcalc, *args):
    run = dtcalc("batch", *args)
    assert run.exit_code == 0, run.stderr
    return list(csv.DictReader(io.StringIO(run.stdout)))


@pytest.mark.slow
def test_every_row_equals_the_single_commands(dtcalc, tmp_path):
    """The paper's step is hertz's/linear's; the accuracy step, its C_ΔT, α and the recommended step are
    solve's for the same row, to the digit: row 4 shares row 1's solve (same model and restitution)."""
    path = tmp_path / "classes.csv"
    path.write_text(CLASSES)
    run = dtcalc("batch", str(path))
    assert run.exit_code == 0
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert list(rows[0]) == [*MATERIAL, "model", *STEPS]
    records = json.loads(dtcalc("batch", str(path), "-f", "json").stdout)
    recommended = []
    for row, record in zip(rows, records, strict=True):
        paper = single(dtcalc, [], row)
        assert float(row["dt_paper"]) == paper["dt"]
        assert float(row["contact_time"]) == paper["contact_time"]
        solved = single(dtcalc, ["solve"], row, "--integrator", "verlet")
        for key in ("dt", "c_dt", "dt_recommended"):
            assert float(row[key]) == solved[key], key
        assert row["limit"] == solved["limit"]
        for key in ("dt", "dt_exceeds", "c_dt", "steps_per_contact", "ratio_to_paper", "rayleigh_time",
                    "rayleigh_fraction", "dt_recommended", "limit", "rayleigh_limit", "onset_phases"):  # fmt: skip
            assert record[key] == solved[key], key
        # α is the shared solve's (the same dimensionless collision, to its rounding), and the stability limit
        # is computed for all rows at once (numpy's arrays round a last digit apart from its scalars)
        for key in ("alpha_sim", "alpha_sim_exceeds", "stability_limit", "stability_fraction"):
            assert record[key] == pytest.approx(solved[key], rel=1e-12), key
        recommended.append(solved["dt_recommended"])
    # the governing row is the smallest recommended step, and the summary names its line
    smallest = min(recommended)
    line = recommended.index(smallest) + 2
    assert f"at line {line}: " in run.stderr
    assert f"dt_recommended = {smallest!r} s" in run.stderr
    # input numbers are written in SI, whatever unit the input used
    assert rows[0]["radius"] == "0.03" and rows[1]["radius"] == "0.05" and rows[1]["density"] == "7800.0"
    assert rows[1]["youngs"] == "200000000000.0" and rows[3]["velocity"] == "10.0"


@pytest.mark.parametrize(("integrator", "phases"), [("verlet", "3"), ("euler", "2"), ("symplectic-euler", "1")])
def test_the_step_is_solves_for_every_integrator(dtcalc, tmp_path, integrator, phases):
    path = tmp_path / "classes.csv"
    path.write_text(CLASSES)
    rows = batch_rows(dtcalc, str(path), "--integrator", integrator, "--onset-phases", phases, "--wall", "rigid")
    for row in rows:
        args = ["--integrator", integrator, "--onset-phases", phases]
        solved = single(dtcalc, ["solve"], row, *args)
        assert float(row["dt"]) == solved["dt"]
        against = single(dtcalc, ["solve"], row, *args, "--wall")
        assert float(row["dt_wall"]) == against["dt"]
        assert float(row["dt_recommended_wall"]) == pytest.approx(against["dt_recommended"], rel=1e-13)
        assert row["limit_wall"] == against["limit"]


def test_the_papers_case_for_verlet_and_for_euler(dtcalc, tmp_path):
    path = tmp_path / "steel.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    (verlet,) = batch_rows(dtcalc, str(path))  # the default integrator: velocity Verlet, as solve's
    assert round(float(verlet["dt"]), 7) == PAPER_VERLET_DT
    assert float(verlet["dt_paper"]) == PAPER_HERTZ_DT
    # explicit Euler errs 6.4 % at the paper's own 5 % step: its 5 % step lies below the paper's
    (euler,) = batch_rows(dtcalc, str(path), "-i", "euler")
    assert 0.5 * PAPER_HERTZ_DT < float(euler["dt"]) < PAPER_HERTZ_DT


def test_an_accuracy_step_above_the_rayleigh_cap_is_capped(dtcalc, tmp_path):
    path = tmp_path / "steel.csv"
    path.write_text("radius,velocity,model\n0.03,0.5,hertz\n0.03,0.5,linear\n")
    run = dtcalc("batch", str(path), "-f", "json")
    hertz, linear = json.loads(run.stdout)
    assert float(hertz["dt"]) > 0.4 * PAPER_RAYLEIGH_TIME  # Verlet's 5 % step: 1.07 T_R
    assert hertz["dt_recommended"] == pytest.approx(0.4 * PAPER_RAYLEIGH_TIME, rel=2e-5)
    assert hertz["limit"] == "rayleigh"
    assert linear["dt"] < 0.4 * PAPER_RAYLEIGH_TIME and linear["dt_recommended"] == linear["dt"]
    assert linear["limit"] == "accuracy"
    assert "the accuracy step of 1 row (first at line 2) is above 0.4 × the Rayleigh time" in run.stderr
    capped = json.loads(dtcalc("batch", str(path), "-f", "json", "--rayleigh-limit", "0.2").stdout)[0]
    assert capped["dt_recommended"] == pytest.approx(0.2 * PAPER_RAYLEIGH_TIME, rel=2e-5)
    assert capped["rayleigh_limit"] == 0.2


def test_no_rayleigh_cap_is_a_warning_quiet_does_not_silence(dtcalc, tmp_path):
    path = tmp_path / "steel.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    run = dtcalc("batch", str(path), "-f", "json", "--rayleigh-limit", "none", "-q")
    (row,) = json.loads(run.stdout)
    assert row["dt_recommended"] == row["dt"] and row["limit"] == "accuracy" and row["rayleigh_limit"] is None
    assert "--rayleigh-limit none" in run.stderr and "above 0.4 × the Rayleigh time" in run.stderr


def test_json_is_one_object_per_class_with_solves_keys(dtcalc, tmp_path):
    path = tmp_path / "classes.csv"
    path.write_text(CLASSES)
    data = json.loads(dtcalc("batch", str(path), "-f", "json", "--onset-phases", "2").stdout)
    rows = batch_rows(dtcalc, str(path), "--onset-phases", "2")
    assert [d["line"] for d in data] == [2, 3, 4, 5]
    assert [d["model"] for d in data] == ["hertz", "linear", "hertz", "hertz"]
    for d, row in zip(data, rows, strict=True):
        assert d["onset_phases"] == 2 and d["integrator"] == "verlet" and d["error"] == 5.0
        assert d["equation"] == ("eq 22" if d["model"] == "linear" else "eq 23")
        for key in STEPS:
            assert str(d[key]) == row[key] if key == "limit" else d[key] == float(row[key])
        assert d["ratio_to_paper"] == pytest.approx(d["dt"] / d["dt_paper"], rel=1e-15)
        assert d["dt_exceeds"] > d["dt"] and d["alpha_sim_exceeds"] > 5.0 >= d["alpha_sim"]


def test_the_table_shows_every_class(dtcalc, tmp_path):
    path = tmp_path / "classes.csv"
    path.write_text(CLASSES)
    run = dtcalc("batch", str(path), "-f", "table", "--onset-phases", "1")
    assert run.exit_code == 0
    assert "for verlet" in run.stdout and "Δt [verlet]" in run.stdout
    assert sum(line.startswith("│") for line in run.stdout.splitlines()) == 4
    assert "rayleigh" in run.stdout and "accuracy" in run.stdout
    assert max(len(line) for line in run.stdout.splitlines()) <= 80


@pytest.mark.parametrize("fmt", ["json", "table"])
def test_other_formats_are_written_whole_to_output(dtcalc, tmp_path, fmt):
    path = tmp_path / "classes.csv"
    path.write_text(CLASSES)
    out = tmp_path / f"steps.{fmt}"
    run = dtcalc("batch", str(path), "-f", fmt, "-o", str(out), "--onset-phases", "1")
    assert run.exit_code == 0 and run.stdout == ""
    shown = dtcalc("batch", str(path), "-f", fmt, "--onset-phases", "1").stdout
    assert out.read_text() == shown


def test_defaults_and_model_option(dtcalc, tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    (hertz,) = batch_rows(dtcalc, str(path), "--onset-phases", "1")
    assert float(hertz["dt_paper"]) == PAPER_HERTZ_DT
    (linear,) = batch_rows(dtcalc, str(path), "--model", "linear", "--onset-phases", "1")
    assert float(linear["dt_paper"]) == pytest.approx(0.20486e-6, abs=5e-12)


def test_stdin(dtcalc, monkeypatch):
    monkeypatch.setattr("sys.stdin", io.StringIO("radius,velocity\n0.03,0.5\n0.06,0.5\n"))
    run = dtcalc("batch", "-", "--onset-phases", "1")
    assert run.exit_code == 0
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    for key in ("dt_paper", "dt", "dt_recommended"):  # Δt ∝ R at a fixed material and speed, both steps
        assert float(rows[1][key]) == pytest.approx(2 * float(rows[0][key]), rel=1e-12)
    assert "line 2" in run.stderr


def test_quoted_fields(dtcalc, tmp_path):
    path = tmp_path / "q.csv"
    path.write_text('radius,velocity\n"3cm","0.5"\n')
    (row,) = batch_rows(dtcalc, str(path), "--onset-phases", "1")
    assert float(row["dt_paper"]) == PAPER_HERTZ_DT


NOTED = "radius,velocity,density\n1mm,20,7.8\n0.03,0.5,8000\n"  # a radius, a speed, a density to warn of


def test_stdout_holds_the_result_alone_and_stderr_comes_after(dtcalc, tmp_path):
    """The notes (outside the paper's range, a forgotten unit, the Rayleigh cap) and the summary go to stderr,
    after stdout is complete: with click's runner, which records both streams as they interleave, what a
    terminal shows is the CSV first, then stderr."""
    from click.testing import CliRunner

    from dtcalc.cli import cli
    from dtcalc.cli.console import reset

    path = tmp_path / "noted.csv"
    path.write_text(NOTED)
    for fmt in ("csv", "json", "table"):
        reset()
        result = CliRunner().invoke(cli, ["batch", str(path), "-f", fmt, "--onset-phases", "1"])
        assert result.exit_code == 0, result.output
        assert "warning" not in result.stdout and "dtcalc batch:" not in result.stdout
        assert result.stderr.count("warning:") >= 3 and "the smallest recommended step" in result.stderr
        assert result.output == result.stdout + result.stderr  # not interleaved
        if fmt == "csv":
            assert len(list(csv.DictReader(io.StringIO(result.stdout)))) == 2
        elif fmt == "json":
            assert len(json.loads(result.stdout)) == 2


def test_a_script_reading_csv_gets_only_csv(tmp_path):
    import subprocess
    import sys

    path = tmp_path / "noted.csv"
    path.write_text(NOTED)
    command = [sys.executable, "-m", "dtcalc", "batch", str(path), "--onset-phases", "1"]
    apart = subprocess.run(command, capture_output=True, text=True, check=False)
    assert apart.returncode == 0, apart.stderr
    rows = list(csv.DictReader(io.StringIO(apart.stdout)))
    assert len(rows) == 2 and all(set(row.values()) - {None} for row in rows)
    assert "warning" not in apart.stdout and apart.stderr.count("dtcalc batch: warning:") >= 3
    together = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=False)
    assert together.stdout == apart.stdout + apart.stderr  # one pipe: the CSV whole, then stderr


def test_verify_simulates_each_rows_own_collision(dtcalc, tmp_path):
    """alpha_verified, each row's own collision at its step, is the shared solve's α (the sharing holds), and
    verify's for that row and step."""
    path = tmp_path / "v.csv"
    path.write_text(CLASSES)
    rows = batch_rows(dtcalc, str(path), "--verify", "--onset-phases", "4")
    for row in rows:
        assert float(row["alpha_verified"]) == pytest.approx(float(row["alpha_sim"]), rel=1e-9)
        assert float(row["alpha_verified"]) <= 5.0
    one = single(dtcalc, ["verify"], rows[3], "--dt", rows[3]["dt"], "--onset-phases", "4", "-i", "verlet")
    assert float(rows[3]["alpha_verified"]) == pytest.approx(one["alpha_sim"], rel=1e-9)


def test_a_class_without_a_step_is_empty_and_exit_1(dtcalc, tmp_path):
    path = tmp_path / "strict.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    run = dtcalc("batch", str(path), "--error", "0.001", "-i", "euler", "--onset-phases", "1", "-q")
    assert run.exit_code == 1
    (row,) = csv.DictReader(io.StringIO(run.stdout))
    assert row["dt"] == "" and row["dt_recommended"] == "" and row["limit"] == ""
    assert float(row["dt_paper"]) > 0
    assert "no step for 1 row (first at line 2)" in run.stderr


BAD = [
    ("radius,velocity,colour\n0.03,0.5,red\n", 1, "unknown column 'colour'"),
    ("radius\n0.03\n", 1, "required column 'velocity'"),
    ("radius,velocity,radius\n1,1,1\n", 1, "twice"),
    ("radius,velocity\n0.03,0.5\n0.03\n", 3, "expected 2 fields"),
    ("radius,velocity\n0.03,0.5\n\n0.03\n", 4, "expected 2 fields"),  # a blank line is skipped, not counted away
    ("radius,velocity\n0.03,0.5\n-1,0.5\n", 3, "radius: -1 is not allowed; it must be > 0 m"),
    ("radius,velocity\n0.03,abc\n", 2, "velocity: 'abc'"),
    ("radius,velocity\n0.03,nan\n", 2, "velocity"),
    ("radius,velocity\n3furlong,0.5\n", 2, "unknown unit 'furlong'"),
    ("radius,velocity,poisson\n0.03,0.5,0.6\n", 2, "poisson: 0.6 is not allowed; it must be in (-1, 0.5]"),
    ("radius,velocity,restitution\n0.03,0.5,0\n", 2, "restitution"),
    ("radius,velocity,model\n0.03,0.5,dem\n", 2, "model: 'dem'"),
    ("", 1, "empty"),
    ("radius,velocity\n", 2, "no particle classes"),
]


@pytest.mark.parametrize(("text", "line", "message"), BAD)
def test_malformed_input(dtcalc, tmp_path, text, line, message):
    with pytest.raises(BadInputFile) as info:
        read_classes(text)
    assert info.value.line == line
    assert message in str(info.value)
    path = tmp_path / "bad.csv"
    path.write_text(text)
    out = tmp_path / "out.csv"
    run = dtcalc("batch", str(path), "--output", str(out))
    assert run.exit_code == 2
    assert run.stderr.startswith(f"dtcalc batch: error: {path}:{line}: ")
    assert run.stderr.count("\n") == 1
    assert not out.exists()


def test_bad_row_deep_in_a_large_file_writes_nothing(dtcalc, tmp_path):
    rng = np.random.default_rng(7)
    lines = ["radius,velocity,model"]
    for r, v in zip(rng.uniform(0.01, 0.1, 19_999).tolist(), rng.uniform(0.5, 10, 19_999).tolist(), strict=True):
        lines.append(f"{r!r},{v!r},hertz")
    lines[9_001] = "0.05,-3,hertz"  # line 9,002 of the file (the header is line 1)
    path = tmp_path / "big.csv"
    path.write_text("\n".join(lines) + "\n")
    out = tmp_path / "steps.csv"
    run = dtcalc("batch", str(path), "--output", str(out))
    assert run.exit_code == 2
    assert f"{path}:9002: velocity: -3 is not allowed" in run.stderr
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [path]


def test_interrupted_write_leaves_no_partial_file(dtcalc, tmp_path, monkeypatch):
    path = tmp_path / "c.csv"
    path.write_text("radius,velocity\n" + "0.03,0.5\n" * 200_000)
    out = tmp_path / "steps.csv"
    real = BatchResult.write_csv

    def interrupted(self, handle, chunk=65536):
        real(self, _Interrupting(handle), chunk)

    monkeypatch.setattr(BatchResult, "write_csv", interrupted)
    run = dtcalc("batch", str(path), "--output", str(out))
    assert run.exit_code == 130
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.csv"]


def test_existing_output_survives_a_failed_run(dtcalc, tmp_path):
    out = tmp_path / "steps.csv"
    out.write_text("precious\n")
    path = tmp_path / "bad.csv"
    path.write_text("radius,velocity\n0.03,0\n")
    assert dtcalc("batch", str(path), "--output", str(out)).exit_code == 2
    assert out.read_text() == "precious\n"


class _Interrupting:
    """A file that takes two writes, then raises KeyboardInterrupt (Ctrl-C mid-write)."""

    def __init__(self, handle):
        self.handle, self.writes = handle, 0

    def write(self, text):
        self.writes += 1
        if self.writes > 2:
            raise KeyboardInterrupt
        return self.handle.write(text)


def test_compute_arrays_match_the_api():
    from dtcalc import Body, Pair, hertz_step, linear_step

    classes = read_classes(CLASSES)
    result = compute(classes, onset_phases=1)
    assert result.dt_paper[0] == hertz_step(Pair(Body(0.03)), velocity=0.5).dt
    assert result.dt_paper[1] == linear_step(Pair(Body(0.05, 7800, 200e9, 0.29)), restitution=0.6).dt
    assert result.governing == int(np.argmin(result.dt_recommended))


def test_forked_formatting_writes_the_same_bytes(monkeypatch):
    import dtcalc.studies.batch as batch

    rng = np.random.default_rng(3)
    text = "radius,velocity,model\n" + "".join(
        f"{r!r},{v!r},{m}\n"
        for r, v, m in zip(
            rng.uniform(0.01, 0.1, 5000).tolist(),
            rng.uniform(0.5, 10, 5000).tolist(),
            rng.choice(["hertz", "linear"], 5000).tolist(),
            strict=True,
        )
    )
    result = compute(read_classes(text), onset_phases=1)
    serial = io.BytesIO()
    result.write_csv(serial, chunk=700)
    monkeypatch.setattr(batch, "PARALLEL_ROWS", 10)
    forked = io.BytesIO()
    result.write_csv(forked, chunk=700)
    assert forked.getvalue() == serial.getvalue()
    assert serial.getvalue().count(b"\n") == 5001


def test_byte_order_mark_case_and_blank_lines(dtcalc, tmp_path):
    path = tmp_path / "excel.csv"
    path.write_bytes("\ufeffRadius, Velocity ,MODEL\r\n\r\n0.03,0.5,Hertz\r\n\r\n0.06,0.5,hertz\r\n".encode())
    run = dtcalc("batch", str(path), "--onset-phases", "1")
    assert run.exit_code == 0, run.stderr
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert list(rows[0])[:3] == ["radius", "velocity", "model"]
    assert float(rows[0]["dt_paper"]) == PAPER_HERTZ_DT
    assert len(rows) == 2
    assert "at line 3: " in run.stderr  # line numbers count the blank lines: the governing row is line 3


def test_one_class_is_one_class(dtcalc, tmp_path):
    path = tmp_path / "one.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    assert "dtcalc batch: 1 class; " in dtcalc("batch", str(path)).stderr


def test_the_single_commands_range_warnings(dtcalc, tmp_path):
    path = tmp_path / "small.csv"
    path.write_text("radius,velocity\n0.03,0.5\n1mm,0.5\n2mm,20\n")
    run = dtcalc("batch", str(path))
    assert "radius is outside the range the paper studied (0.03–1 m) in 2 rows (first at line 3)" in run.stderr
    assert "velocity is outside the range the paper studied (0.5–10 m/s) in 1 row (first at line 4)" in run.stderr
    assert "warning" not in dtcalc("batch", str(path), "--quiet").stderr


@pytest.mark.parametrize("wall", ["rigid", "same"])
def test_wall_adds_each_class_against_a_wall(dtcalc, tmp_path, wall):
    # glass beads: against a rigid steel-like wall the step is 13 % below the pair's
    path = tmp_path / "glass.csv"
    path.write_text("radius,velocity,density,youngs,poisson\n0.03,0.5,2500,70GPa,0.22\n")
    run = dtcalc("batch", str(path), "--wall", wall, "--rayleigh-limit", "none", "--onset-phases", "2", "-q")
    (row,) = csv.DictReader(io.StringIO(run.stdout))
    flags = ["--wall"] if wall == "rigid" else ["--wall", "--youngs-b", "70GPa", "--poisson-b", "0.22"]
    glass = options(radius=0.03, velocity=0.5, density=2500, youngs="70GPa", poisson=0.22)
    paper = json.loads(dtcalc("hertz", *glass, *flags, "-f", "json").stdout)
    assert float(row["dt_paper_wall"]) == paper["dt"]
    assert float(row["contact_time_wall"]) == paper["contact_time"]
    solved = json.loads(dtcalc("solve", "hertz", *glass, *flags, "--onset-phases", "2", "-f", "json").stdout)
    assert float(row["dt_wall"]) == solved["dt"]
    if wall == "rigid":
        assert float(row["dt_wall"]) / float(row["dt"]) == pytest.approx(0.87, abs=0.005)
        assert "against the wall" in run.stderr  # uncapped, the wall's smaller step governs
        assert f"dt_recommended = {float(row['dt_recommended_wall'])!r} s" in run.stderr


@pytest.mark.slow  # (the longest of the quick round)
def test_a_closed_pipe_is_not_a_failed_run(tmp_path):
    import subprocess
    import sys

    path = tmp_path / "many.csv"
    path.write_text("radius,velocity\n" + "0.03,0.5\n" * 300_000)
    proc = subprocess.run(
        f"{sys.executable} -m dtcalc batch {path} | head -1; exit ${{PIPESTATUS[0]}}",
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("radius,velocity,contact_time,dt,c_dt")
    assert "dtcalc batch: 300,000 classes; the smallest recommended step is" in proc.stderr  # the summary is not lost
    assert "Traceback" not in proc.stderr and "Exception" not in proc.stderr


def test_batch_solves_for_solves_default_integrator(dtcalc):
    from dtcalc.cli.batch import BATCH_INTEGRATOR
    from dtcalc.studies import SOLVE_INTEGRATOR

    assert BATCH_INTEGRATOR == SOLVE_INTEGRATOR == "verlet"
    assert "[default: verlet]" in dtcalc("batch", "--help").stdout


def test_a_rows_step_does_not_depend_on_which_row_its_group_is_solved_on(dtcalc, tmp_path):
    lines = CLASSES.splitlines()
    forward, backward = tmp_path / "forward.csv", tmp_path / "backward.csv"
    forward.write_text(CLASSES)
    backward.write_text("\n".join([lines[0], *reversed(lines[1:])]) + "\n")
    ahead = batch_rows(dtcalc, str(forward), "--onset-phases", "2")
    behind = batch_rows(dtcalc, str(backward), "--onset-phases", "2")
    for one, other in zip(ahead, reversed(behind), strict=True):
        # α is the solved-on row's (the same collision to rounding); the steps are each row's own, exactly
        assert float(one.pop("alpha_sim")) == pytest.approx(float(other.pop("alpha_sim")), rel=1e-12)
        assert one == other


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("--rayleigh-limit", "0", "--rayleigh-limit"),
        ("--rayleigh-limit", "tight", "'tight' is not a number or 'none'"),
        ("--onset-phases", "0", "--onset-phases"),
        ("--integrator", "rk4", "--integrator"),
        ("--format", "xml", "--format"),
    ],
)
def test_bad_options_are_one_line_and_exit_2(dtcalc, tmp_path, option, value, message):
    path = tmp_path / "c.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    run = dtcalc("batch", str(path), option, value)
    assert run.exit_code == 2 and run.stdout == ""
    assert run.stderr.startswith("dtcalc batch: error: ") and run.stderr.count("\n") == 1
    assert message in run.stderr
