"""``python -m dtcalc``."""

from .cli import run

run()
