"""Output (dtcalc/output): every JSON key declared in fields, views found by record class, table units
taken from fields."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import dtcalc_once

from dtcalc.output.fields import FIELDS

ROOT = Path(__file__).resolve().parent.parent
PUBLISHED = json.loads((ROOT / "tests" / "published_keys.json").read_text())["invocations"]

# beside the published invocations, the laws and states whose JSON carries keys of its own
MORE = {
    name: args.split()
    for name, args in {
        "verify dmt": "verify dmt -r 0.03 -v 0.5 --surface-energy 0.5 --damping tsuji --dt 1us",
        "verify jkr": "verify jkr -r 0.03 -v 0.5 --surface-energy 0.5 --damping tsuji --dt 1us",
        "verify sjkr": "verify hertz -r 0.03 -v 0.5 --cohesion sjkr --cohesion-energy-density 1e5 --dt 1us "
        "--contact-end force",
        "verify mass_velocity": "verify linear -r 0.03 -k 1e6 --damping mass_velocity --damping-coefficient 50 "
        "--dt 1us",
        "verify unstable": "verify hertz -r 0.03 -v 0.5 --dt 100us",
        "verify spin lammps": "verify linear -r 0.03 --angle 45 --friction 0.5 --spin-a 3 --sliding lammps",
        "solve jkr": "solve jkr -r 0.03 -v 0.5 --surface-energy 0.5 --damping tsuji --onset-phases 4",
        "check lj": "check tests/decks/lj.liggghts --no-friction",
    }.items()
}
INVOCATIONS = {**{name: case["args"] for name, case in PUBLISHED.items()}, **MORE}


def undeclared(data, parent=None, path="") -> list[str]:
    """The keys of ``data`` (nested ones too, as dotted paths) that have no entry in FIELDS: a key by its
    name or as ``parent.key``; the names inside a map (a field with ``keys``) are data, their values
    are walked."""
    missing = []
    if isinstance(data, list):
        for item in data:
            missing += undeclared(item, parent, path + "[]")
        return missing
    if not isinstance(data, dict):
        return missing
    for key, value in data.items():
        where = f"{path}.{key}" if path else key
        field = (parent is not None and FIELDS.get(f"{parent}.{key}")) or FIELDS.get(key)
        if field is None:
            missing.append(where)
            continue
        if getattr(field, "keys", None) and isinstance(value, dict):  # a map: model → …, quantity → …
            for name, item in value.items():
                missing += undeclared(item, key, f"{where}.{name}")
        else:
            missing += undeclared(value, key, where)
    return missing


@pytest.mark.slow
@pytest.mark.xdist_group("invocations")  # (test_published_keys reads the same JSON: one worker, one run)
@pytest.mark.parametrize("name", sorted(INVOCATIONS))
def test_every_json_key_is_declared_in_fields(monkeypatch, name):
    monkeypatch.chdir(ROOT)
    run = dtcalc_once(*INVOCATIONS[name], "--format", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    assert data, "no JSON"
    missing = sorted(set(undeclared(data)))
    assert not missing, f"{name}: JSON keys with no entry in dtcalc/output/fields.py: {missing}"


def test_every_published_key_is_declared():
    """The keys published so far (tests/published_keys.json), aliases included, each have a field."""
    missing = set()
    for case in PUBLISHED.values():
        for path in case["keys"]:
            parts = [part for part in path.replace("[]", "").split(".") if part]
            for parent, key in zip([None, *parts[:-1]], parts, strict=True):
                known = (parent is not None and FIELDS.get(f"{parent}.{key}")) or FIELDS.get(key)
                is_map_entry = parent is not None and getattr(FIELDS.get(parent), "keys", None)
                if known is None and not is_map_entry:
                    missing.add(path)
    assert not missing, sorted(missing)


def test_a_field_converts_to_the_unit_it_names():
    from dtcalc.output.fields import TABLE_UNITS, display

    for key, field in FIELDS.items():
        assert field.label, key
        if field.shown_in is not None:
            assert (field.unit, field.shown_in) in TABLE_UNITS, key
    assert display("dt", 2.5e-6) == ("2.5", "µs")
    assert display("radius", 0.03) == ("30", "mm")
    assert display("youngs", 210e9) == ("210", "GPa")


def test_the_json_keys_page_is_current():
    import runpy

    reference = runpy.run_path(str(ROOT / "man" / "json_keys.py"))["reference"]
    page = (ROOT / "docs" / "json-keys.md").read_text()
    assert page == reference(), "regenerate: python man/json_keys.py > docs/json-keys.md"
    assert all(f"| `{key}` |" in page for key in FIELDS)


# ---------------------------------------------------------------- views found by class


def test_a_record_is_rendered_by_its_class_not_its_name():
    """A class that is only named like a record is not rendered as one (dispatch once went by name)."""
    from dtcalc.output import render

    class StepResult:  # same name as dtcalc.relations.StepResult
        dt = 1e-6

        def as_dict(self):
            return {"dt": self.dt}

    with pytest.raises(TypeError, match="no view is registered for"):
        render(StepResult(), "value")


def test_a_subclass_is_rendered_as_its_base(dtcalc):
    from dtcalc.bodies import Body, Pair
    from dtcalc.output import render
    from dtcalc.relations import StepResult, hertz_step

    result = hertz_step(Pair(Body(radius=0.03)), 0.5, 5.0, 0.75)

    class Annotated(StepResult):
        __slots__ = ()

    annotated = Annotated(*(getattr(result, name) for name in StepResult._fields))
    expected = dtcalc("hertz", "-r", "0.03", "-v", "0.5", "-f", "value").stdout
    assert render(annotated, "value") == render(result, "value") == expected


def test_a_new_record_needs_only_its_view():
    """Registering a view is all a new record needs: render and the formats --format offers follow it."""
    from dtcalc._record import Record
    from dtcalc.output import formats_of, render, view
    from dtcalc.output.tables import View

    class Drop(Record):
        _fields = ("dt", "height")
        __slots__ = _fields

        def as_dict(self):
            return {"dt": self.dt, "height": self.height}

    @view(Drop, value=lambda r: r.dt)
    def drop_view(r):
        return View("drop", [("Result", ["dt"])], r.as_dict())

    assert formats_of(Drop) == ("table", "json", "csv", "value")
    drop = Drop(2.5e-6, 1.0)
    assert render(drop, "value") == "2.5e-06\n"
    assert json.loads(render(drop, "json")) == {"dt": 2.5e-6, "height": 1.0}
    table = render(drop, "table")
    assert "time step" in table and "2.5" in table and "µs" in table
    with pytest.raises(ValueError, match="cannot be rendered as lammps"):
        render(drop, "lammps")


def test_the_step_commands_load_no_other_view():
    """`dtcalc hertz` renders without importing the studies' views (nor numpy or rich for its value)."""
    code = (
        "import sys; from dtcalc.cli import main; main(['hertz', '-r', '0.03', '-v', '0.5', '-f', 'value']); "
        "print(sorted(m for m in ('dtcalc.output.simulate', 'dtcalc.output.studies', 'dtcalc.output.check', "
        "'numpy', 'rich') if m in sys.modules))"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert run.stdout.splitlines()[-1] == "[]"


# ---------------------------------------------------------------- table units come from fields


def _with_unit(field, unit):
    from dtcalc.output.fields import Field

    return Field(field.label, field.symbol, unit)


def test_table_rows_take_their_unit_from_fields(dtcalc, monkeypatch):
    """Give a field another unit and the tables follow: no view writes that unit itself."""
    from dtcalc.output import fields

    oblique = ["verify", "hertz", "-r", "0.03", "-v", "0.5", "--angle", "30", "--friction", "0.3", "-q"]
    before = dtcalc(*oblique, "--format", "table").stdout
    units = re.compile(r"│ (N·s|rad/s|kg·m/s|1/s) +│")  # a unit cell of the table
    assert units.findall(before).count("N·s") == 3 and units.findall(before).count("rad/s") == 4
    for key in ("tangential_impulse", "tangential_impulse_ref", "normal_impulse_ref"):
        monkeypatch.setitem(fields.FIELDS, key, _with_unit(fields.FIELDS[key], "kg·m/s"))
    for key in ("a_spin", "a_spin_ref", "b_spin", "b_spin_ref"):
        monkeypatch.setitem(fields.FIELDS, key, _with_unit(fields.FIELDS[key], "1/s"))
    after = dtcalc(*oblique, "--format", "table").stdout
    assert sorted(units.findall(after)) == ["1/s"] * 4 + ["kg·m/s"] * 3


def test_grid_headers_take_their_unit_from_fields(dtcalc, monkeypatch):
    from dtcalc.output import fields

    args = ["oblique", "hertz", "-r", "0.03", "-v", "0.5", "--friction", "0.3", "--angles", "10", "-q"]
    monkeypatch.setenv("COLUMNS", "160")
    assert "ω_a (rad/s)" in dtcalc(*args).stdout
    monkeypatch.setitem(fields.FIELDS, "a_spin", _with_unit(fields.FIELDS["a_spin"], "1/s"))
    assert "ω_a (1/s)" in dtcalc(*args).stdout
