"""The paper's figures drawn with matplotlib (the optional ``plot`` extra).

Imported only by ``dtcalc figure --png``; :func:`draw_figure` returns a matplotlib
Figure so tests can check its axes and labels without looking at pixels.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from matplotlib.figure import Figure

from .studies import FIGURE5_REAL, FIGURE_TITLES, FigureData


def _line(slope: float, intercept: float, digits: int) -> str:
    sign = "+" if intercept >= 0 else "−"
    return f"α = {slope:.1f}·C_ΔT {sign} {abs(intercept):.{digits}f}"


def draw_oblique(data: FigureData) -> Figure:
    """The judged errors α and ε, and the reported α_t and spin error, against the impact angle; Ψ₂ against Ψ₁
    (simulated, converged, rigid)."""
    fig = Figure(figsize=(10.0, 4.4), layout="constrained")
    left, right = fig.subplots(1, 2)
    angle = data.column("angle")
    left.plot(angle, data.column("alpha"), "o-", color="C0", label="normal error α (judged)")
    left.plot(angle, data.column("rebound_error"), "D-", color="k", label="rebound error ε = |Δv′|/|v′| (judged)")
    left.plot(angle, data.column("alpha_tangential"), "s--", color="C3", label="α_t, of μ·|J_n| (reported)")
    left.plot(angle, data.column("spin_error"), "^:", color="C2", label="spin error |ΔJ_t|/|J_t| (reported)")
    left.set_xlabel("impact angle from the normal θ (°)")
    left.set_ylabel("error of the step (%)")
    left.legend(fontsize=8)
    left.grid(True, alpha=0.3)
    psi1 = data.column("psi1")
    right.plot(psi1, data.column("psi2"), "o", color="C0", label="simulated at the step")
    right.plot(psi1, data.column("psi2_ref"), "-", color="k", label="converged in the step")
    right.plot(psi1, data.column("psi2_rigid"), "--", color="C3", label="rigid body, Coulomb")
    right.set_xlabel("normalised incidence Ψ₁ = w_c/(μ(1+e)v_n) (–)")
    right.set_ylabel("normalised recoil Ψ₂ = w_c,after/(μ(1+e)v_n) (–)")
    right.legend(fontsize=8)
    right.grid(True, alpha=0.3)
    fig.suptitle(FIGURE_TITLES["oblique"], fontsize=10)
    return fig


def draw_figure(data: FigureData) -> Figure:
    """A report-ready figure for the data of figure 3, 4, 5, 6, 7 or oblique."""
    if data.number == "oblique":
        return draw_oblique(data)
    fig = Figure(figsize=(7.0, 4.6), layout="constrained")
    ax = fig.add_subplot()
    n = data.number
    if n in (3, 4):
        c = data.column("c_dt")
        integrator = data.fit.integrator if data.fit is not None else "euler"
        free = "free pair, " if data.setting_fit is not None else ""
        ax.plot(c, data.column("alpha_sim"), "o", color="C0", label=f"{free}simulated ({integrator})")
        ax.plot(
            c,
            data.column("alpha_fit"),
            "-",
            color="C0",
            label=f"{free}least squares: {_line(data.fit.slope, data.fit.intercept, 3)}",
        )
        if data.setting_fit is not None:
            fit = data.setting_fit
            ax.plot(
                c,
                data.column("alpha_sim_paper_setting"),
                "s",
                color="C2",
                label=f"paper's setting, simulated ({integrator})",
            )
            ax.plot(
                c,
                data.column("alpha_fit_paper_setting"),
                "-",
                color="C2",
                label=f"paper's setting, least squares: {_line(fit.slope, fit.intercept, 3)}",
            )
        slope, intercept = data.fit.paper_slope, data.fit.paper_intercept
        ax.plot(
            c,
            data.column("alpha_paper"),
            "--",
            color="C3",
            label=f"paper (eq {22 if n == 3 else 23}): {_line(slope, intercept, 4)}",
        )
        ax.set_xlabel("contact time fraction C_ΔT = Δt/ΔT (–)")
        ax.set_ylabel("error in the restitution α (%)")
    elif n == 5:
        r = data.column("radius")
        dt = data.column("dt") * 1e6
        real = r <= max(FIGURE5_REAL) + 1e-12
        ax.plot(r[real] * 100, dt[real], "o-", color="C0", label="real radii 3–10 cm")
        ax.plot(r[~real] * 100, dt[~real], "s-", color="C1", label="scaled radii 20 cm – 1 m")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("particle radius R (cm)")
        ax.set_ylabel(f"time step Δt (µs), eq 22, α = {data.error:g} %")
    elif n == 6:
        v, r, dt = data.column("velocity"), data.column("radius"), data.column("dt") * 1e6
        for k, radius in enumerate(sorted(set(r.tolist()))):
            sel = r == radius
            ax.plot(v[sel], dt[sel], "o-", color=f"C{k}", label=f"R = {radius * 100:g} cm")
        ax.set_xlabel("relative impact velocity v (m/s)")
        ax.set_ylabel(f"time step Δt (µs), eq 23, α = {data.error:g} %")
    else:
        ax.plot(data.column("velocity"), data.column("ratio"), "o-", color="C0", label="Δt(eq 23) / Δt(eq 22)")
        ax.set_xlabel("relative impact velocity v (m/s)")
        ax.set_ylabel("ratio of the Hertz–Mindlin to the linear step (–)")
    ax.set_title(FIGURE_TITLES[n], fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return fig
