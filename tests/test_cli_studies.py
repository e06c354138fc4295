"""The study commands through the CLI: fit, figure, compare, scale."""

import csv
import io
import json
import sys

import pytest
from conftest import PEERS


def test_fit_json(dtcalc):
    run = dtcalc("fit", "hertz", "-r", "3cm", "-v", "0.5", "--format", "json")
    assert run.exit_code == 0
    data = json.loads(run.stdout)
    for key in ("slope", "intercept", "r2", "points", "relation", "paper_relation"):
        assert key in data
    assert len(data["points"]) == 25
    assert data["points"][0]["c_dt"] == 0.001 and data["points"][-1]["c_dt"] == 0.05
    assert run.stderr == ""  # euler fits well: no warning


def test_fit_warns_for_verlet(dtcalc):
    run = dtcalc("fit", "hertz", "-r", "3cm", "-v", "0.5", "--integrator", "verlet")
    assert run.exit_code == 0
    assert "fits badly" in run.stderr and "[verlet]" in run.stderr
    assert "142.049" in run.stdout  # the paper's constants beside the fit


def test_fit_csv_points(dtcalc):
    rows = list(csv.DictReader(io.StringIO(dtcalc("fit", "linear", "-r", "3cm", "--points", "5", "-f", "csv").stdout)))
    assert len(rows) == 5
    assert list(rows[0]) == ["c_dt", "alpha_sim", "alpha_fit", "alpha_paper"]


@pytest.mark.parametrize("number", ["3", "4", "5", "6", "7"])
def test_figure_csv_to_stdout_and_file(dtcalc, tmp_path, number):
    run = dtcalc("figure", number)
    assert run.exit_code == 0
    header = run.stdout.splitlines()[0]
    expected = {
        "3": "c_dt,alpha_sim,alpha_fit,alpha_paper",
        "4": "c_dt,alpha_sim,alpha_fit,alpha_paper",
        "5": "radius,dt",
        "6": "velocity,radius,dt",
        "7": "velocity,ratio",
    }[number]
    assert header == expected
    path = tmp_path / "fig.csv"
    assert dtcalc("figure", number, "--csv", str(path)).exit_code == 0
    assert path.read_text() == run.stdout


def test_figure_png(dtcalc, tmp_path):
    path = tmp_path / "fig4.png"
    run = dtcalc("figure", "4", "--png", str(path))
    assert run.exit_code == 0
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert run.stdout == ""


def test_figure_png_without_matplotlib(dtcalc, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib raises ImportError
    png, data = tmp_path / "f.png", tmp_path / "f.csv"
    run = dtcalc("figure", "4", "--png", str(png), "--csv", str(data))
    assert run.exit_code == 2
    assert "pip install 'dtcalc[plot]'" in run.stderr
    assert run.stderr.count("\n") == 1
    assert not png.exists() and not data.exists()  # nothing half-written


def test_figure_rejects_other_numbers(dtcalc):
    run = dtcalc("figure", "8")
    assert run.exit_code == 2 and "'8' is not one of '3', '4', '5', '6', '7'" in run.stderr


def test_compare_json_rows(dtcalc):
    run = dtcalc("compare", "-r", "1mm", "--density", "2400", "--youngs", "30GPa", "-v", "1", "-f", "json")
    assert run.exit_code == 0
    data = json.loads(run.stdout)
    assert isinstance(data, list)
    rows = {r["criterion"]: r for r in data}
    assert rows["Yade PWaveTimeStep"]["time"] == 2.8284271247461903e-07
    for row in data:
        assert set(row) >= {"criterion", "formula", "time", "fraction", "step", "source"}


def test_compare_reproduces_the_edem_stiffness_example(dtcalc):
    # m = 7.63 g, R = 9 mm, E = 0.26 GPa, V = 3 m/s: "about 2.0e5 N/m"
    run = dtcalc(
        "compare",
        "-r",
        "9mm",
        "--density",
        "2498.7",
        "--youngs",
        "0.26GPa",
        "--poisson",
        "0.25",
        "-v",
        "3",
        "-f",
        "json",
    )
    (row,) = [r for r in json.loads(run.stdout) if "stiffness" in r]
    assert row["stiffness"] == pytest.approx(2.0e5, rel=0.03)


def test_compare_with_dt(dtcalc):
    run = dtcalc("compare", "-r", "3cm", "-v", "0.5", "--dt", "2.3426us", "-f", "json")
    rows = {r["criterion"]: r for r in json.loads(run.stdout)}
    hertz = rows["paper, Hertz–Mindlin (eq 23)"]
    assert hertz["dt"] == 2.3426e-6  # the step given, echoed
    assert hertz["dt_fraction_of_time"] == pytest.approx(0.01288, abs=1e-4)
    assert round(hertz["alpha_sim_euler"], 2) == 6.39
    assert round(hertz["alpha_sim_verlet"], 3) == 0.149
    linear = rows["paper, linear (eq 22)"]
    assert {"alpha_sim_euler", "alpha_sim_symplectic_euler", "alpha_sim_verlet"} <= set(linear)


def test_compare_table(dtcalc, monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")  # one line a row
    out = dtcalc("compare", "-r", "3cm", "-v", "0.5").stdout
    for text in (*PEERS, "textbook Hertz", "µs"):
        assert text in out


def test_scale_json_is_the_studys(dtcalc):
    from dtcalc import Body
    from dtcalc.studies import scale

    data = json.loads(dtcalc("scale", "-r", "3cm", "--youngs", "210GPa", "--to-youngs", "2.1MPa", "-f", "json").stdout)
    study = scale(Body(0.03), 0.5, to_youngs=2.1e6)
    assert {m: d["factor"] for m, d in data["models"].items()} == study.factors
    assert data["changes"] == {"youngs": {"from": 210e9, "to": 2.1e6}}


def test_scale_needs_a_target(dtcalc):
    run = dtcalc("scale", "-r", "3cm")
    assert run.exit_code == 2 and "--to-radius" in run.stderr


def test_batch_missing_file(dtcalc, tmp_path):
    run = dtcalc("batch", str(tmp_path / "nope.csv"))
    assert run.exit_code == 2
    assert "cannot read" in run.stderr and run.stderr.count("\n") == 1
