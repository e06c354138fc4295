"""The cost of judging friction in `dtcalc check`: its time with friction over its time with `--no-friction`.

    python benchmarks/check_cost.py [--repeat 1] [--timeout 600] [--deck types20|sizes50] [--stages]

Two decks, written to a temporary folder and each run with friction (the default), with `--share-sizes` and
with `--no-friction`, in one run of this script, so that the ratios compare runs that saw the same machine:

- ``types20``: benchmarks/check.py's 20 classes of three materials and 3 walls (270 pairs, 181 distinct
  collisions);
- ``sizes50``: 50 size classes of one material (radii 1.0–5.9 mm, 0.1 mm apart, a soft grain: E 5 MPa,
  ν 0.45, e 0.3, μ 0.5) and 3 walls (1,425 pairs), as users write a size distribution in LIGGGHTS: a
  ``particletemplate/sphere`` per class and one ``particledistribution/discrete``. One material makes a
  pair's collision depend on its radius ratio only, so its 1,275 particle pairs are 863 distinct collisions
  and its 150 wall pairs one.

Prints each run's wall time and CPU time and the ratios to the `--no-friction` run (target of issue 27: ≤ 5).
``--workers N`` sets DTCALC_WORKERS for every run (default: as the environment has it, else one per core).
The CPU time is that of the processes the run waited for: its worker processes end with it, unwaited
(``os._exit``), so only ``--workers 1`` counts all of a run's CPU time. A run that has not ended
within ``--timeout`` seconds is ended and reported as "> TIMEOUT s". ``--stages`` judges each deck once more
in this process (one worker) and prints the oblique lane steps (the engine's estimate) of each stage of the
tangential half: the references, the judgement at the deck's step, the friction solves' locating pass and
fine scan, and the re-check at the recommended step. No assertion on times: the machine is shared.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent  # this checkout
sys.path[:0] = [str(HERE), str(HERE / "benchmarks")]  # (this checkout's dtcalc for --stages; check.py's deck)

SIZES = 50


def sizes_deck(types: int = SIZES) -> str:
    """A LIGGGHTS deck of ``types`` size classes of one soft material, three walls of the same law."""
    radii = [0.001 + 0.0001 * k for k in range(types)]
    lines = [
        "units si",
        "atom_style granular",
        "atom_modify map array",
        "boundary f f f",
        "newton off",
        "communicate single vel yes",
        "region box block -0.1 0.1 -0.1 0.1 0 0.3 units box",
        f"create_box {types} box",
        "neighbor 0.002 bin",
        "neigh_modify delay 0",
        f"fix m1 all property/global youngsModulus peratomtype {' '.join(['5.e6'] * types)}",
        f"fix m2 all property/global poissonsRatio peratomtype {' '.join(['0.45'] * types)}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair {types} {' '.join(['0.3'] * types**2)}",
        f"fix m4 all property/global coefficientFriction peratomtypepair {types} {' '.join(['0.5'] * types**2)}",
        "pair_style gran model hertz tangential history",
        "pair_coeff * *",
        "timestep 0.00001",
        "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0",
        "fix zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0",
        "fix xwall1 all wall/gran model hertz tangential history primitive type 1 xplane -0.1",
        "fix xwall2 all wall/gran model hertz tangential history primitive type 1 xplane 0.1",
    ]
    for t, r in enumerate(radii, 1):
        lines.append(f"fix pts{t} all particletemplate/sphere {10001 + 2 * t} atom_type {t} "
                     f"density constant 2500 radius constant {r:.5f}")  # fmt: skip
    names = " ".join(f"pts{t} {1 / types:g}" for t in range(1, types + 1))
    lines += [
        f"fix pdd1 all particledistribution/discrete 15485863 {types} {names}",
        "region bc block -0.09 0.09 -0.09 0.09 0.2 0.29 units box",
        "fix ins all insert/pack seed 32452843 distributiontemplate pdd1 vel constant 0. 0. -1. "
        "insert_every once overlapcheck yes all_in yes volumefraction_region 0.1 region bc",
        "fix integr all nve/sphere",
        "run 1",
    ]
    return "\n".join(lines) + "\n"


def decks() -> dict:
    from check import deck  # benchmarks/check.py's deck

    return {"types20": deck(20), "sizes50": sizes_deck()}


def run(path: Path, *extra, timeout: float):
    """``dtcalc check PATH -f json -q`` with this checkout: (its JSON or None, wall s, CPU s, ended in time)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPYCACHEPREFIX"}
    env["PYTHONPATH"] = str(HERE)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "dtcalc", "check", str(path), "-f", "json", "-q", *extra], stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, text=True, env=env, cwd=path.parent, start_new_session=True,
    )  # fmt: skip
    try:
        out, _ = proc.communicate(timeout=timeout)
        ended = True
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGTERM)  # (the run and its workers: a session of its own)
        out, _ = proc.communicate()
        ended = False
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    data = json.loads(out) if ended and out.strip() else None
    return data, wall, cpu, ended


