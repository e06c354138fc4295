"""For which collision do eqs 22/23 hold: --fixed-b and --paper-setting (reading notes §14)."""

import csv
import io
import json

import numpy as np
import pytest
from conftest import STEEL, STEEL_BALL

from dtcalc import Body, FixedBody, InvalidInput, Pair, hertz_step, linear_step, make_pair
from dtcalc.relations import paper_law
from dtcalc.sim.headon import body_velocities_after, collide
from dtcalc.studies import figure, fit, verify

HERTZ = ["-r", "3cm", "-v", "0.5"]
PAPER_HERTZ_LINE = (142.049 * 2.9432, -0.3854)  # eq 23 as α = a·C_ΔT + b


class TestFixedB:
    def test_the_hertz_contact_time_of_equal_balls_grows_by_2_to_the_2_5(self):
        fixed = make_pair(0.03, fixed_b=True)
        assert isinstance(fixed.b, FixedBody) and fixed.effective_mass == STEEL_BALL.mass
        ratio = hertz_step(fixed, velocity=0.5).contact_time / hertz_step(STEEL, velocity=0.5).contact_time
        assert ratio == pytest.approx(2**0.4, rel=1e-14)  # B ∝ m*^(2/5), and m* doubles

    def test_a_very_heavy_body_b_converges_to_the_fixed_one(self):
        heavy = Pair(STEEL_BALL, Body(0.03, density=8000e12))
        fixed = make_pair(0.03, fixed_b=True)
        assert heavy.effective_mass == pytest.approx(fixed.effective_mass, rel=1e-11)
        assert hertz_step(heavy, velocity=0.5).dt == pytest.approx(hertz_step(fixed, velocity=0.5).dt, rel=1e-11)
        law_heavy, law_fixed = paper_law("hertz", heavy, 0.75), paper_law("hertz", fixed, 0.75)
        dt = hertz_step(fixed, velocity=0.5).dt
        a = collide(law_heavy, 0.5, dt, integrator="verlet").restitution_sim
        b = collide(law_fixed, 0.5, dt, integrator="verlet").restitution_sim
        np.testing.assert_allclose(a, b, rtol=1e-9)

    def test_the_fixed_body_does_not_move(self):
        fixed = make_pair(0.03, fixed_b=True)
        result = collide(paper_law("linear", fixed, 0.75), 0.5, linear_step(fixed).dt)
        ua, ub = body_velocities_after(fixed, 0.5, 0.0, result)
        assert ub[0] == 0.0 and ua[0] == pytest.approx(-0.75 * 0.5, rel=0.01)

    def test_the_wall_stays_the_wall(self, dtcalc):
        with pytest.raises(InvalidInput, match="a wall is fixed already"):
            make_pair(0.03, wall=True, fixed_b=True)
        run = dtcalc("hertz", *HERTZ, "--wall", "--fixed-b")
        assert run.exit_code == 2 and "--fixed-b" in run.stderr
        wall = json.loads(dtcalc("hertz", *HERTZ, "--wall", "-f", "json").stdout)
        assert wall["wall"] is True and "fixed_b" not in wall

    @pytest.mark.parametrize("model", ["linear", "hertz"])
    def test_a_consistent_collision_against_a_fixed_ball_has_the_free_pairs_error(self, model):
        # the error depends on C_ΔT only: the fixed ball's own step gives the free pair's α
        free = verify(model, STEEL, velocity=0.5)
        fixed = verify(model, make_pair(0.03, fixed_b=True), velocity=0.5)
        if model == "hertz":
            assert fixed.dt == pytest.approx(free.dt * 2**0.4, rel=1e-14)
        else:
            assert fixed.dt == free.dt  # eq 22 does not depend on the mass
        assert fixed.alpha_sim == pytest.approx(free.alpha_sim, rel=1e-9)

    def test_every_command_with_a_second_body_takes_it(self, dtcalc):
        for command in (["linear"], ["hertz"], ["verify", "hertz"], ["solve", "hertz"], ["fit", "hertz"], ["compare"]):
            args = [*command, *HERTZ, "--fixed-b", "--format", "json"]
            if command[0] == "solve":
                args += ["--onset-phases", "2"]
            run = dtcalc(*args)
            assert run.exit_code in (0, 1), (command, run.stderr)  # verify's Euler at 5 %: a verdict of 1
            if command[0] in ("linear", "hertz", "verify", "solve"):
                assert json.loads(run.stdout)["fixed_b"] is True


