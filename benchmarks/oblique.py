"""The oblique engine against the head-on one, and solve with friction.

    python benchmarks/oblique.py [--lanes 20000]

Prints the cost of a frictional oblique lane (Hertz–Mindlin, velocity Verlet, μ = 0.3, 20°) as a
ratio of a head-on lane at the same step (target ≤ 5; CPU time, the best of 9 alternated runs), the
time of `solve hertz --friction 0.3` at its defaults (18 angles × 64 onset phases, the 0.5 %
safe-below scan; target ≤ 5 s), and head-on verify and solve, whose cost the oblique engine must not
change.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from dtcalc import Body, Pair, hertz_step
from dtcalc.models.tangential import tangential_law
from dtcalc.relations import paper_law
from dtcalc.sim.headon import collide
from dtcalc.sim.oblique import collide_oblique
from dtcalc.studies import onset_phase_values


def best(f, repeat=3, clock=time.perf_counter):
    times = []
    for _ in range(repeat):
        start = clock()
        f()
        times.append(clock() - start)
    return min(times)


def command_time(args, repeat=3):
    cmd = [sys.executable, "-m", "dtcalc", *args]
    return best(lambda: subprocess.run(cmd, check=False, capture_output=True), repeat)


def engine_times(head_on, oblique, repeat=9):
    """The best of ``repeat`` alternated runs of each, in this process's CPU time: on a shared machine
    the wall clock counts the other processes' turns too, and alternating lets both see the same load."""
    times = {head_on: [], oblique: []}
    for _ in range(repeat):
        for f in times:
            times[f].append(best(f, 1, time.process_time))
    return min(times[head_on]), min(times[oblique])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lanes", type=int, default=20000)
    args = parser.parse_args()
    pair = Pair(Body(radius=0.03))
    law = paper_law("hertz", pair, 0.75)
    tangential = tangential_law(law, pair, 0.3)
    dt = hertz_step(pair, velocity=0.5).dt  # the paper's step: 78 steps per contact
    phases = onset_phase_values(args.lanes)
    head_on, oblique = engine_times(
        lambda: collide(law, 0.5, dt, integrator="verlet", onset_phase=phases),
        lambda: collide_oblique(law, tangential, pair, 0.5, 20.0, dt, onset_phase=phases),
    )
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"{args.lanes} lanes at the paper's step (Hertz–Mindlin, verlet); load {load} on {os.cpu_count()} cores")
    print(f"  head-on engine                    {head_on:8.3f} s")
    print(f"  oblique engine (μ = 0.3, 20°)     {oblique:8.3f} s")
    print(f"  ratio oblique / head-on           {oblique / head_on:8.2f}   (target <= 5)")
    base = ["hertz", "-r", "3cm", "-v", "0.5", "-f", "value"]
    rows = [
        ("solve hertz --friction 0.3 (18 angles × 64 phases)", ["solve", *base, "--friction", "0.3"], 1, 5.0),
        ("solve hertz, head-on (64 phases)", ["solve", *base], 3, None),
        ("verify hertz, head-on", ["verify", *base], 3, None),
        ("verify hertz --angle 10 --friction 0.3", ["verify", *base, "--angle", "10", "--friction", "0.3"], 3, None),
    ]
    for name, command, repeat, target in rows:
        seconds = command_time(command, repeat)
        print(f"{name:52} {seconds:6.2f} s" + (f"   (target <= {target:g} s)" if target else ""))


if __name__ == "__main__":
    main()