def stages(path: Path) -> dict:
    """The oblique lane steps of each stage of the tangential half of ``check`` on the deck ``path``, judged in
    this process: the engine's estimate of each job's steps (its lanes' contact time over their step)."""
    import traceback

    import numpy as np

    import dtcalc.sim.oblique as oblique
    import dtcalc.studies.tangential as tangential
    from dtcalc.check import check_deck
    from dtcalc.decks import read_deck

    named = {}  # id of a job -> its stage
    totals: dict[str, list] = {}

    def stage() -> str:
        names = {f.name for f in traceback.extract_stack()}
        for name, label in (("reference_steps", "references"), ("recheck", "re-check"),
                            ("_locate_steps", "locating pass"), ("_fine_scan_steps", "fine scan")):  # fmt: skip
            if name in names:
                return label
        return "deck's step"

    job_class, prepare = tangential.ObliqueJob, oblique._Prepared.__init__

    def tagged(*args, **kwargs):
        job = job_class(*args, **kwargs)
        named[id(job)] = (stage(), job)  # (the job kept: its id stays its own)
        return job

    def counted(self, job, progress):
        prepare(self, job, progress)
        lanes, steps = (self.lanes.size, float(np.sum(self.steps_needed))) if self.lanes.size else (0, 0.0)
        total = totals.setdefault(named.get(id(job), ("other",))[0], [0, 0.0])
        total[0] += lanes
        total[1] += steps

    tangential.ObliqueJob, oblique._Prepared.__init__ = tagged, counted
    try:
        check_deck(read_deck(path.read_text(), path))
    finally:
        tangential.ObliqueJob, oblique._Prepared.__init__ = job_class, prepare
    return totals


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="runs of each, the fastest counted")
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds after which a run is ended")
    parser.add_argument("--deck", choices=("types20", "sizes50"), action="append", help="only this deck")
    parser.add_argument("--stages", action="store_true", help="the lane steps of each stage, judged here")
    parser.add_argument("--workers", type=int, help="DTCALC_WORKERS of every run")
    args = parser.parse_args()
    if args.workers is not None:
        os.environ["DTCALC_WORKERS"] = str(args.workers)
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(HERE / "dtcalc")], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in decks().items():
            if args.deck and name not in args.deck:
                continue
            path = Path(tmp, f"in.{name}")
            path.write_text(text)
            times = {}
            for label, extra in (("--no-friction", ("--no-friction",)), ("friction", ()),
                                 ("--share-sizes", ("--share-sizes",))):  # fmt: skip
                best = None
                for _ in range(max(1, args.repeat)):
                    data, wall, cpu, ended = run(path, *extra, timeout=args.timeout)
                    if best is None or wall < best[1]:
                        best = (data, wall, cpu, ended)
                times[label] = best
            data = times["--no-friction"][0]
            pairs = len(data["pairs"]) if data else "?"
            print(f"{name}: {pairs} pairs")
            _, wall0, cpu0, _ = times["--no-friction"]
            for label, (_data, wall, cpu, ended) in times.items():
                more = "" if ended else ">"
                ratio = f"   friction / no-friction: {more}{wall / wall0:.1f}× wall, {more}{cpu / cpu0:.1f}× CPU"
                ratio = "" if label == "--no-friction" else ratio
                print(f"  {label:14} {more}{wall:7.2f} s wall {more}{cpu:7.2f} s CPU{ratio}")  # fmt: skip
            if args.stages:
                os.environ["DTCALC_WORKERS"] = "1"
                totals = stages(path)
                whole = sum(t[1] for t in totals.values()) or 1.0
                for label, (lanes, steps) in totals.items():
                    print(f"    {label:14} {lanes:9d} lanes {steps:10.3g} lane steps ({100 * steps / whole:4.1f} %)")


if __name__ == "__main__":
    main()
