"""LAMMPS ``region`` commands, and the surfaces a particle meets on a ``fix wall/gran/region`` wall.

A region wall's law sees the region's radius of curvature at each contact: fix_wall_gran_region.cpp
passes ``region->contact[ic].radius`` into the Hertzian routines of fix_wall_gran.cpp, where R* =
R·R_w/(R + R_w) (R_w = 0 there means flat). What each region passes (LAMMPS 29 Sep 2021, read in
src/region_*.cpp and measured with a sphere against each surface, tests/test_lammps_regions.py):

- ``block`` and ``plane``: every face flat (0);
- ``cylinder``: its side −2r from inside (``side in``), +2r from outside — twice the radius, LAMMPS'
  approximation of a surface curved one way only; its end caps flat;
- ``sphere``: −r from inside, +r from outside;
- ``union`` and ``intersect``: their sub-regions' own contacts, each sub-region's side flipped where
  the compound region is ``side out`` (region_union.cpp, region_intersect.cpp);
- ``cone``: refused — its side's curvature in LAMMPS 29 Sep 2021 is not −2r of the local radius (a
  sphere met head-on where the cone's radius is 11 behaves as R_w = −34.4), and dtcalc has no rule that
  reproduces it;
- every other style (prism, ellipsoid, …): refused.

``open N`` removes a face (cylinder and cone: 1 the lo cap, 2 the hi cap, 3 the side).
"""

from __future__ import annotations

from .._record import Record

FLAT = None  # a surface's curvature: None flat, else the signed radius LAMMPS passes
REGION_ARGS = {"block": 6, "plane": 6, "cylinder": 6, "sphere": 4, "cone": 7}
REGION_KEYWORDS = {"side": 1, "units": 1, "move": 3, "rotate": 7, "open": 1}


class Region(Record):
    """One ``region`` command: its style, its arguments (words), ``inside`` (side in), the faces it
    opens, whether it moves (``move``/``rotate``), and where it was defined."""

    _fields = ("name", "style", "args", "inside", "open_faces", "moving", "where")
    __slots__ = _fields


class Surface(Record):
    """A surface a particle meets: its words for the pair's label, and the signed radius of curvature
    the region passes into the law (None: flat)."""

    _fields = ("words", "curvature")
    __slots__ = _fields


def read_region(args, where) -> Region | None:
    """The :class:`Region` of a ``region ID STYLE …`` command's words (``args`` after ``region``), or None
    where it is not one (``region ID delete``)."""
    if len(args) < 2 or args[1] == "delete":
        return None
    name, style = args[0], args[1]
    if style in ("union", "intersect"):
        try:
            n = int(args[2])
        except (IndexError, ValueError):
            return Region(name, style, (), True, (), False, where)
        body, rest = tuple(args[3 : 3 + n]), args[3 + n :]
    else:
        count = REGION_ARGS.get(style, 0)
        body, rest = tuple(args[2 : 2 + count]), args[2 + count :]
    inside, faces, moving = True, [], False
    i = 0
    while i < len(rest):
        word = rest[i]
        if word == "side" and i + 1 < len(rest):
            inside = rest[i + 1] != "out"
        elif word == "open" and i + 1 < len(rest):
            faces.append(rest[i + 1])
        elif word in ("move", "rotate"):
            moving = True
        i += 1 + REGION_KEYWORDS.get(word, 0)
    return Region(name, style, body, inside, tuple(faces), moving, where)


def surfaces_of(regions: dict, name: str, length, flip: bool = False, seen=()) -> list[Surface]:
    """Every surface of region ``name`` a particle can meet, with the curvature LAMMPS passes for it.

    ``length(word, what)`` reads a length (the deck's units into SI); ``flip`` is set inside a compound
    region that is ``side out``. Raises ValueError with the reason where a surface cannot be judged."""
    if name not in regions:
        raise ValueError(f"region {name} is not defined before the wall")
    if name in seen:
        raise ValueError(f"region {name} contains itself")
    region = regions[name]
    inside = region.inside != flip
    side = "inside" if inside else "outside"
    style = region.style
    if style in ("union", "intersect"):
        if not region.args:
            raise ValueError(f"region {name} {style}: its sub-regions are not read")
        out = []
        for sub in region.args:
            out += surfaces_of(regions, sub, length, flip=not inside, seen=(*seen, name))
        return out
    if style in ("block", "plane"):
        return [Surface(f"{name} {style}, flat", FLAT)]
    if style == "cylinder":
        if len(region.args) < 6:
            raise ValueError(f"region {name} cylinder: DIM C1 C2 RADIUS LO HI expected")
        radius = length(region.args[3], f"region {name} cylinder radius")
        out = []
        if "3" not in region.open_faces:  # region_cylinder.cpp: contact.radius = ∓2·radius on the side
            out.append(Surface(f"{name} cylinder r={region.args[3]}, {side}", (-2.0 if inside else 2.0) * radius))
        if not {"1", "2"} <= set(region.open_faces):
            out.append(Surface(f"{name} cylinder caps, flat", FLAT))
        return out
    if style == "sphere":
        if len(region.args) < 4:
            raise ValueError(f"region {name} sphere: X Y Z RADIUS expected")
        radius = length(region.args[3], f"region {name} sphere radius")
        return [Surface(f"{name} sphere r={region.args[3]}, {side}", (-1.0 if inside else 1.0) * radius)]  # ∓r
    if style == "cone":
        raise ValueError(f"region {name} cone: LAMMPS 29 Sep 2021 passes its side a radius of curvature that is not "
                         "−2r of the local radius (measured), which dtcalc does not reproduce")  # fmt: skip
    raise ValueError(f"region {name} {style}: dtcalc reads the curvature of block, plane, cylinder and sphere "
                     "regions and their unions and intersections")  # fmt: skip


def merged(surfaces: list[Surface]) -> list[Surface]:
    """The surfaces with equal curvature as one (their words joined): one judged pair each."""
    out: dict = {}
    for s in surfaces:
        out.setdefault(s.curvature, []).append(s.words)
    return [Surface("; ".join(dict.fromkeys(words)), curvature) for curvature, words in out.items()]


__all__ = ["FLAT", "Region", "Surface", "merged", "read_region", "surfaces_of"]
