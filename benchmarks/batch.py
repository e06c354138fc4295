"""`dtcalc batch` over a million particle classes against a hand-written pure-Python loop.

    python benchmarks/batch.py [--rows 1000000] [--repeat 3]

The loop reads the CSV with the csv module, evaluates eq 23 per row with math and
writes every input column, contact_time, dt, c_dt with csv.writer; dtcalc writes more (the step solved
for velocity Verlet, the recommended one and what governs: one shared solve, and more columns to write).
Both run as commands, start-up included, alternately; the best times and their ratio
are printed (target: dtcalc at least 2x faster). The two outputs' dt columns are
compared too (the loop's dt with dtcalc's dt_paper).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

LOOP = """
import csv, math, sys
with open(sys.argv[1], newline="") as f, open(sys.argv[2], "w", newline="") as out:
    reader = csv.reader(f)
    writer = csv.writer(out, lineterminator="\\n")
    header = next(reader)
    writer.writerow(header + ["contact_time", "dt", "c_dt"])
    ri, vi = header.index("radius"), header.index("velocity")
    rho, e, nu, alpha = 8000.0, 210e9, 0.3, 5.0
    g = e / (2 * (1 + nu))
    for row in reader:
        r, v = float(row[ri]), float(row[vi])
        gamma = 9 / (16 * r) * ((1 - nu) / g) ** 2          # eq 18
        m = 4 / 3 * math.pi * r**3 * rho
        base = (25 * gamma * m * m / (64 * v)) ** 0.2        # eq 17
        dt = base * (0.3854 + alpha) / 142.049               # eq 23
        ct = 2.9432 * base
        writer.writerow(row + [repr(ct), repr(dt), repr(dt / ct)])
"""


def timed(cmd) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    rng = np.random.default_rng(2026)
    radius = rng.uniform(0.01, 0.1, args.rows).tolist()
    velocity = rng.uniform(0.5, 10.0, args.rows).tolist()
    with tempfile.TemporaryDirectory() as tmp:
        classes = Path(tmp, "classes.csv")
        classes.write_text(
            "radius,velocity\n" + "".join(f"{r!r},{v!r}\n" for r, v in zip(radius, velocity, strict=True))
        )
        loop = Path(tmp, "loop.py")
        loop.write_text(LOOP)
        ours, theirs = Path(tmp, "dtcalc.csv"), Path(tmp, "loop.csv")
        t_ours, t_loop = [], []
        for _ in range(args.repeat):
            t_loop.append(timed([sys.executable, str(loop), str(classes), str(theirs)]))
            t_ours.append(timed([sys.executable, "-m", "dtcalc", "batch", str(classes), "--output", str(ours)]))
        paper = ours.read_text().split("\n", 1)[0].split(",").index("dt_paper")  # batch's dt is the solved step
        a = np.loadtxt(ours, delimiter=",", skiprows=1, usecols=paper)
        b = np.loadtxt(theirs, delimiter=",", skiprows=1, usecols=3)
        worst = float(np.max(np.abs(a - b) / b))
    print(f"batch over {args.rows:,} classes (Hertz–Mindlin, eq 23), best of {args.repeat}")
    print(f"  pure-Python loop (csv + math)  {min(t_loop):7.2f} s")
    print(f"  dtcalc batch                   {min(t_ours):7.2f} s")
    print(f"  speed-up                       {min(t_loop) / min(t_ours):7.2f}x   (target >= 2)")
    print(f"  dt columns agree to {worst:.1e} relative")


if __name__ == "__main__":
    main()
