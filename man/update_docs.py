"""Fill the ```console blocks of README.md and docs/ with the real output of their commands.

    python man/update_docs.py          # rewrite README.md and docs/**/*.md where stale
    python man/update_docs.py --check  # exit 1 if one of them is stale

Each block is "$ dtcalc ..." followed by what that command prints on stdout
(a pipe, not a terminal: no colour, 80 columns). The blocks between
<!-- paper:NAME --> and <!-- /paper --> are filled from dtcalc.paper (the citation,
the equations), the one place they are written. tests/test_docs.py runs --check's logic
on every page, and checks that every `$ dtcalc` line is in such a block.
"""

from __future__ import annotations

import contextlib
import io
import re
import shlex
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

ROOT = Path(__file__).resolve().parent.parent
BLOCK = re.compile(r"```console\n\$ (dtcalc [^\n]*)\n(.*?)```", re.S)
PAPER = re.compile(r"<!-- paper:(\w+) -->\n(.*?)<!-- /paper -->", re.S)


def paper_block(name: str) -> str:
    from dtcalc import paper

    if name == "citation":
        title = f"*{paper.TITLE}* ({paper.TITLE_PERSIAN})"
        return f"{paper.AUTHORS}, {title}, {paper.INSTITUTION}; in Persian, {paper.YEAR}.\n"
    if name == "equations":
        rows = ["| eq | relation | what it is |", "|---|---|---|"]
        rows += [f"| {n} | {rel} | {what} |" for n, rel, what in paper.EQUATIONS]
        return "\n".join(rows) + "\n"
    raise KeyError(name)


def output_of(command: str) -> str:
    import os

    from dtcalc.cli import main

    out, err = io.StringIO(), io.StringIO()
    columns = os.environ.pop("COLUMNS", None)  # tables as a pipe shows them: 80 columns
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            main(shlex.split(command)[1:])
    finally:
        if columns is not None:
            os.environ["COLUMNS"] = columns
    return out.getvalue()


def updated(text: str) -> str:
    def fill(match: re.Match) -> str:
        command = match.group(1)
        return f"```console\n$ {command}\n{output_of(command)}```"

    def fill_paper(match: re.Match) -> str:
        return f"<!-- paper:{match.group(1)} -->\n{paper_block(match.group(1))}<!-- /paper -->"

    return PAPER.sub(fill_paper, BLOCK.sub(fill, text))


def pages() -> list[Path]:
    """README.md and every page under docs/, the files whose examples are run."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]


def main() -> int:
    stale = []
    for page in pages():
        text = page.read_text()
        new = updated(text)
        if new != text:
            stale.append(page.relative_to(ROOT))
            if "--check" not in sys.argv:
                page.write_text(new)
    if "--check" in sys.argv and stale:
        for name in stale:
            print(f"{name} is stale: run python man/update_docs.py", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
