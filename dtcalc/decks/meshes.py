"""The vertices of a LIGGGHTS ``fix mesh/surface file X.stl`` wall, placed as the engine places them, for the
free fall from the insertion region to the first mesh below it.

LIGGGHTS reads the STL file (input_mesh_tri.cpp ``meshtrifile_stl``: ASCII when the first line's first word is
``solid``, else ``meshtrifile_stl_binary``: an 80-byte header, a uint32 facet count, 50-byte facets of a
normal and three vertices as float32 and a uint16), then applies the fix's ``move``, ``rotate`` and ``scale``
keywords in the order the deck gives them (fix_mesh.cpp, the loop after ``create_mesh``)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

# fix_mesh.cpp rotateMesh: phi*3.14159265/180.0 (its own π, not M_PI)
LIGGGHTS_PI = 3.14159265
BINARY_FACET = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")])


class MeshNotPlaced(Exception):
    """Why a mesh's vertices are not known here (the free fall then ends at the domain floor)."""


def stl_vertices(data: bytes) -> np.ndarray:
    """The vertices (N×3, in the file's numbers) of an STL file's bytes, ASCII or binary, as LIGGGHTS tells them
    apart: ASCII when the first line's first word is ``solid``."""
    first = data.split(b"\n", 1)[0].split()
    if first[:1] == [b"solid"]:
        return _ascii_vertices(data)
    if len(data) < 84:
        raise MeshNotPlaced("neither an ASCII STL file (no 'solid' line) nor a binary one (shorter than 84 bytes)")
    count = int(np.frombuffer(data, "<u4", 1, 80)[0])
    if len(data) < 84 + 50 * count:
        raise MeshNotPlaced(f"a binary STL file of {count} facets, but only {len(data)} bytes long")
    facets = np.frombuffer(data, BINARY_FACET, count, 84)
    return _finite(facets["vertices"].reshape(-1, 3).astype(float))


def _finite(points: np.ndarray) -> np.ndarray:
    if not points.size:
        raise MeshNotPlaced("the STL file has no vertices")
    if not np.isfinite(points).all():
        raise MeshNotPlaced("the STL file has a vertex that is not a finite number")
    return points


def _ascii_vertices(data: bytes) -> np.ndarray:
    out = []
    for n, line in enumerate(data.splitlines(), 1):
        words = line.split()
        if words[:1] == [b"vertex"]:
            try:
                out.append([float(w) for w in words[1:4]])
            except ValueError:
                raise MeshNotPlaced(f"line {n} of the STL file: 'vertex X Y Z' expected") from None
            if len(out[-1]) != 3:
                raise MeshNotPlaced(f"line {n} of the STL file: 'vertex X Y Z' expected")
    return _finite(np.array(out, dtype=float))


def _rotated(points: np.ndarray, axis, degrees: float) -> np.ndarray:
    """multi_node_mesh_I.h ``rotate(dAngle, axis, p)``: the quaternion (cos φ/2, axis·sin φ/2) about the origin,
    with the axis as given (its normalised copy is unused there), so a unit axis is a rotation."""
    phi = degrees * LIGGGHTS_PI / 180.0
    q0, q = math.cos(phi / 2), np.asarray(axis, dtype=float) * math.sin(phi / 2)
    t = 2.0 * np.cross(q, points)  # v' = v + q0·t + q × t, t = 2 q × v (a unit quaternion's rotation)
    return points + q0 * t + np.cross(q, t)


def place(points: np.ndarray, words: list[str], number) -> np.ndarray:
    """``points`` moved, rotated and scaled by the keywords of the fix's words (after ``file X``) in their order;
    ``number(word, what)`` reads a number as the deck reader does."""
    i = 0
    while i < len(words):
        word = words[i]
        if word == "move":
            points = points + np.array([number(w, "move") for w in words[i + 1 : i + 4]])
            i += 4
        elif word == "rotate":
            if words[i + 1 : i + 2] != ["axis"] or words[i + 5 : i + 6] != ["angle"]:
                raise MeshNotPlaced("rotate axis X Y Z angle A expected")
            axis = [number(w, "rotate axis") for w in words[i + 2 : i + 5]]
            if abs(math.sqrt(sum(a * a for a in axis)) - 1.0) > 1e-9:
                raise MeshNotPlaced(
                    f"rotate axis {' '.join(words[i + 2 : i + 5])} is not a unit vector: LIGGGHTS builds its "
                    "quaternion from the axis as written (multi_node_mesh_I.h), which then also stretches the mesh"
                )
            points = _rotated(points, axis, number(words[i + 6], "rotate angle"))
            i += 7
        elif word == "scale":
            points = points * number(words[i + 1], "scale")
            i += 2
        else:
            i += 1
    return points


def mesh_vertices(deck_file: str, words: list[str], number) -> np.ndarray:
    """The placed vertices of the mesh of a ``fix … mesh/surface`` whose words after the style are ``words``
    (``file X …``), the file found beside the deck (or from the working folder, as the engine opens it)."""
    if words[:1] != ["file"] or len(words) < 2:
        raise MeshNotPlaced("not read from a file")
    name = words[1]
    if words[2:].count("region") or "element_exclusion_list" in words[2:]:
        kept = "region" if "region" in words[2:] else "element_exclusion_list"
        raise MeshNotPlaced(f"its {kept} keyword keeps only some of the file's facets")
    if not name.lower().endswith(".stl"):
        raise MeshNotPlaced(f"{name} is not an STL file (dtcalc reads STL meshes)")
    base = Path(deck_file).parent if deck_file != "<stdin>" else Path(".")
    path = base / name if (base / name).is_file() else Path(name)
    try:
        data = path.read_bytes()
    except (OSError, ValueError):  # (ValueError: a NUL in the name)
        raise FileNotFoundError(name) from None
    points = place(stl_vertices(data), words[2:], number)
    if len(points) % 3:
        raise MeshNotPlaced("the STL file's vertices are not triangles")
    return _finite(points)
