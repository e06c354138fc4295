"""fit, figure, compare and scale through the Python API (dtcalc/studies.py)."""

import math

import numpy as np
import pytest
from conftest import PAPER_HERTZ_DT, PEERS, STEEL

from dtcalc import Body, Pair, hertz_step, linear_step
from dtcalc.criteria import criteria, edem_linear_stiffness, p_wave_time
from dtcalc.relations import paper_law
from dtcalc.sim.headon import collide
from dtcalc.studies import FIGURE5_REAL, FIGURE5_SCALED, figure, fit, scale


class TestFit:
    @pytest.mark.parametrize("model", ["linear", "hertz"])
    @pytest.mark.parametrize("integrator", ["euler", "verlet"])
    def test_equals_an_independent_least_squares_fit(self, model, integrator):
        result = fit(model, STEEL, velocity=0.5, integrator=integrator)
        # simulate the same points independently, one collision at a time, and fit with numpy
        contact = (linear_step(STEEL) if model == "linear" else hertz_step(STEEL, velocity=0.5)).contact_time
        c = np.linspace(0.001, 0.05, 25)
        law = paper_law(model, STEEL, 0.75)
        alpha = np.array([collide(law, 0.5, ci * contact, integrator=integrator).alpha[0] for ci in c])
        slope, intercept = np.polyfit(c, alpha, 1)
        assert result.slope == pytest.approx(slope, rel=1e-9)
        assert result.intercept == pytest.approx(intercept, rel=1e-9, abs=1e-9)
        r2 = 1 - np.sum((alpha - (slope * c + intercept)) ** 2) / np.sum((alpha - alpha.mean()) ** 2)
        assert result.r2 == pytest.approx(r2, rel=1e-9)

    def test_euler_on_the_papers_case_is_near_the_papers_line(self):
        # The paper's own fit is off (reading notes §12): at its 5 % steps explicit Euler gives 6.387 % (Hertz)
        # and 3.301 % (linear). Our Euler line over the default sweep (C_dt 0.001–0.05) must pass
        # within half a percentage point of those reference values at the paper's C_dt, fit well, and
        # have a slope within 40 % of the paper's (841.25; 142.049·2.9432 = 418.08).
        for model, paper_c, spec_alpha in (
            ("hertz", 5.3854 / (142.049 * 2.9432), 6.387),
            ("linear", 5.3776 / 841.25, 3.301),
        ):
            result = fit(model, STEEL, velocity=0.5)
            assert result.r2 > 0.99
            assert result.slope * paper_c + result.intercept == pytest.approx(spec_alpha, abs=0.5)
            assert 0.6 < result.slope / result.paper_slope < 1.4

    def test_verlet_is_not_a_straight_line(self):
        assert fit("hertz", STEEL, velocity=0.5, integrator="verlet").r2 < 0.95

    def test_relation_in_the_papers_form(self):
        result = fit("hertz", STEEL, velocity=0.5)
        assert result.divisor == pytest.approx(result.slope / 2.9432)
        assert result.relation().startswith("Δt = B·(")
        assert result.paper_relation() == "Δt = B·(0.3854 + α)/142.049"
        assert fit("linear", STEEL).paper_relation() == "Δt = πR√(ρ/G)·(0.3776 + α)/((0.1631ν + 0.8766)·841.25)"


class TestFigures:
    def test_figure_5_obeys_eq_22(self):
        data = figure(5)
        radii = data.column("radius")
        assert list(radii) == list(FIGURE5_REAL + FIGURE5_SCALED)
        for r, dt in data.rows:
            g = 210e9 / 2.6
            expected = math.pi * r * math.sqrt(8000 / g) * 5.3776 / ((0.1631 * 0.3 + 0.8766) * 841.25)
            assert dt == pytest.approx(expected, rel=1e-13)

    def test_figure_6_obeys_eq_23(self):
        data = figure(6)
        for v, r, dt in data.rows:
            g = 210e9 / 2.6
            gamma = 9 / (16 * r) * (0.7 / g) ** 2
            m = 4 / 3 * math.pi * r**3 * 8000
            assert dt == pytest.approx((25 * gamma * m * m / (64 * v)) ** 0.2 * 5.3854 / 142.049, rel=1e-13)
        assert set(data.column("velocity")) >= {0.5, 10.0}

    def test_figure_7_spans_6_to_12(self):
        ratio = figure(7).column("ratio")
        assert ratio[0] == pytest.approx(11.43, abs=0.005)
        assert ratio[-1] == pytest.approx(6.28, abs=0.005)
        assert np.all(np.diff(ratio) < 0)

    @pytest.mark.parametrize("number", [3, 4])
    def test_figures_3_and_4(self, number):
        data = figure(number)
        assert data.columns == ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper")
        c = data.column("c_dt")
        slope, offset = (841.25, 0.3776) if number == 3 else (142.049 * 2.9432, 0.3854)
        np.testing.assert_allclose(data.column("alpha_paper"), slope * c - offset, rtol=1e-12)
        np.testing.assert_allclose(data.column("alpha_fit"), data.fit.slope * c + data.fit.intercept, rtol=1e-12)

    @pytest.mark.parametrize("number", [3, 4, 5, 6, 7])
    def test_png_axes_through_matplotlib(self, number, tmp_path):
        from dtcalc.plotting import draw_figure

        data = figure(number)
        fig = draw_figure(data)
        (ax,) = fig.axes
        assert "(" in ax.get_xlabel() and ")" in ax.get_xlabel()  # a unit on every axis
        assert "(" in ax.get_ylabel() and ")" in ax.get_ylabel()
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert labels
        if number in (3, 4):
            assert any("paper" in t for t in labels) and any("simulated" in t for t in labels)
            assert "C_ΔT" in ax.get_xlabel()
        if number == 5:
            assert labels == ["real radii 3–10 cm", "scaled radii 20 cm – 1 m"]
        if number == 6:
            assert len(labels) == 4
        path = tmp_path / f"fig{number}.png"
        fig.savefig(path)
        import matplotlib.image

        image = matplotlib.image.imread(path)
        assert image.ndim == 3 and image.shape[0] > 100 and image.shape[1] > 100


