"""Record what dtcalc prints on the project's decks and documented examples, or compare with a record.

A refactor promises "outputs unchanged"; this is how it is shown. ``record DIR`` runs every command
below (stdout, stderr and the exit status of each) and writes them under DIR; ``compare DIR`` runs
the commands recorded in DIR again and lists every one whose stdout, stderr or exit status differs.

    python benchmarks/outputs.py record /tmp/before      # on the old checkout
    python benchmarks/outputs.py compare /tmp/before     # on the new one: exit 1 on any difference

The commands: ``check`` of every deck in tests/decks and of LAMMPS' shipped granular examples (when
installed) in json, table and value formats, with 1 worker and with 2, and every README and man-page
console example. Run from the top of the checkout to test (its dtcalc is the one run, by the
interpreter that runs this script); COLUMNS is fixed at 80. ``compare DIR WORD`` compares only the
recorded commands that contain WORD.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path.cwd()
EXAMPLES = Path("/usr/share/lammps/examples")


def _decks() -> list[str]:
    ours = (ROOT / "tests" / "decks").iterdir()
    decks = sorted(str(p.relative_to(ROOT)) for p in ours if p.suffix in {".liggghts", ".lammps"})
    for folder in ("granular", "granregion", "pour"):
        where = EXAMPLES / folder
        if where.is_dir():
            decks += sorted(str(p) for p in where.glob("in.*"))
    return decks


def _examples() -> list[str]:
    """The ``$ dtcalc …`` lines of the README and of the man page's examples."""
    lines = []
    for source in (ROOT / "README.md", ROOT / "man" / "dtcalc.1"):
        if source.exists():
            for line in source.read_text().splitlines():
                line = line.replace("\\-", "-").replace("\\(aq", "'")
                m = re.match(r"^(?:\$|\\\$)\s+(dtcalc\s.*)$", line)
                if m:
                    lines.append(m.group(1).strip())
    return list(dict.fromkeys(lines))


def commands() -> list[tuple[str, dict]]:
    out = []
    for deck in _decks():
        for fmt in ("json", "table", "value"):
            for workers in ("1", "2"):
                if fmt != "json" and workers == "2":
                    continue
                out.append((f"dtcalc check {shlex.quote(deck)} --format {fmt}", {"DTCALC_WORKERS": workers}))
    out.append(("dtcalc solve hertz -r 3cm -v 0.5 --friction 0.3 -f json", {}))
    out += [(line, {}) for line in _examples()]
    return out


def run(command: str, env_extra: dict) -> dict:
    env = dict(os.environ, COLUMNS="80", **env_extra)
    env.pop("FORCE_COLOR", None)
    args = shlex.split(command)
    args[0:1] = [sys.executable, "-m", "dtcalc"]
    done = subprocess.run(
        args, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600, stdin=subprocess.DEVNULL
    )
    return {
        "command": command,
        "env": env_extra,
        "status": done.returncode,
        "stdout": done.stdout,
        "stderr": done.stderr,
    }


def _name(command: str, env_extra: dict) -> str:
    return hashlib.sha1((command + json.dumps(env_extra, sort_keys=True)).encode()).hexdigest()[:16] + ".json"


def record(folder: Path) -> int:
    folder.mkdir(parents=True, exist_ok=True)
    for command, env_extra in commands():
        (folder / _name(command, env_extra)).write_text(json.dumps(run(command, env_extra), indent=1))
    print(f"recorded {len(list(folder.glob('*.json')))} outputs in {folder}")
    return 0


def compare(folder: Path, only: str = "") -> int:
    differ = 0
    recorded = [json.loads(path.read_text()) for path in sorted(folder.glob("*.json"))]
    recorded = [before for before in recorded if only in before["command"]]
    for before in recorded:
        now = run(before["command"], before["env"])
        changed = [k for k in ("status", "stdout", "stderr") if before[k] != now[k]]
        if changed:
            differ += 1
            print(f"DIFFERS ({', '.join(changed)}): {before['command']}  {before['env'] or ''}")
    print(f"{len(recorded) - differ} of {len(recorded)} outputs identical")
    return 1 if differ else 0


if __name__ == "__main__":
    if len(sys.argv) not in {3, 4} or sys.argv[1] not in {"record", "compare"}:
        sys.exit("usage: python benchmarks/outputs.py record DIR | compare DIR [WORD]")
    if sys.argv[1] == "record":
        sys.exit(record(Path(sys.argv[2])))
    sys.exit(compare(Path(sys.argv[2]), *sys.argv[3:]))
