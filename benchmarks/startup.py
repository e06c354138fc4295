"""Start-up cost of `dtcalc hertz ... --format value` and of the default table,
against the floor of a bare click command that evaluates eq 23; and of one
`dtcalc verify hertz ... --format value` against `hertz --format value`.

    python benchmarks/startup.py [--runs 40]

Runs are paired (floor, value, table, verify, floor, value, ...) and repeated; the
minimum and the median of each and the ratios of the medians (and of the minima) are printed,
with the load average before and after: on a loaded machine compare ratios of one run, not times.
Targets: value ≤ 1.15 × floor, table (drawn by rich) ≤ 2 × floor, verify ≤ 2 × hertz --format value.

verify needs numpy, whose import alone costs about as much as the whole `hertz` command; the
last line prints that floor, `hertz --format value` plus numpy's import, against which verify's own
work (its modules and its three simulations) can be read. dtcalc's command line starts numpy with
one BLAS thread (OPENBLAS_NUM_THREADS=1 unless set), which is what the floor measures too.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FLOOR = """
import click

@click.command()
@click.option("--radius", type=float, required=True)
@click.option("--velocity", type=float, required=True)
@click.option("--error", type=float, default=5.0)
@click.option("--format", "fmt", default="value")
def main(radius, velocity, error, fmt):
    import math
    rho, e, nu = 8000.0, 210e9, 0.3
    g = e / (2 * (1 + nu))
    gamma = 9 / (16 * radius) * ((1 - nu) / g) ** 2
    m = 4 / 3 * math.pi * radius**3 * rho
    click.echo(repr((25 * gamma * m**2 / (64 * velocity)) ** 0.2 * (0.3854 + error) / 142.049))

main()
"""

LAUNCHER = """
from dtcalc.cli import run
run()
"""

NUMPY_FIRST = """
import os
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy
from dtcalc.cli import run
run()
"""

ARGS = ["hertz", "--radius", "0.03", "--velocity", "0.5", "--error", "5"]


def timed(cmd: list[str]) -> float:
    start = time.perf_counter()
    run = subprocess.run(cmd, stdout=subprocess.DEVNULL)
    if run.returncode not in (0, 1):  # verify exits 1 at the paper's Euler step, which errs 6.4 %
        raise SystemExit(f"{' '.join(cmd)} exited {run.returncode}")
    return time.perf_counter() - start


def compile_package() -> None:
    """Byte-compile dtcalc where it is imported from, as `pip install .` does.

    (An editable install with PYTHONDONTWRITEBYTECODE set would otherwise compile
    every module on every call, which no installed copy does.)"""
    import compileall

    import dtcalc

    compileall.compile_dir(str(Path(dtcalc.__file__).parent), quiet=1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=40)
    args = parser.parse_args()
    compile_package()
    load_before = _load()
    with tempfile.TemporaryDirectory() as tmp:
        floor = Path(tmp, "floor.py")
        floor.write_text(FLOOR)
        launcher = Path(tmp, "dtcalc_launcher.py")
        launcher.write_text(LAUNCHER)
        numpy_first = Path(tmp, "numpy_first.py")
        numpy_first.write_text(NUMPY_FIRST)
        commands = {
            "floor (bare click, eq 23)": [sys.executable, str(floor), "--radius", "0.03", "--velocity", "0.5"],
            "dtcalc hertz --format value": [sys.executable, str(launcher), *ARGS, "--format", "value"],
            "dtcalc hertz (table)": [sys.executable, str(launcher), *ARGS],
            "dtcalc verify hertz --format value": [sys.executable, str(launcher), "verify", *ARGS, "--format", "value"],
            "hertz --format value + numpy import": [sys.executable, str(numpy_first), *ARGS, "--format", "value"],
        }
        for cmd in commands.values():  # warm the file cache
            timed(cmd)
        times: dict[str, list[float]] = {name: [] for name in commands}
        for _ in range(args.runs):
            for name, cmd in commands.items():
                times[name].append(timed(cmd))
    medians = {name: statistics.median(t) for name, t in times.items()}
    minima = {name: min(t) for name, t in times.items()}
    floor_time = medians["floor (bare click, eq 23)"]
    print(f"load average {load_before} before, {_load()} after; {args.runs} runs of each")
    print(f"{'command':36} {'min ms':>8} {'median ms':>10} {'ratio':>7}")
    for name, median in medians.items():
        print(f"{name:36} {minima[name] * 1e3:8.1f} {median * 1e3:10.1f} {median / floor_time:7.2f}")
    verify, hertz = "dtcalc verify hertz --format value", "dtcalc hertz --format value"
    numpy_floor = "hertz --format value + numpy import"
    print(
        f"verify / hertz --format value: {medians[verify] / medians[hertz]:.2f}  (target <= 2; "
        f"of the minima {minima[verify] / minima[hertz]:.2f})"
    )
    print(
        f"(hertz --format value + numpy's import) / hertz --format value: {medians[numpy_floor] / medians[hertz]:.2f}"
        f"  (verify's floor; verify's own work above it: {(medians[verify] - medians[numpy_floor]) * 1e3:.1f} ms)"
    )


def _load() -> str:
    return "/".join(f"{x:.2f}" for x in os.getloadavg())


if __name__ == "__main__":
    main()