class TestCompare:
    def test_yade_p_wave_doctest(self):
        assert p_wave_time(1e-3, 2400, 30e9) == 2.8284271247461903e-07
        rows = criteria(Pair(Body(1e-3, density=2400, youngs=30e9)), velocity=1.0)
        (row,) = [r for r in rows if r.criterion.startswith("Yade PWave")]
        assert row.time == 2.8284271247461903e-07

    def test_edem_linear_stiffness_example(self):
        # EDEM manual: m = 7.63 g, R = 9 mm, E = 0.26 GPa, V = 3 m/s → "about 2.0e5 N/m"
        density = 7.63e-3 / (4 / 3 * math.pi * 0.009**3)
        pair = Pair(Body(0.009, density=density, youngs=0.26e9, poisson=0.25))
        assert edem_linear_stiffness(pair, 3.0) == pytest.approx(2.0e5, rel=0.03)

    def test_rows_are_consistent(self):
        rows = criteria(STEEL, 0.5)
        names = [r.criterion for r in rows]
        for peer in (*PEERS, "stability", "textbook Hertz", "eq 22", "eq 23"):
            assert any(peer in n for n in names), peer
        by = {r.criterion: r for r in rows}
        assert by["paper, linear (eq 22)"].step == pytest.approx(0.20486e-6, abs=5e-12)
        assert by["paper, Hertz–Mindlin (eq 23)"].step == PAPER_HERTZ_DT
        assert by["Rayleigh time (eq 12)"].time == pytest.approx(32.048e-6, abs=5e-10)
        textbook = by["textbook Hertz contact time"].time
        liggghts = by["LIGGGHTS check/timestep/gran, Hertz (as coded)"].time
        assert liggghts / textbook == pytest.approx(4**0.2, rel=2e-3)  # 2.87 vs 2.8683
        for r in rows:
            if r.fraction is not None:
                assert r.step == pytest.approx(r.fraction * r.time)

    def test_mercury_collision_time_is_the_eq_12_time_with_the_default_stiffness(self):
        by = {r.criterion: r for r in criteria(STEEL, 0.5)}
        assert by["MercuryDPM"].time == pytest.approx(by["Rayleigh time (eq 12)"].time, rel=1e-12)

    def test_verlet_stays_below_its_stability_limit(self):
        by = {r.criterion: r for r in criteria(STEEL, 0.5)}
        limit = by["stability of the damped linear spring"].time
        omega = math.sqrt(paper_law("linear", STEEL, 0.75).stiffness / STEEL.effective_mass)
        assert limit < 2 / omega


class TestScale:
    """The paper's factors themselves are tested once, in test_relations; here: that scale computes them."""

    @pytest.mark.parametrize(
        ("change", "body_after", "v_after"),
        [
            ({"to_radius": 1.0}, Body(1.0), 0.5),
            ({"to_youngs": 2.1e6}, Body(0.03, youngs=2.1e6), 0.5),
            ({"to_density": 2500.0}, Body(0.03, density=2500.0), 0.5),
            ({"to_velocity": 16.0}, Body(0.03), 16.0),
        ],
    )
    def test_factors_are_the_ratio_of_the_steps(self, change, body_after, v_after):
        result = scale(Body(0.03), 0.5, **change)
        assert result.factors["linear"] == linear_step(Pair(body_after)).dt / linear_step(STEEL).dt
        hertz = hertz_step(Pair(body_after), velocity=v_after).dt / hertz_step(STEEL, velocity=0.5).dt
        assert result.factors["hertz"] == pytest.approx(hertz, rel=1e-15)

    def test_factors_follow_from_the_exponents(self):
        result = scale(Body(0.03), 0.5, to_youngs=2.1e6, to_velocity=16.0)
        assert result.exponents == {
            "linear": {"youngs": -0.5, "velocity": 0.0},
            "hertz": {"youngs": -0.4, "velocity": -0.2},
        }
        for model, exps in result.exponents.items():
            expected = 1e-5 ** exps["youngs"] * 32 ** exps["velocity"]
            assert result.factors[model] == pytest.approx(expected, rel=1e-12)

    def test_as_dict_carries_every_factor(self):
        data = scale(Body(0.03), 0.5, to_radius=1.0).as_dict()
        assert data["changes"] == {"radius": {"from": 0.03, "to": 1.0}}
        assert set(data["models"]) == {"linear", "hertz"}
        assert data["models"]["hertz"]["dt_to"] / data["models"]["hertz"]["dt_from"] == pytest.approx(1 / 0.03)
