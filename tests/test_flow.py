"""The flow benchmark, reduced: the step ``check`` recommends against the bulk errors of a real flow.

A cooling granular gas of soft grains (benchmarks/flow/run.py --reduced: 1,000 grains, 4 seeds,
e 0.3 and 0.8, steps 0.01–0.5 T_R plus dtcalc's own steps) run in LIGGGHTS. The bulk errors are
recomputed here from the per-seed measures the runner wrote (each step against the reference step,
paired by seed; the seeds' sample standard deviation as the noise band), so these tests rest on
LIGGGHTS' numbers, not on dtcalc's. A verdict can fail in two directions: a step too large spoils the
flow, a step too small wastes the run — the second is what the friction verdict does today.
"""

from __future__ import annotations

import json
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

import pytest
from engines import needs

ROOT = Path(__file__).resolve().parent.parent
TARGET = 5.0  # % (check's default --error)
WITHIN_FACTOR = 4.0  # the recommended step must be within 4× of the largest step the flow allows

pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("flow"), *needs("liggghts")]  # (one worker: one run)


@pytest.fixture(scope="module")
def flow(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("flow")
    args = [sys.executable, "benchmarks/flow/run.py", "--reduced", "--out", str(out), "--work", str(out / "work")]
    if shutil.which("nice"):
        args = ["nice", *args]
    proc = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return json.loads((out / "flow-reduced.json").read_text())


def bulk_errors(block: dict, step: dict) -> dict[str, tuple[float, float]]:
    """Per measure: (mean, band) of the step's per-seed relative differences (%) to the reference."""
    ref = block["reference_measures"]
    out = {}
    for name in next(iter(ref.values())):
        each = [100 * (step["measures"][s][name] - ref[s][name]) / ref[s][name] for s in sorted(ref)]
        out[name] = (statistics.fmean(each), statistics.stdev(each))
    return out


def worst(block: dict, step: dict) -> float:
    return max(abs(mean) + band for mean, band in bulk_errors(block, step).values())


def largest_step_within(block: dict) -> float:
    """The largest tested step with every step up to it within the target, beyond the noise band."""
    best = None
    for step in sorted(block["steps"], key=lambda s: s["dt"]):
        if worst(block, step) > TARGET:
            break
        best = step["dt"]
    assert best is not None, "even the smallest tested step misses the target: the benchmark is too noisy"
    return best


def recommended(block: dict) -> dict:
    (step,) = [s for s in block["steps"] if s["dt"] == block["recommended_dt"]]
    return step


def test_the_benchmark_covers_the_steps_and_seeds_it_promises(flow):
    t_r = flow["rayleigh_time"]
    assert t_r == pytest.approx(188.9e-6, rel=1e-3)  # the soft grains: E 5 MPa, ν 0.45, R 1.5 mm, ρ 2500
    assert [b["restitution"] for b in flow["restitutions"]] == [0.3, 0.8]
    for block in flow["restitutions"]:
        grid = [s["fraction"] for s in block["steps"] if s["role"] == "grid"]
        assert len(grid) >= 6 and min(grid) == pytest.approx(0.01) and max(grid) == pytest.approx(0.5)
        assert len(block["reference_measures"]) >= 4
        assert block["reference_dt"] < min(s["dt"] for s in block["steps"])
        # the bulk errors grow with the step: the largest step is clearly worse than the smallest
        steps = sorted(block["steps"], key=lambda s: s["dt"])
        assert worst(block, steps[-1]) > 2 * worst(block, steps[0])


def test_the_flow_is_within_the_target_at_the_recommended_step(flow):
    for block in flow["restitutions"]:
        errors = bulk_errors(block, recommended(block))
        for name, (mean, band) in errors.items():
            assert abs(mean) + band <= TARGET, (block["restitution"], name, mean, band)


def test_the_recommended_step_is_within_4x_of_the_largest_step_the_flow_allows(flow):
    # (judged by α_t at the worst angle, 80–85°, check recommended 0.006–0.01 T_R where the flow allows 0.1–0.4 T_R;
    # judged by the rebound error ε it recommends 0.08 and 0.16 T_R)
    for block in flow["restitutions"]:
        allowed, dt = largest_step_within(block), block["recommended_dt"]
        assert allowed / WITHIN_FACTOR <= dt <= WITHIN_FACTOR * allowed, (block["restitution"], dt, allowed)
