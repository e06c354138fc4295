"""`dtcalc check DECK --format json` with this checkout and another, with 1 worker and with 2, in pairs.

    python benchmarks/workers.py --against /tmp/old-checkout [--repeat 3] [--classes 10] [DECK ...]

For each deck (default: the project's two seven-pair decks, tests/decks/mill.liggghts and
tests/decks/conveyor.liggghts; ``--classes 10`` adds the ten-class deck of benchmarks/check.py, alone
where no deck is named) and each of DTCALC_WORKERS=1 and 2, runs both checkouts in turn ``--repeat``
times (the one that goes first alternates, so that both see the same load), says whether their JSON is
the same to the byte, and prints each pair's wall and CPU times and their ratios (the other checkout's
time over this one's) and the median ratios (the CPU time counts the workers' only where the run waited
for them: the old hand-made scheduler did not wait for its last children).
No target: a ratio in the same runs is what compares two checkouts on a machine whose speed drifts, and
a loaded machine's single runs swing by a quarter or more.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent  # this checkout
DECKS = [HERE / "tests" / "decks" / "mill.liggghts", HERE / "tests" / "decks" / "conveyor.liggghts"]


def run(deck: Path, source: Path, workers: int) -> tuple[str, float, float]:
    """The JSON ``dtcalc check`` prints on ``deck`` with the dtcalc of ``source``, its wall time and the CPU
    time of it and the workers it waited for (the CPU time is the steadier on a loaded machine)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPYCACHEPREFIX"}
    env.update(PYTHONPATH=str(source), DTCALC_WORKERS=str(workers), DTCALC_QUIET="1")
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "dtcalc", "check", str(deck), "--format", "json"],
        capture_output=True, text=True, env=env, cwd=deck.parent,
    )  # fmt: skip
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return done.stdout, wall, after.ru_utime + after.ru_stime - cpu.ru_utime - cpu.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("decks", nargs="*", type=Path, help="decks to check (default: mill and conveyor)")
    parser.add_argument("--against", type=Path, required=True, help="the other checkout (its folder holds dtcalc)")
    parser.add_argument("--repeat", type=int, default=3, help="pairs of runs per deck and worker count")
    parser.add_argument("--classes", type=int, choices=(10, 20), help="add benchmarks/check.py's deck of this many")
    args = parser.parse_args()
    other = args.against.resolve()
    for source in (HERE, other):  # (compiled once, as an install is: no run pays for it)
        subprocess.run([sys.executable, "-m", "compileall", "-q", str(source / "dtcalc")], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        decks = [deck.resolve() for deck in args.decks] or ([] if args.classes else list(DECKS))
        if args.classes:
            sys.path.insert(0, str(HERE / "benchmarks"))
            from check import deck as synthetic

            decks.append(Path(tmp, f"in.types{args.classes}"))
            decks[-1].write_text(synthetic(args.classes))
        for deck in decks:
            for workers in (1, 2):
                ratios, cpu_ratios, same = [], [], True
                for k in range(max(1, args.repeat)):
                    order = (HERE, other) if k % 2 == 0 else (other, HERE)
                    outcome = {source: run(deck, source, workers) for source in order}
                    (mine, t_mine, c_mine), (theirs, t_theirs, c_theirs) = outcome[HERE], outcome[other]
                    same = same and mine == theirs and bool(mine)
                    ratios.append(t_theirs / t_mine)
                    cpu_ratios.append(c_theirs / c_mine)
                    print(
                        f"  {deck.name} DTCALC_WORKERS={workers}: this {t_mine:.2f} s ({c_mine:.2f} s CPU), other "
                        f"{t_theirs:.2f} s ({c_theirs:.2f} s CPU): ratio {ratios[-1]:.2f} (CPU {cpu_ratios[-1]:.2f})"
                    )
                print(
                    f"{deck.name} DTCALC_WORKERS={workers}: median ratio (other / this) "
                    f"{statistics.median(ratios):.2f} wall, {statistics.median(cpu_ratios):.2f} CPU, over "
                    f"{len(ratios)} pairs; JSON identical: {same}"
                )


if __name__ == "__main__":
    main()
