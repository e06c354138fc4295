"""``read_data``: the particles of a LAMMPS data file (atom styles sphere and granular)."""

from __future__ import annotations

import math

from .records import Where

SPHERE_STYLES = ("sphere", "granular")  # columns: atom-ID atom-type diameter density x y z
HEADER_SECTIONS = ("Atoms", "Velocities", "Masses", "Bonds", "Angles", "Dihedrals", "Impropers", "Ellipsoids",
                   "Lines", "Triangles", "Bodies", "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs")  # fmt: skip


def read_data_file(reader, where: Where, name: str, text: str) -> None:
    """Add the data file's particles (per type: judged at its smallest diameter and density), its box
    and its largest speed to ``reader``."""
    lines = text.splitlines()
    section, style = None, None
    per_type: dict[int, list] = {}
    vmax, count = 0.0, 0
    box = [None] * 6
    for number, raw in enumerate(lines[1:], 2):  # the first line is a title
        line = raw.split("#", 1)[0].strip()
        comment = raw.split("#", 1)[1].strip() if "#" in raw else ""
        if not line:
            continue
        head = line.split()[0]
        if head in {s.split()[0] for s in HEADER_SECTIONS} and not line[0].isdigit() and not line[0] == "-":
            section = line
            if section == "Atoms":
                style = comment or reader.atom_style
                if style not in SPHERE_STYLES:
                    reader.fail(where, f"read_data {name}:{number}: Atoms of style {style}: dtcalc reads the "
                                "diameters of atom styles sphere and granular")  # fmt: skip
            continue
        words = line.split()
        if section is None:
            for lo_hi, k in (("xlo xhi", 0), ("ylo yhi", 2), ("zlo zhi", 4)):
                if line.endswith(lo_hi) and len(words) == 4:
                    box[k], box[k + 1] = (reader.number(w, where, f"read_data {name}:{number}") for w in words[:2])
            continue
        if section == "Atoms":
            if len(words) < 7:
                reader.fail(where, f"read_data {name}:{number}: an Atoms line of style {style} has 7 columns "
                            f"(id type diameter density x y z), found {len(words)}")  # fmt: skip
            t = reader.integer(words[1], where, f"read_data {name}:{number}: atom type")
            d = reader.number(words[2], where, f"read_data {name}:{number}: diameter")
            rho = reader.number(words[3], where, f"read_data {name}:{number}: density")
            if d <= 0 or rho <= 0:
                reader.fail(where, f"read_data {name}:{number}: diameter {d:g} and density {rho:g}: a sphere "
                            "of positive size and density expected")  # fmt: skip
            per_type.setdefault(t, []).append((d, rho))
            count += 1
        elif section == "Velocities":
            if len(words) < 4:
                reader.fail(where, f"read_data {name}:{number}: a Velocities line has id vx vy vz, found "
                            f"{len(words)} columns")  # fmt: skip
            v = [reader.number(w, where, f"read_data {name}:{number}: velocity") for w in words[1:4]]
            vmax = max(vmax, math.sqrt(sum(x * x for x in v)))
    if not per_type:
        reader.fail(where, f"read_data {name}: no Atoms section")
    for t, sizes in sorted(per_type.items()):
        d = min(s[0] for s in sizes)
        rho = min(s[1] for s in sizes)
        note = ""
        if len({s for s in sizes}) > 1:
            note = f"read_data: {len(sizes)} particles, judged at the smallest diameter and density"
        reader.add_class(t, reader.si(d / 2, "length"), reader.si(rho, "density"), where, note)
    if vmax > 0:
        reader.speeds.append((reader.si(vmax, "velocity"), f"read_data {name} Velocities, the largest ({where})",
                              "particle"))  # fmt: skip
    if all(b is not None for b in box) and reader.box is None:
        reader.box = ([reader.si(b, "length") for b in box], where)
        reader.box_thermo()
    reader.pre.thermo["atoms"] = float(count)
    reader.notes.append(f"{where}: read_data {name}: {count} particles of {len(per_type)} type(s)")
    reader.ignore("read_data (its particles read)")
