"""What a deck's engine knows between commands: the thermo keywords known before a run (step, time, dt,
the box, the atom count), the lines whose values wait for a run, the densities ``set`` gives as a mass, the
speeds ``set`` and ``velocity`` give, and the free fall from the insertion region. Mixed into the reader."""

from __future__ import annotations

import math

import numpy as np


class EngineState:
    """Mixed into :class:`~dtcalc.decks.reader.DeckReader`: it reads the attributes the reader sets."""

    def after_run(self, args):
        """``run N``: step and time move on as the engine's do (``upto``: to step N)."""
        thermo = self.pre.thermo
        try:
            n = float(args[0])
        except (IndexError, ValueError):
            return
        if "step" in thermo:
            start = thermo["step"]
            thermo["step"] = n if "upto" in args[1:] else start + n
            if "time" in thermo and "dt" in thermo:
                thermo["time"] += (thermo["step"] - start) * thermo["dt"]
        if self.inserting:
            thermo.pop("atoms", None)

    def box_thermo(self):
        """xlo … zhi and lx, ly, lz of the box (in the deck's units), as thermo keywords."""
        if self.box is None:
            return
        bounds = [self.deck_units(b, "length") for b in self.box[0]]
        for k, axis in enumerate("xyz"):
            lo, hi = bounds[2 * k], bounds[2 * k + 1]
            self.pre.thermo.update({f"{axis}lo": lo, f"{axis}hi": hi, f"l{axis}": hi - lo})
        self.pre.thermo["vol"] = math.prod(bounds[2 * k + 1] - bounds[2 * k] for k in range(self.dimension))

    def fall_height(self):
        """(height, where, what) of the free fall: from the top of the insertion region to the first plane wall
        below it, else to the domain floor; over the domain height where no insertion region is read."""
        box = self.box or next(iter(self.regions.values()), None)
        axis, down = self.gravity_axis, self.gravity_down
        regions = [(self.regions[name], name) for name, _ in self.insertion_regions if name in self.regions]
        if not regions:
            if box is None:
                return None
            bounds, bwhere = box
            return abs(bounds[2 * axis + 1] - bounds[2 * axis]), bwhere
        sign = 1.0 if down else -1.0  # heights measured against gravity
        (bounds, rwhere), name = max(regions, key=lambda r: sign * r[0][0][2 * axis + (1 if down else 0)])
        top = sign * bounds[2 * axis + (1 if down else 0)]
        bottom = sign * bounds[2 * axis + (0 if down else 1)]
        below = [(sign * p, f"the wall {label}") for a, p, label in self.planes if a == axis and sign * p <= bottom]
        meshes, unread = self.meshes_below(axis, sign, bounds)
        if below or meshes:
            stop, label = max(below + meshes)
            what = f"from the top of the insertion region {name} to {label} below it,"
        elif box is not None:
            stop = sign * box[0][2 * axis + (0 if down else 1)]
            why = "".join(f"; {u}" for u in unread)
            what = f"from the top of the insertion region {name} to the domain floor (no plane wall below it{why}),"
        else:
            return None
        return top - stop, rwhere, what

    def meshes_below(self, axis, sign, bounds):
        """[(height, label)] of each mesh a wall/gran uses: the highest vertex below the region ``bounds`` of its
        facets under the region (their extent across gravity overlaps the region's; heights measured against
        gravity), and why the other meshes' heights are not known."""
        bottom = sign * bounds[2 * axis + (0 if sign > 0 else 1)]
        found, unread = [], []
        for fid in dict.fromkeys(w.label[: -len("(mesh)")] for w in self.walls if w.label.endswith("(mesh)")):
            points = self.mesh_points.get(fid)
            if points is None or isinstance(points, str):
                unread.append(f"mesh {fid}: {points}" if points else "the meshes' heights are not read")
                continue
            facets = points.reshape(-1, 3, 3)
            under = np.ones(len(facets), dtype=bool)
            for k in {0, 1, 2} - {axis}:
                lo, hi = facets[:, :, k].min(axis=1), facets[:, :, k].max(axis=1)
                under &= (lo <= bounds[2 * k + 1]) & (hi >= bounds[2 * k])
            heights = sign * facets[under][:, :, axis].ravel()
            heights = heights[heights <= bottom]
            if heights.size:
                found.append((float(heights.max()), f"the mesh {fid} (its highest point under the region)"))
        return found, list(dict.fromkeys(unread))

    def density_of(self, t: int, radius: float):
        """The density of type ``t``'s spheres of ``radius``, and where it was set (None: not set): from
        ``set … density``, or a mass or a disc's areal density turned into the density of a sphere of that mass."""
        entry = self.densities.get(t) or self.densities.get(0)
        if entry is None or len(entry) == 2:
            return entry
        value, where, key = entry
        volume = 4.0 / 3.0 * math.pi * radius**3
        mass = value if key == "mass" else value * math.pi * radius * radius
        self.notes.append(f"{where}: set … {key}: judged as spheres of radius {radius:g} and mass {mass:g} "
                          f"(density {mass / volume:g})")  # fmt: skip
        return mass / volume, where

    def set_speed(self):
        """The largest speed of the velocities given by ``set … vx vy vz`` and ``velocity GROUP set`` relative to
        each other or to a body at rest (a wall, a particle given no velocity)."""
        vectors = list(self.set_velocities.values())
        if not vectors:
            return
        best, where = 0.0, vectors[0][3]
        for i, a in enumerate(vectors):
            for b in [[0.0, 0.0, 0.0, a[3]], *vectors[i + 1 :]]:
                speed = math.sqrt(sum((a[k] - b[k]) ** 2 for k in range(3)))
                if speed > best:
                    best, where = speed, a[3]
        if best > 0:
            kinds = " and ".join(dict.fromkeys(v[4] for v in vectors))
            source = kinds if len(vectors) == 1 else f"{kinds} velocities, the largest relative speed"
            self.speeds.append((best, f"{source} ({where})", "particle"))
