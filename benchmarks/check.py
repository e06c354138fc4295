"""`dtcalc check` on a deck of 20 particle classes and 3 walls.

    python benchmarks/check.py

Writes a LIGGGHTS deck with 20 particle types (radii 2–40 mm, three materials: steel, glass and a
polymer, so that the restitution and friction matrices hold six distinct values) and three walls,
and times `dtcalc check` on it, with friction (the default; target: within 10 s) and without
(--no-friction), and on the first 10 types (target with friction: within 3 s). α of every pair is
simulated in one engine call per model; the tangential half once per dimensionless collision
(everything it depends on, the mass and radius ratios included: dtcalc.check.tangential.tangential_kind),
which on this deck is nearly one per pair (181 collisions of 270 pairs; 55 of 85 on 10 types), all
of them lanes of shared engine calls, a round of the references, scans and judgements one call
(shared out among worker processes, DTCALC_WORKERS, by default one per core: timed with them and
in one process); `--share-sizes` (one per law and material pair, α_t within about 0.4 points) is
timed beside it.

    python benchmarks/check.py --against ../old-checkout [--repeat 3]

times another checkout of dtcalc (its folder holding the ``dtcalc`` package) on the same decks, the
two run in turn, and prints the ratio: the machine's speed drifts by a quarter or more from one
session to the next, so a ratio in the same runs is what compares two releases (a target set in
seconds on one machine is a ratio to the release it was set against). ``--classes 10`` (or 20) times
only that deck, ``--friction-only`` only its runs with friction.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MATERIALS = [(210e9, 0.3, 7800.0), (70e9, 0.22, 2500.0), (3e9, 0.35, 1200.0)]  # E, ν, ρ
RESTITUTION = [[0.75, 0.7, 0.6], [0.7, 0.8, 0.55], [0.6, 0.55, 0.5]]
FRICTION = [[0.3, 0.35, 0.4], [0.35, 0.4, 0.45], [0.4, 0.45, 0.5]]


def deck(types: int = 20) -> str:
    material = [t % 3 for t in range(types)]
    youngs = " ".join(repr(MATERIALS[m][0]) for m in material)
    poisson = " ".join(repr(MATERIALS[m][1]) for m in material)
    matrix = " ".join(repr(RESTITUTION[material[i]][material[j]]) for i in range(types) for j in range(types))
    friction = " ".join(repr(FRICTION[material[i]][material[j]]) for i in range(types) for j in range(types))
    lines = [
        "units si",
        "atom_style granular",
        "region box block -1 1 -1 1 0 1 units box",
        f"create_box {types} box",
        f"fix m1 all property/global youngsModulus peratomtype {youngs}",
        f"fix m2 all property/global poissonsRatio peratomtype {poisson}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair {types} {matrix}",
        f"fix m4 all property/global coefficientFriction peratomtypepair {types} {friction}",
        "pair_style gran model hertz tangential history",
        "pair_coeff * *",
        "timestep 1e-6",
        "fix grav all gravity 9.81 vector 0 0 -1",
    ]
    for t in range(types):
        radius = 0.002 * (t + 1)
        rho = MATERIALS[material[t]][2]
        lines.append(
            f"fix pts{t + 1} all particletemplate/sphere {t + 1} atom_type {t + 1} "
            f"density constant {rho} radius constant {radius!r}"
        )
    names = " ".join(f"pts{t + 1} {1 / types!r}" for t in range(types))
    lines.append(f"fix pdd all particledistribution/discrete 99 {types} {names}")
    for k, (t, plane) in enumerate(((1, "zplane 0"), (2, "xplane -1"), (3, "xplane 1"))):
        lines.append(f"fix w{k} all wall/gran model hertz tangential history primitive type {t} {plane}")
    return "\n".join(lines) + "\n"


HERE = Path(__file__).resolve().parent.parent  # this checkout


def compiled(source):
    """The modules of the checkout ``source`` compiled once, beside their sources (its ``__pycache__``, which
    git ignores), as an install compiles them: every run reads them from there, as it reads numpy's and
    click's from theirs, so that no run pays for compiling (where PYTHONDONTWRITEBYTECODE is set, a source
    checkout would otherwise compile every module it imports at every run)."""
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(Path(source, "dtcalc"))], env=_env(), check=True)


def _env(**extra):
    """This environment for a run, without a PYTHONPYCACHEPREFIX: under one, Python reads no module's
    ``__pycache__``, numpy's neither, and compiles all it imports at every run."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPYCACHEPREFIX"}
    env.update(extra)
    return env


def run(path, *extra, workers=None, source=HERE):
    """``dtcalc check PATH -f json`` with the dtcalc of the checkout ``source``: its JSON and wall time."""
    env = _env(PYTHONPATH=str(source))
    if workers is not None:
        env["DTCALC_WORKERS"] = str(workers)
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "dtcalc", "check", str(path), "-f", "json", *extra], capture_output=True, text=True,
        env=env, cwd=path.parent,
    )  # fmt: skip
    import json

    return json.loads(proc.stdout), time.perf_counter() - start


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", type=Path, help="another checkout of dtcalc, timed in turn with this one")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each, the fastest counted")
    parser.add_argument("--classes", type=int, choices=(10, 20), action="append",
                        help="only the deck of this many particle classes (default: both)")  # fmt: skip
    parser.add_argument("--friction-only", action="store_true", help="only the runs with friction")
    args = parser.parse_args()
    for source in (HERE, *(() if args.against is None else (args.against.resolve(),))):
        compiled(source)
    with tempfile.TemporaryDirectory() as tmp:
        for types, target in ((20, 10.0), (10, 3.0)):
            if args.classes and types not in args.classes:
                continue
            path = Path(tmp, f"in.types{types}")
            path.write_text(deck(types))
            walls = 3
            cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
            runs = (
                ((), f"with friction, {min(8, cores)} workers", target, None),
                ((), "with friction, 1 process", target, 1),
                (("--share-sizes",), "--share-sizes", target, None),
                (("--no-friction",), "--no-friction", None, None),
            )
            for extra, label, goal, workers in runs[:2] if args.friction_only else runs:
                times, theirs = [], []
                for _ in range(max(1, args.repeat)):  # in turn, so that both see the same load
                    data, seconds = run(path, *extra, workers=workers)
                    times.append(seconds)
                    if args.against is not None:
                        theirs.append(run(path, *extra, workers=workers, source=args.against.resolve())[1])
                seconds = min(times)
                goal_text = f"   (target <= {goal:g} s)" if goal else ""
                print(
                    f"dtcalc check {label:26}: {len(data['pairs'])} pairs ({types} classes, {walls} walls) in "
                    f"{seconds:.2f} s{goal_text}"
                )
                if theirs:
                    print(f"  {args.against}: {min(theirs):.2f} s, {min(theirs) / seconds:.2f}× this checkout's time")
                shared = {p["tangential_shared_with"] for p in data["pairs"] if p["tangential_shared_with"]}
                own = sum(1 for p in data["pairs"] if p["tangential_shared_with"] is None and p["alpha_tangential"])
                if data["friction_judged"]:
                    print(f"  tangential collisions simulated: {own} ({len(shared)} of them shared by other pairs)")
                g = data["governing"]
                print(
                    f"  governing: {g['a']} – {g['b']}, accuracy {data['dt_accuracy']:.4g} s, recommended "
                    f"{data['recommended_dt']:.4g} s ({data['limit']}); re-checked: {data['recheck']['passed']}"
                )


if __name__ == "__main__":
    main()
