"""The flow benchmark: a cooling granular gas run in LIGGGHTS at many steps, beside dtcalc's verdict.

    nice python benchmarks/flow/run.py              # the full benchmark: 2,000 grains, 8 seeds
    nice python benchmarks/flow/run.py --reduced    # the reduced one the slow tests run: 1,000, 4

Soft grains (Hertz, ``tangential history``; E 5 MPa, ν 0.45, μ 0.5, R 1.5 mm, ρ 2500 kg/m³:
T_R = 188.9 µs) in a periodic box at a solid fraction of 0.15, all starting at 1 m/s in random
directions, cool by their collisions for 10 ms, at two restitutions (0.3 and 0.8). Each restitution
is run at a grid of steps from 0.01 to 0.5 T_R, at the step ``dtcalc check`` recommends for the deck
and at the step it recommends with ``--no-friction``, each on the same seeds (the same initial
states), and at a reference step half the smallest of them. The bulk measures (measures.py) of every
run give the error of each step against the reference, paired by seed, with the seeds' spread as the
noise band. Beside each step: what ``dtcalc check DECK --format json`` says of that deck (the deck's
own α, rebound error ε and worst-angle α_t, the recommended step and what governs).

Writes the decks and data files under benchmarks/_build/flow[-reduced]/ (``--work``), and the table
as JSON and CSV under benchmarks/flow/results/ (``--out``); prints the table.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import resource
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from gas import Gas, Grains, liggghts, run_deck, write_data, write_deck
from measures import MEASURES, bulk, errors, largest_within, worst

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent  # the checkout whose dtcalc is judged
RESTITUTIONS = (0.3, 0.8)
TARGET = 5.0  # %, the bulk error a step may make (dtcalc check's default --error)


@dataclass(frozen=True)
class Plan:
    name: str
    gas: Gas
    seeds: tuple
    fractions: tuple  # the grid of steps, as fractions of T_R
    grains: Grains = field(default_factory=Grains)


FULL = Plan("flow", Gas(grains=2000), tuple(range(1, 9)), (0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5))
REDUCED = Plan("flow-reduced", Gas(grains=1000), (1, 2, 3, 4), (0.01, 0.05, 0.1, 0.2, 0.3, 0.5))


def dtcalc_check(deck: Path, *options: str) -> dict:
    """``dtcalc check DECK --format json`` of this checkout, as a dict (exit 0 or 1: judged)."""
    env = dict(os.environ, DTCALC_WORKERS=os.environ.get("DTCALC_WORKERS", "1"))
    args = [sys.executable, "-m", "dtcalc", "check", str(deck), "--format", "json", *options]
    proc = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, env=env)
    if proc.returncode not in (0, 1):
        raise RuntimeError(f"dtcalc check {deck.name} {' '.join(options)} exited {proc.returncode}:\n{proc.stderr}")
    return json.loads(proc.stdout)


def verdict(report: dict) -> dict:
    """What the benchmark keeps of one ``check`` report: the deck's step judged, and the recommendation."""
    pair = report["governing"] or report["pairs"][0]
    angle = re.search(r"--angle (\S+)", pair["verify_command"])
    return {
        "recommended_dt": report["dt_recommended"],
        "limit": report["limit"],
        "friction_judged": report["friction_judged"],
        "passed": report["passed"],
        "alpha": pair["alpha"],
        "alpha_tangential": pair.get("alpha_tangential"),
        "rebound_error": pair.get("rebound_error"),
        "governing_measure": pair.get("governing_measure"),
        "worst_angle": float(angle.group(1)) if angle else None,
        "unconverged_angles": pair.get("unconverged_angles", []),
        "steps_per_contact": pair["steps_per_contact"],
        "contact_time": pair["contact_time"],
        "verify_command": pair["verify_command"],
    }


def run_restitution(plan: Plan, work: Path, restitution: float) -> dict:
    """Every step of one restitution: the LIGGGHTS runs, the errors against the reference, the verdicts."""
    t_r = plan.grains.rayleigh_time
    grid = [f * t_r for f in plan.fractions]

    def deck(dt: float) -> Path:
        path = work / f"gas_e{restitution:g}_dt{dt:.6e}.liggghts"
        write_deck(path, plan.gas, plan.grains, restitution, dt, plan.seeds[0])
        return path

    first = deck(grid[0])
    judged, normal_only = verdict(dtcalc_check(first)), verdict(dtcalc_check(first, "--no-friction"))
    recommended, no_friction = judged["recommended_dt"], normal_only["recommended_dt"]
    roles = {dt: "grid" for dt in grid}
    roles.setdefault(recommended, "recommended")
    roles.setdefault(no_friction, "no-friction")
    steps = sorted(roles)
    reference = min(steps) / 2

    def measured(dt: float) -> dict[int, dict[str, float]]:
        path = deck(dt)
        return {s: bulk(run_deck(path, s), plan.gas.duration, plan.gas.early) for s in plan.seeds}

    ref_runs = measured(reference)
    rows = []
    for dt in steps:
        runs = measured(dt)
        errs = errors(runs, ref_runs)
        rows.append({
            "dt": dt, "fraction": dt / t_r, "role": roles[dt], "measures": runs, "errors": errs,
            "worst": worst(errs), "dtcalc": verdict(dtcalc_check(deck(dt))),
        })  # fmt: skip
    ok = largest_within([r["dt"] for r in rows], [r["worst"] for r in rows], TARGET)
    return {
        "restitution": restitution,
        "reference_dt": reference,
        "reference_measures": ref_runs,
        "recommended_dt": recommended,
        "no_friction_dt": no_friction,
        "no_friction_limit": normal_only["limit"],
        "largest_within_target": ok,
        "steps": rows,
    }


