"""Cross-checks against the current LAMMPS release (pip's ``lammps[mpi]``, 22 Jul 2025, GRANULAR package):
the laws that exist only there (``damping coeff_restitution``), run in that engine on a deck of the corpus.

The binary: ``DTCALC_LAMMPS_2025`` (the path of its ``lmp``; .ci/run installs it); its venv's lib/ on
``LD_LIBRARY_PATH`` for MPICH's libmpi. Where it is missing the test is skipped, loudly."""

from __future__ import annotations

import json
import os
import shlex
import subprocess
from pathlib import Path

import pytest

CORPUS = Path(__file__).resolve().parent / "corpus"
LMP_2025 = Path(os.environ.get("DTCALC_LAMMPS_2025", "/nonexistent/lmp"))

pytestmark = [
    pytest.mark.lammps,
    pytest.mark.skipif(
        not LMP_2025.is_file(),
        reason=f"LAMMPS 2025 NOT INSTALLED ({LMP_2025}): pip install 'lammps[mpi]'; the cross-check did not run",
    ),
]


def run_lammps_2025(deck: Path, tmp_path: Path) -> str:
    lib = LMP_2025.parent.parent / "lib"
    env = {**os.environ, "LD_LIBRARY_PATH": f"{lib}:{os.environ.get('LD_LIBRARY_PATH', '')}", "OMP_NUM_THREADS": "1"}
    run = subprocess.run([str(LMP_2025), "-in", str(deck), "-log", "none"], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=300, check=False)  # fmt: skip
    assert run.returncode == 0 and "ERROR" not in run.stdout, run.stdout[-2000:] + run.stderr[-2000:]
    assert "LAMMPS (" in run.stdout
    return run.stdout


def test_coeff_restitution_rebound_matches_lammps_2025(dtcalc, tmp_path):
    deck = CORPUS / "restitution_2025.lammps"
    out = run_lammps_2025(deck, tmp_path)
    rows = [line.split() for line in out.splitlines() if len(line.split()) == 5 and line.split()[0].isdigit()]
    step, _ke, dz, _v1, _v2 = (float(w) for w in rows[-1])  # thermo: step ke v_dz c_v1 c_v2, after the collision
    assert step == 20000
    e_lammps = -dz / 2.0  # the beads met at 2 m/s
    assert e_lammps == pytest.approx(0.8, rel=1e-4)  # the engine gives the restitution it was asked for
    run = dtcalc("check", str(deck), "-f", "json")
    assert run.exit_code == 0, run.stderr
    (pair,) = json.loads(run.stdout)["pairs"]
    assert pair["restitution"] == pytest.approx(e_lammps, rel=1e-5)  # dtcalc's law, converged, is the engine's


def test_coeff_restitution_on_a_wall_rebounds_as_verify_simulates_it(dtcalc, tmp_path):
    # fix wall/gran granular hertz/material … damping coeff_restitution zplane: a bead shot at the plate touching it
    deck = CORPUS / "wall_restitution_2025.lammps"
    out = run_lammps_2025(deck, tmp_path)
    rows = [line.split() for line in out.splitlines() if len(line.split()) == 2 and line.split()[0].isdigit()]
    step, vz = (float(w) for w in rows[-1])  # thermo: step c_vz (%.17g), long after the bead left the plate
    assert step == 2000 and vz > 0
    e_lammps = vz / 1.0  # shot at 1 m/s
    data = json.loads(dtcalc("check", str(deck), "-f", "json").stdout)
    (wall,) = [p for p in data["pairs"] if p["b"] == "plate(wall)"]
    words = shlex.split(wall["verify_command"])
    assert "--wall" in words and words[words.index("--dt") + 1] == "1e-06"
    at = words.index("--onset-phases")
    words[at : at + 2] = ["--onset-phase", "0"]  # touching at the start, as in the deck
    sim = json.loads(dtcalc(*words[1:], "-f", "json", "-q").stdout)
    # the same steps of the same law: LAMMPS' gran_sub_mod_damping.cpp coeff_restitution on the wall's contact
    assert sim["restitution_sim"] == pytest.approx(e_lammps, rel=1e-9)
    assert wall["restitution"] == pytest.approx(0.8, rel=1e-5)  # converged in the step: the restitution asked for
