"""Files written whole or not at all: a temporary file in the same folder, renamed into place."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .errors import FileNotWritable


def write_atomically(
    path: str | os.PathLike, data: str | bytes | None = None, *, writer=None, binary: bool = False
) -> None:
    """Write ``data`` (or call ``writer(file)``; a binary file if ``binary``) to a temporary file
    beside ``path``, then rename it over ``path``. On any error or interruption the temporary file
    is removed and ``path`` is untouched, so no run leaves a truncated file. An error of the file
    system is raised as :class:`~dtcalc.errors.FileNotWritable`."""
    path = Path(path)
    binary = binary or isinstance(data, bytes)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    except OSError as exc:
        raise FileNotWritable(str(path), exc.strerror or str(exc)) from None
    try:
        with os.fdopen(
            fd, "wb" if binary else "w", encoding=None if binary else "utf-8", newline=None if binary else ""
        ) as handle:
            if writer is not None:
                writer(handle)
            else:
                handle.write(data)
        # mkstemp makes the file private; give it the mode a plain open() would (or the old file's)
        try:
            mode = os.stat(path).st_mode & 0o777
        except FileNotFoundError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError) and not isinstance(exc, (BrokenPipeError, FileNotWritable)):
            raise FileNotWritable(str(path), exc.strerror or str(exc)) from None
        raise
