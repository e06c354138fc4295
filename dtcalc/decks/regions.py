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
- ``cone``: its side −2r of the local radius r at the contact, from inside *and from outside*
  (region_cone.cpp writes −2·(radiuslo + (z − lo)·(radiushi − radiuslo)/(hi − lo)) in surface_exterior
  too, LAMMPS' own sign, matched here); its end caps flat. The radius varies along the side, from
  radiuslo to radiushi, and the side is judged at both ends, two pairs. At the narrow end R* =
  R·2r/(2r − R) is largest; a larger R* stiffens the Hertzian spring (k ∝ √R*), so the contact is
  shortest there (ΔT ∝ R*^(−1/5)) and the accuracy step, which scales with ΔT, is the narrow end's. α
  at the deck's own step is not monotone in R* (a 0.5 σ sphere at 1 σ/τ, Δt = 0.001 τ: 9.1, 4.2 and
  5.9 % at R_w = −4, −10, −40), so a radius between the ends may do worse at that step than either;
  what is judged is the two ends;
- every other style (prism, ellipsoid, …): refused.

A concave surface narrower than the particle (|R_w| ≤ R: R* < 0, and LAMMPS' √(δ·R*) is not a number)
is refused by check.

``open N`` removes a face (cylinder and cone: 1 the lo cap, 2 the hi cap, 3 the side).
"""

from __future__ import annotations

import math

from .._record import Record

FLAT = None  # a surface's curvature: None flat, else the signed radius LAMMPS passes
REGION_ARGS = {"block": 6, "plane": 6, "cylinder": 6, "sphere": 4, "cone": 7}
REGION_KEYWORDS = {"side": 1, "units": 1, "move": 3, "rotate": 7, "open": 1}
REGION_USAGE = {"block": "XLO XHI YLO YHI ZLO ZHI", "plane": "PX PY PZ NX NY NZ", "cylinder": "DIM C1 C2 RADIUS LO HI",
                "sphere": "X Y Z RADIUS", "cone": "DIM C1 C2 RADLO RADHI LO HI"}  # fmt: skip


def _member_count(args) -> int | None:
    """The count N of a ``region ID union|intersect N …`` command's regions, or None where it is no number."""
    try:
        return int(args[2])
    except (IndexError, ValueError):
        return None


def cut_short(args) -> str | None:
    """Why a ``region ID STYLE …`` command's words (``args`` after ``region``) are too few for its style, or
    None. Both engines refuse such a line where it stands, whatever reads the region later (LAMMPS
    src/region.cpp and region_union.cpp: "Illegal region command"; LIGGGHTS src/region_block.cpp reads past
    the words it was given: "Expected floating point parameter"), so it is refused wherever it appears. A
    keyword among the style's own words (``block 0 1 0 1 units box``) is a line cut short too."""
    if len(args) < 2 or args[1] == "delete":
        return None
    name, style = args[0], args[1]
    if style in ("union", "intersect"):
        n = _member_count(args)
        if n is None or n < 1 or len(args) < 3 + n:
            return f"region {name} {style}: N REG-ID1 … REG-IDN expected (N names after the count N), found " + (
                " ".join(args[2:]) or "nothing"
            )
        return None
    if style not in REGION_USAGE:
        return None
    body = args[2 : 2 + REGION_ARGS[style]]
    given = next((k for k, w in enumerate(body) if w in REGION_KEYWORDS), len(body))
    if given < REGION_ARGS[style]:
        return (f"region {name} {style}: {REGION_USAGE[style]} expected ({REGION_ARGS[style]} values), found "
                f"{given}{': ' + ' '.join(body[:given]) if given else ''}")  # fmt: skip
    return None


class Region(Record):
    """One ``region`` command: its style, its arguments (words), ``inside`` (side in), the faces it
    opens, its motion (the words of ``move v_x v_y v_z`` / ``rotate v_θ Px Py Pz Rx Ry Rz``, or ()), and
    where it was defined. The lengths among its words are in the deck's units, those given in lattice
    units multiplied by the spacing (:func:`read_region`); a ``move``'s displacements are in box units
    whatever the region's (measured in LAMMPS: region.cpp scales a rotation's point, not a move's variables)."""

    _fields = ("name", "style", "args", "inside", "open_faces", "motion", "where")
    __slots__ = _fields

    @property
    def moving(self) -> bool:
        return bool(self.motion)


class Surface(Record):
    """A surface a particle meets: its words for the pair's label, and the signed radius of curvature
    the region passes into the law (None: flat)."""

    _fields = ("words", "curvature")
    __slots__ = _fields


LENGTHS = {"block": range(6), "plane": range(3), "cylinder": range(1, 6), "sphere": range(4),
           "cone": range(1, 7)}  # fmt: skip  # which of a style's words are lengths (region_*.cpp scale these)


def read_region(args, where, scale: float = 1.0) -> Region | None:
    """The :class:`Region` of a ``region ID STYLE …`` command's words (``args`` after ``region``), or None
    where it is not one (``region ID delete``); its lengths given in lattice units of spacing ``scale``
    (1: box units) multiplied by it, as LAMMPS' region.cpp does (a plane's normal, a rotation's axis and any
    word that is no number are left as they are)."""
    if len(args) < 2 or args[1] == "delete":
        return None
    name, style = args[0], args[1]
    if style in ("union", "intersect"):
        n = _member_count(args)
        if n is None:
            return Region(name, style, (), True, (), False, where)
        body, rest = tuple(args[3 : 3 + n]), args[3 + n :]
    else:
        count = REGION_ARGS.get(style, 0)
        body, rest = tuple(args[2 : 2 + count]), args[2 + count :]
        if scale != 1.0:
            body = tuple(_scaled(w, scale) if k in LENGTHS.get(style, ()) else w for k, w in enumerate(body))
    inside, faces, motion = True, [], []
    i = 0
    while i < len(rest):
        word = rest[i]
        if word == "side" and i + 1 < len(rest):
            inside = rest[i + 1] != "out"
        elif word == "open" and i + 1 < len(rest):
            faces.append(rest[i + 1])
        elif word in ("move", "rotate"):
            words = list(rest[i : i + 1 + REGION_KEYWORDS[word]])
            if word == "rotate" and scale != 1.0:  # the point about which it turns is a position
                words[2:5] = [_scaled(w, scale) for w in words[2:5]]
            motion.append(tuple(words))
        i += 1 + REGION_KEYWORDS.get(word, 0)
    return Region(name, style, body, inside, tuple(faces), tuple(motion), where)


def _scaled(word: str, scale: float) -> str:
    """A length's word in lattice units as the deck's units (a word that is no number as it is)."""
    try:
        value = float(word)
    except ValueError:
        return word
    return repr(value * scale) if math.isfinite(value) else word


def farthest_from_axis(region: Region, regions: dict, point, axis, box, length) -> float:
    """The largest distance from the line through ``point`` along ``axis`` (a unit vector) of a point of
    ``region`` a particle can meet (a bound where the exact one is not simple: a cylinder's or cone's cap
    circles sampled every degree, a plane's extent is the domain ``box``'s)."""

    def distance(q):
        d = [q[k] - point[k] for k in range(3)]
        along = sum(d[k] * axis[k] for k in range(3))
        return math.sqrt(max(sum(x * x for x in d) - along * along, 0.0))

    def corners(bounds):
        return [(x, y, z) for x in bounds[0:2] for y in bounds[2:4] for z in bounds[4:6]]

    def boxed():
        if box is None:
            raise ValueError(f"region {region.name}: a moving {region.style} with no domain box to bound it")
        return max(distance(q) for q in corners(box))

    style, args = region.style, region.args
    try:
        if style == "block":
            return max(distance(q) for q in corners([length(w, f"region {region.name} block") for w in args]))
        if style == "sphere":
            centre = [length(w, f"region {region.name} sphere") for w in args[:3]]
            return distance(centre) + length(args[3], f"region {region.name} sphere radius")
        if style in ("cylinder", "cone"):
            dim = "xyz".index(args[0])
            c1, c2 = (length(w, f"region {region.name} {style}") for w in args[1:3])
            words = args[3:5] if style == "cone" else args[3:4] * 2
            radii = [length(w, f"region {region.name} {style}") for w in words]
            ends = [length(w, f"region {region.name} {style}") for w in args[-2:]]
            out = 0.0
            others = [k for k in range(3) if k != dim]
            for end, r in zip(ends, radii, strict=True):
                for degree in range(360):
                    q = [0.0, 0.0, 0.0]
                    q[dim] = end
                    q[others[0]] = c1 + r * math.cos(math.radians(degree))
                    q[others[1]] = c2 + r * math.sin(math.radians(degree))
                    out = max(out, distance(q))
            return out
    except ValueError as exc:
        if "INF" in str(exc) or "EDGE" in str(exc) or "not a number" in str(exc):
            return boxed()
        raise
    if style in ("union", "intersect"):
        reach = [farthest_from_axis(regions[n], regions, point, axis, box, length) for n in args if n in regions]
        if not reach:
            return boxed()
        return max(reach) if style == "union" else min(reach)  # an intersection lies within each of its parts
    return boxed()  # a plane, or a style dtcalc does not bound: the domain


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
        if len(region.args) < 7:
            raise ValueError(f"region {name} cone: DIM C1 C2 RADLO RADHI LO HI expected")
        radii = [length(w, f"region {name} cone radius") for w in region.args[3:5]]
        out = []
        if "3" not in region.open_faces:  # region_cone.cpp: −2·(local radius), inside and outside alike
            ends = sorted(zip(radii, region.args[3:5], ("lo", "hi"), strict=True))
            for (radius, words, end), which in zip(ends, ("narrow", "wide"), strict=True):
                out.append(Surface(f"{name} cone's {which} end ({end}) r={words}, {side}", -2.0 * radius))
        if not {"1", "2"} <= set(region.open_faces):
            out.append(Surface(f"{name} cone caps, flat", FLAT))
        return out
    raise ValueError(f"region {name} {style}: dtcalc reads the curvature of block, plane, cylinder, sphere and "
                     "cone regions and their unions and intersections")  # fmt: skip


def merged(surfaces: list[Surface]) -> list[Surface]:
    """The surfaces with equal curvature as one (their words joined): one judged pair each."""
    out: dict = {}
    for s in surfaces:
        out.setdefault(s.curvature, []).append(s.words)
    return [Surface("; ".join(dict.fromkeys(words)), curvature) for curvature, words in out.items()]


__all__ = [
    "FLAT", "Region", "Surface", "cut_short", "farthest_from_axis", "merged", "read_region", "surfaces_of",
]  # fmt: skip
