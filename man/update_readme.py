"""Fill the ```console blocks of README.md with the real output of their commands.

    python man/update_readme.py          # rewrite README.md
    python man/update_readme.py --check  # exit 1 if README.md is stale

Each block is "$ dtcalc ..." followed by what that command prints on stdout
(a pipe, not a terminal: no colour). tests/test_docs.py runs --check's logic.
"""

from __future__ import annotations

import contextlib
import io
import re
import shlex
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

README = Path(__file__).resolve().parent.parent / "README.md"
BLOCK = re.compile(r"```console\n\$ (dtcalc [^\n]*)\n(.*?)```", re.S)


def output_of(command: str) -> str:
    from dtcalc.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        main(shlex.split(command)[1:])
    return out.getvalue()


def updated(text: str) -> str:
    def fill(match: re.Match) -> str:
        command = match.group(1)
        return f"```console\n$ {command}\n{output_of(command)}```"

    return BLOCK.sub(fill, text)


def main() -> int:
    text = README.read_text()
    new = updated(text)
    if "--check" in sys.argv:
        if new != text:
            print("README.md is stale: run python man/update_readme.py", file=sys.stderr)
            return 1
        return 0
    README.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