def test_batch_fixed_b_equals_the_single_command(dtcalc, tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("radius,velocity\n0.03,0.5\n")
    (row,) = csv.DictReader(io.StringIO(dtcalc("batch", str(path), "--fixed-b", "--onset-phases", "2").stdout))
    one = json.loads(dtcalc("hertz", *HERTZ, "--fixed-b", "-f", "json").stdout)
    assert float(row["dt_paper"]) == one["dt"]
    solved = json.loads(dtcalc("solve", "hertz", *HERTZ, "--fixed-b", "--onset-phases", "2", "-f", "json").stdout)
    assert float(row["dt"]) == solved["dt"]


class TestThePapersSetting:
    def test_hertz_at_the_papers_5_percent_step(self, dtcalc):
        run = dtcalc("verify", "hertz", *HERTZ, "--paper-setting", "-f", "json")
        data = json.loads(run.stdout)
        assert data["paper_setting"] is True
        assert data["dt"] == hertz_step(STEEL, velocity=0.5).dt  # the free pair's step
        assert round(data["alpha_sim"], 2) == 4.84  # explicit Euler
        assert run.exit_code == 0  # within 5 %: the paper's claim holds in its own setting

    def test_linear_at_the_papers_5_percent_step(self, dtcalc):
        data = json.loads(dtcalc("verify", "linear", "-r", "3cm", "--paper-setting", "-f", "json").stdout)
        assert data["dt"] == linear_step(STEEL).dt
        assert round(data["alpha_sim"], 2) == 4.81
        # Kⁿ from the eq 12 time with the full mass: the contact lasts T_R/√2
        assert data["contact_duration"] == pytest.approx(data["contact_time"] / 2**0.5, rel=0.01)

    def test_the_hertz_fit_reproduces_eq_23(self):
        result = fit("hertz", STEEL, velocity=0.5, paper_setting=True)
        slope, intercept = PAPER_HERTZ_LINE
        assert result.slope == pytest.approx(slope, rel=0.03)
        assert result.intercept == pytest.approx(intercept, abs=0.1)
        free = fit("hertz", STEEL, velocity=0.5)
        assert abs(free.slope / slope - 1) > 0.3  # the free pair's line is not the paper's

    def test_the_setting_is_refused_with_a_stiffness_of_ones_own(self):
        with pytest.raises(InvalidInput, match="eq 12"):
            verify("linear", STEEL, paper_setting=True, stiffness=1e8)


@pytest.mark.parametrize("number", [3, 4])
def test_the_figure_csv_carries_the_three_lines(dtcalc, number):
    rows = list(csv.DictReader(io.StringIO(dtcalc("figure", str(number), "--paper-setting", "--points", "6").stdout)))
    assert len(rows) == 6
    assert {"alpha_sim", "alpha_fit", "alpha_paper", "alpha_sim_paper_setting", "alpha_fit_paper_setting"} <= set(
        rows[0]
    )
    data = figure(number, points=6, paper_setting=True)
    for row in rows:
        c = float(row["c_dt"])
        assert float(row["alpha_fit_paper_setting"]) == pytest.approx(
            data.setting_fit.slope * c + data.setting_fit.intercept, rel=1e-12
        )
        assert float(row["slope_paper_setting"]) == data.setting_fit.slope
        assert float(row["slope"]) == data.fit.slope
        assert float(row["slope_paper"]) == data.fit.paper_slope
    assert dtcalc("figure", "5", "--paper-setting").exit_code == 2


def test_the_png_legend_names_the_three_lines():
    from dtcalc.plotting import draw_figure

    (ax,) = draw_figure(figure(4, points=6, paper_setting=True)).axes
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any(t.startswith("paper (eq 23): α = 418.1·C_ΔT") for t in labels)
    assert any(t.startswith("free pair, least squares: α = ") for t in labels)
    assert any(t.startswith("paper's setting, least squares: α = ") for t in labels)


def test_scale_without_a_radius(dtcalc):
    def factors(*args):
        models = json.loads(dtcalc("scale", *args, "-f", "json").stdout)["models"]
        return {m: d["factor"] for m, d in models.items()}

    without = factors("--youngs", "210GPa", "--to-youngs", "2.1MPa")
    with_radius = factors("-r", "5cm", "--youngs", "210GPa", "--to-youngs", "2.1MPa")
    assert without == pytest.approx(with_radius, rel=1e-14)  # Δt ∝ R: R cancels
    assert without["linear"] == pytest.approx(316.2, abs=0.05) and without["hertz"] == pytest.approx(100, abs=0.05)
    run = dtcalc("scale", "--to-radius", "1m")
    assert run.exit_code == 2 and "--to-radius needs --radius" in run.stderr


def test_below_the_fitted_range_the_prediction_does_not_apply(dtcalc, monkeypatch):
    dt = 0.0005 * hertz_step(STEEL, velocity=0.5).contact_time  # C_ΔT = 0.0005: the line gives −0.18 %
    data = json.loads(dtcalc("verify", "hertz", *HERTZ, "--dt", repr(dt), "-f", "json").stdout)
    assert data["alpha_predicted"] is None and data["confirmed"] is None
    monkeypatch.setenv("COLUMNS", "200")
    out = dtcalc("verify", "hertz", *HERTZ, "--dt", repr(dt)).stdout
    assert "does not apply" in out and "-0.18" not in out
