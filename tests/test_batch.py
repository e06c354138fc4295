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


def single(dtcalc, command, row):
    """The single command's JSON for one row of the table."""
    run = dtcalc(*command, row["model"], *options(**{k: row[k] for k in MATERIAL}, format="json"))
    assert run.exit_code in ((0, 1) if command == ["verify"] else (0,)), run.stderr  # verify: 1 is a verdict
    return json.loads(run.stdout)


def test_every_row_equals_the_single_command(dtcalc, tmp_path):
    path = tmp_path / "classes.csv"
    path.write_text(CLASSES)
    run = dtcalc("batch", str(path))
    assert run.exit_code == 0
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert list(rows[0]) == [
        "radius",
        "velocity",
        "density",
        "youngs",
        "poisson",
        "restitution",
        "model",
        "contact_time",
        "dt",
        "c_dt",
    ]
    singles = []
    for row in rows:
        one = single(dtcalc, [], row)
        assert float(row["dt"]) == one["dt"]
        assert float(row["contact_time"]) == one["contact_time"]
        assert float(row["c_dt"]) == one["c_dt"]
        singles.append(one["dt"])
    # the minimum equals the smallest single-command result, and the summary names its line
    smallest = min(singles)
    line = singles.index(smallest) + 2
    assert f"line {line}: " in run.stderr
    assert f"dt = {smallest!r} s" in run.stderr
    # input numbers are written in SI, whatever unit the input used
    assert rows[0]["radius"] == "0.03" and rows[1]["radius"] == "0.05" and rows[1]["density"] == "7800.0"
    assert rows[1]["youngs"] == "200000000000.0" and rows[3]["velocity"] == "10.0"


def test_defaults_and_model_option(dtcalc, tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    hertz = next(csv.DictReader(io.StringIO(dtcalc("batch", str(path)).stdout)))
    assert float(hertz["dt"]) == PAPER_HERTZ_DT
    linear = next(csv.DictReader(io.StringIO(dtcalc("batch", str(path), "--model", "linear").stdout)))
    assert float(linear["dt"]) == pytest.approx(0.20486e-6, abs=5e-12)


def test_stdin(dtcalc, monkeypatch):
    monkeypatch.setattr("sys.stdin", io.StringIO("radius,velocity\n0.03,0.5\n0.06,0.5\n"))
    run = dtcalc("batch", "-")
    assert run.exit_code == 0
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert float(rows[1]["dt"]) == pytest.approx(2 * float(rows[0]["dt"]), rel=1e-12)
    assert "line 2" in run.stderr


def test_quoted_fields(dtcalc, tmp_path):
    path = tmp_path / "q.csv"
    path.write_text('radius,velocity\n"3cm","0.5"\n')
    rows = list(csv.DictReader(io.StringIO(dtcalc("batch", str(path)).stdout)))
    assert float(rows[0]["dt"]) == PAPER_HERTZ_DT


def test_verify_adds_the_simulated_error(dtcalc, tmp_path):
    path = tmp_path / "v.csv"
    path.write_text(CLASSES)
    rows = list(csv.DictReader(io.StringIO(dtcalc("batch", str(path), "--verify").stdout)))
    assert round(float(rows[0]["alpha_sim"]), 3) == 6.387  # the paper's case, explicit Euler
    for row in rows:
        one = single(dtcalc, ["verify"], row)
        assert float(row["alpha_sim"]) == pytest.approx(one["alpha_sim"], rel=1e-9)
    verlet = list(csv.DictReader(io.StringIO(dtcalc("batch", str(path), "--verify", "-i", "verlet").stdout)))
    assert round(float(verlet[0]["alpha_sim"]), 4) == 0.1492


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
    result = compute(classes)
    assert result.dt[0] == hertz_step(Pair(Body(0.03)), velocity=0.5).dt
    assert result.dt[1] == linear_step(Pair(Body(0.05, 7800, 200e9, 0.29)), restitution=0.6).dt
    assert result.governing == int(np.argmin(result.dt))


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
    result = compute(read_classes(text), verify=False)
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
    run = dtcalc("batch", str(path))
    assert run.exit_code == 0, run.stderr
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert list(rows[0])[:3] == ["radius", "velocity", "model"]
    assert float(rows[0]["dt"]) == PAPER_HERTZ_DT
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
    run = dtcalc("batch", str(path), "--wall", wall)
    (row,) = csv.DictReader(io.StringIO(run.stdout))
    flags = ["--wall"] if wall == "rigid" else ["--wall", "--youngs-b", "70GPa", "--poisson-b", "0.22"]
    one = json.loads(
        dtcalc(
            "hertz",
            *options(radius=0.03, velocity=0.5, density=2500, youngs="70GPa", poisson=0.22),
            *flags,
            "-f",
            "json",
        ).stdout
    )
    assert float(row["dt_wall"]) == one["dt"]
    assert float(row["contact_time_wall"]) == one["contact_time"]
    if wall == "rigid":
        assert float(row["dt_wall"]) / float(row["dt"]) == pytest.approx(0.87, abs=0.005)
        assert "against the wall" in run.stderr
        assert f"dt = {one['dt']!r} s" in run.stderr  # the wall governs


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
    assert "dtcalc batch: 300,000 classes; the smallest step is" in proc.stderr  # the summary is not lost
    assert "Traceback" not in proc.stderr and "Exception" not in proc.stderr


def test_batch_verifies_with_verifys_default_integrator_without_importing_the_other_studies():
    import subprocess
    import sys

    from dtcalc.cli.batch import BATCH_INTEGRATOR
    from dtcalc.studies import VERIFY_INTEGRATOR

    assert BATCH_INTEGRATOR == VERIFY_INTEGRATOR
    code = "import sys; import dtcalc.cli.batch; print(sorted(m for m in sys.modules if 'dtcalc.studies' in m))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out == "['dtcalc.studies', 'dtcalc.studies.batch']\n"  # batch is a study, but needs no other one