def table_rows(result: dict) -> list[list[str]]:
    head = ["e", "dt (µs)", "dt/T_R", "step", *MEASURES, "worst", "dtcalc α", "ε", "α_t", "angle", "dtcalc"]
    out = [head]
    for block in result["restitutions"]:
        for r in block["steps"]:
            v = r["dtcalc"]
            cells = [f"{r['errors'][m]['mean']:+.2f}±{r['errors'][m]['band']:.2f}" for m in MEASURES]
            out.append([
                f"{block['restitution']:g}", f"{r['dt'] * 1e6:.4g}", f"{r['fraction']:.4g}", r["role"], *cells,
                f"{r['worst']:.2f}", f"{v['alpha']:.3g}", _number(v.get("rebound_error")),
                f"{v['alpha_tangential']:.3g}",
                f"{v['worst_angle']:g}" if v["worst_angle"] is not None else "-", "pass" if v["passed"] else "FAIL",
            ])  # fmt: skip
    return out


def _number(x) -> str:
    return "-" if x is None else f"{x:.3g}"


def summary(result: dict) -> list[str]:
    t_r = result["rayleigh_time"]

    def step(dt: float | None) -> str:
        return f"{dt * 1e6:.4g} µs ({dt / t_r:.4g} T_R)" if dt else "none"

    lines = []
    for b in result["restitutions"]:
        governs = b["steps"][0]["dtcalc"]["limit"]
        lines.append(
            f"e {b['restitution']:g}: dtcalc recommends {step(b['recommended_dt'])}, {governs} governing; "
            f"--no-friction {step(b['no_friction_dt'])}, {b['no_friction_limit']} governing; "
            f"largest step within {TARGET:g} %: {step(b['largest_within_target'])}; "
            f"reference {step(b['reference_dt'])}"
        )
    return lines


def _children_cpu() -> float:
    """CPU seconds (user + system) of the finished child processes: the LIGGGHTS runs and the checks."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reduced", action="store_true", help="the reduced benchmark (fewer grains, seeds, steps)")
    parser.add_argument("--out", type=Path, default=HERE / "results", help="where the JSON and CSV go")
    parser.add_argument("--work", type=Path, default=None, help="where the decks and data files go")
    args = parser.parse_args(argv)
    if liggghts() is None:
        print("run.py: the liggghts binary is not on PATH", file=sys.stderr)
        return 2
    plan = REDUCED if args.reduced else FULL
    work = args.work or ROOT / "benchmarks" / "_build" / plan.name
    work.mkdir(parents=True, exist_ok=True)
    args.out.mkdir(parents=True, exist_ok=True)
    for seed in plan.seeds:
        write_data(work / f"gas_seed{seed}.data", plan.gas, plan.grains, seed)
    started = time.perf_counter()
    blocks = [run_restitution(plan, work, e) for e in RESTITUTIONS]
    result = {
        "benchmark": plan.name, "grains": asdict(plan.grains), "gas": asdict(plan.gas), "seeds": list(plan.seeds),
        "rayleigh_time": plan.grains.rayleigh_time, "target": TARGET, "measures": list(MEASURES),
        "wall_seconds": time.perf_counter() - started, "cpu_seconds": _children_cpu(), "restitutions": blocks,
    }  # fmt: skip
    (args.out / f"{plan.name}.json").write_text(json.dumps(result, indent=1) + "\n")
    rows = table_rows(result)
    with open(args.out / f"{plan.name}.csv", "w", newline="") as f:
        csv.writer(f).writerows(rows)
    widths = [max(len(r[k]) for r in rows) for k in range(len(rows[0]))]
    for r in rows:
        print("  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)))
    for line in summary(result):
        print(line)
    wall, cpu = result["wall_seconds"], result["cpu_seconds"]
    print(f"{plan.name}: {wall:.0f} s wall, {cpu:.0f} s of CPU in LIGGGHTS and dtcalc")
    return 0


if __name__ == "__main__":
    sys.exit(main())
