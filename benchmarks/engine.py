"""The collision engine against a compiled loop doing the same work.

    python benchmarks/engine.py [--lanes 20000] [--repeat 3]

20,000 onset phases of one Hertz–Mindlin collision (Table 1, R = 3 cm, v = 0.5 m/s,
Δt = contact time (eq 17) / 2000, velocity Verlet, overlap end; about 4.7e7 lane-steps),
run by dtcalc.sim.headon.collide and by a C loop (gcc -O3) that advances all lanes together,
step by step. Both give the same restitutions (checked); the ratio of their best times
is printed (target: ≤ 3). Also: `verify` at the paper's step against `hertz --format value`
(target ≤ 2x), and `solve` at its defaults (target: a few seconds).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from dtcalc import Body, Pair, hertz_step
from dtcalc.relations import paper_law
from dtcalc.sim.headon import collide

C_SOURCE = r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

/* velocity Verlet, Hertz–Mindlin normal force, all lanes advanced together */
int main(int argc, char **argv) {
    int n = atoi(argv[1]);
    double v = atof(argv[2]), dt = atof(argv[3]), k = atof(argv[4]), c = atof(argv[5]), m = atof(argv[6]);
    double *d = malloc(n * sizeof *d), *u = malloc(n * sizeof *u), *a = malloc(n * sizeof *a);
    double *u_end = malloc(n * sizeof *u_end);
    int *active = malloc(n * sizeof *active);
    double h = 0.5 * dt, kk = -k / m * h, ck = -c / m * h;
    for (int i = 0; i < n; i++) {
        d[i] = -((double)i / n) * v * dt; u[i] = v; a[i] = 0.0; active[i] = i;
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    long lane_steps = 0;
    int live = n;
    for (int step = 1; live > 0; step++) {
        int kept = 0;
        for (int j = 0; j < live; j++) {
            int i = active[j];
            double ui = u[i] + a[i];
            double di = d[i] + ui * dt;
            double ai = 0.0;
            if (di > 0.0) {
                double s = sqrt(di), q = sqrt(s);
                ai = kk * di * s + ck * q * ui;
            }
            ui += ai;
            d[i] = di; u[i] = ui; a[i] = ai;
            if (step > 1 && di <= 0.0) u_end[i] = ui; else active[kept++] = i;
        }
        lane_steps += live;
        live = kept;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double mean = 0.0;
    for (int i = 0; i < n; i++) mean += -u_end[i] / v;
    printf("%.17g %ld %.9f\n", mean / n, lane_steps, (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec));
    return 0;
}
"""


def best_of(repeat, fn):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return min(times), result


def command_time(args, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "dtcalc", *args], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lanes", type=int, default=20_000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    pair = Pair(Body(radius=0.03))
    paper = hertz_step(pair, velocity=0.5)
    dt = paper.contact_time / 2000
    law = paper_law("hertz", pair, 0.75)
    phases = np.arange(args.lanes) / args.lanes

    t_numpy, result = best_of(args.repeat, lambda: collide(law, 0.5, dt, integrator="verlet", onset_phase=phases))
    lane_steps = int(np.sum(result.steps_in_contact + 1))

    gcc = shutil.which("gcc")
    if gcc is None:
        print("gcc not found: no compiled baseline")
        return

    def run_c(flags):
        with tempfile.TemporaryDirectory() as tmp:
            src, exe = Path(tmp, "loop.c"), Path(tmp, "loop")
            src.write_text(C_SOURCE)
            subprocess.run([gcc, *flags, "-o", str(exe), str(src), "-lm"], check=True)
            best, mean, steps = float("inf"), None, None
            for _ in range(args.repeat):
                out = subprocess.run(
                    [
                        str(exe),
                        str(args.lanes),
                        "0.5",
                        repr(dt),
                        repr(float(law.stiffness)),
                        repr(float(law.damping)),
                        repr(float(law.effective_mass)),
                    ],
                    check=True,
                    capture_output=True,
                    text=True,
                ).stdout.split()
                mean, steps, best = float(out[0]), int(out[1]), min(best, float(out[2]))
        return best, mean, steps

    print(f"engine: {args.lanes} onset phases, Hertz–Mindlin, velocity Verlet, dt = contact time / 2000")
    print(f"  numpy engine                    {t_numpy:8.3f} s   {lane_steps:.3e} lane-steps")
    for flags in (["-O3"], ["-O3", "-march=native", "-fno-math-errno"]):
        t_c, c_mean, c_steps = run_c(flags)
        agree = abs(c_mean - float(np.mean(result.restitution_sim))) / c_mean
        label = "C loop (gcc " + " ".join(flags) + ")"
        print(f"  {label:32}{t_c:8.3f} s   {c_steps:.3e} lane-steps, mean restitution agrees to {agree:.1e}")
        print(f"  {'ratio numpy / C':32}{t_numpy / t_c:8.2f}" + ("     (target <= 3)" if flags == ["-O3"] else ""))

    base = ["-r", "0.03", "-v", "0.5", "--error", "5"]
    t_value = command_time(["hertz", *base, "--format", "value"], 10)
    t_verify = command_time(["verify", "hertz", *base, "--format", "value"], 10)
    print(
        f"verify at the paper's step: {t_verify * 1e3:.0f} ms, hertz --format value: {t_value * 1e3:.0f} ms, "
        f"ratio {t_verify / t_value:.2f}   (target <= 2)"
    )
    t_solve = command_time(["solve", "hertz", *base, "--format", "value"], 3)
    print(f"solve hertz at its defaults (64 phases, verlet): {t_solve:.2f} s")


if __name__ == "__main__":
    main()
