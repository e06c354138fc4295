"""LAMMPS' own commands: ``pair_style granular`` and ``gran/*`` (and ``hybrid`` with one granular
sub-style), ``pair_coeff``, ``fix wall/gran`` and ``wall/gran/region`` walls, ``fix pour``."""

from __future__ import annotations

import math

from ..errors import BadInputFile
from .laws import CURVATURE_FREE
from .reader import is_number, keywords
from .records import ContactDescription, DeckWall, PairLaw
from .regions import farthest_from_axis, merged, surfaces_of

GRAN_STYLES = ("gran/hooke", "gran/hooke/history", "gran/hertz/history")
GRAN_USAGE = "KN KT GAMMAN GAMMAT XMU DAMPFLAG"
# pair granular: the normal models and their numbers of coefficients
NORMAL = {"hooke": ("kn", "damping"), "hertz": ("kn", "damping"), "hertz/material": ("youngs", "damping", "poisson"),
          "dmt": ("youngs", "damping", "poisson", "surface_energy"),
          "jkr": ("youngs", "damping", "poisson", "surface_energy")}  # fmt: skip
# (coeff_restitution: LAMMPS 2023+, the damping giving a restitution, gran_sub_mod_damping.cpp)
DAMPING = {"velocity": "mass/time", "mass_velocity": "1/time", "viscoelastic": "1/(time*length)", "tsuji": None,
           "coeff_restitution": None}  # fmt: skip
HEAT = {"none": 0, "area": 1, "radius": 1}  # LAMMPS 2023+ pair granular `heat` models: their coefficients
TANGENTIAL = {"linear_nohistory": ("damping_ratio", "friction"), "linear_history": ("kt", "damping_ratio", "friction"),
              "mindlin": ("kt", "damping_ratio", "friction"), "mindlin_rescale": ("kt", "damping_ratio", "friction"),
              "mindlin/force": ("kt", "damping_ratio", "friction"),
              "mindlin_rescale/force": ("kt", "damping_ratio", "friction")}  # fmt: skip
ROLLING = {"sds": 3}
TWISTING = {"marshall": 0, "sds": 3}
WALL_STYLES = {"xplane": 2, "yplane": 2, "zplane": 2, "zcylinder": 1, "region": 1}
WALL_KEYWORDS = {"wiggle": 3, "shear": 2, "contacts": 0, "temperature": 1, "heat_flux": 1}


def _region_names(regions, name, seen=()) -> set:
    """The region ``name`` and every sub-region of it."""
    region = regions.get(name)
    if region is None or name in seen:
        return {name}
    out = {name}
    if region.style in ("union", "intersect"):
        for sub in region.args:
            out |= _region_names(regions, sub, (*seen, name))
    return out


class LammpsCommands:
    """Mixed into the reader: the commands of LAMMPS decks."""

    # -- pair styles

    def lammps_pair_style(self, where, args):
        style = args[0]
        self.engine = "lammps"
        if style == "granular":
            self.pair_style = PairLaw("lammps", "granular", {}, where)
        elif style in GRAN_STYLES:
            contact, coeffs = self.gran_law(where, args[1:], f"pair_style {style}", style)
            self.pair_style = PairLaw("lammps", "hooke" if "hooke" in style else "hertz/history", coeffs, where)
            self.pair_contact = contact
        elif style in ("hybrid", "hybrid/overlay", "hybrid/scaled"):
            names = [w for w in args[1:] if not is_number(w) and w not in ("NULL", "limit_damping")]
            granular = [n for n in names if n in GRAN_STYLES or n == "granular"]
            if len(granular) != 1:
                self.fail(where, f"pair_style {style}: one granular sub-style expected, found {len(granular)}")
            for other in names:
                if other not in granular:
                    self.unknown(where, f"pair_style {style} sub-style {other}")
            sub = granular[0]
            self.lammps_pair_style(where, args[args.index(sub) :])
            law = self.pair_style
            self.pair_style = PairLaw("lammps", law.model, {**law.coefficients, "hybrid": style}, where)
        elif style.startswith("gran"):
            self.fail(where, f"pair_style {style}: dtcalc reads gran/hooke, gran/hooke/history, gran/hertz/history "
                      "and granular")  # fmt: skip
        else:
            self.fail(where, f"pair_style {style}: not a granular pair style; dtcalc judges contacts of spheres")

    def gran_law(self, where, words, what, style):
        """kn kt γn γt xmu dampflag of gran/hooke* and gran/hertz/history (NULL: kt = 2/7·kn, γt = ½γn)."""
        self.need(where, words, 6, f"{what}: {GRAN_USAGE}")
        hertz = "hertz" in style
        kind = "pressure" if hertz else "stiffness"
        kn = self.si(self.positive(words[0], where, "kn"), kind)
        kt = 2.0 / 7.0 * kn if words[1] == "NULL" else self.si(self.number(words[1], where, "kt"), kind)
        gamman = self.si(self.number(words[2], where, "gamman"), "1/time")
        gammat = 0.5 * gamman if words[3] == "NULL" else self.si(self.number(words[3], where, "gammat"), "1/time")
        mu = self.number(words[4], where, "xmu")
        flag = self.integer(words[5], where, "dampflag")
        if gamman < 0 or kt < 0 or gammat < 0 or mu < 0 or flag not in (0, 1):
            self.fail(where, f"{what}: kt, γn, γt and xmu must be ≥ 0, dampflag 0 or 1")
        contact = ContactDescription(
            what, "hertz/history" if hertz else "hooke", {"kn": kn}, "mass_velocity", gamman,
            "linear_nohistory" if style == "gran/hooke" else "history", {"kt": kt, "gammat": gammat,
                                                                          "dampflag": flag}, mu, None, None, (), where,
            words[6:7] == ["limit_damping"],  # the pair style's keyword (its wall's is read by the wall fix)
        )  # fmt: skip
        return contact, {"kn": kn, "gamman": gamman, "friction": mu}

    def c_pair_coeff(self, where, args):
        if self.pair_style is None:
            self.fail(where, "pair_coeff before pair_style")
        self.need(where, args, 2, "pair_coeff I J …")
        types = [self.type_range(t, where) for t in args[:2]]
        if self.pair_style.engine == "liggghts":
            return None  # LIGGGHTS' `pair_coeff * *` carries no coefficients
        words = args[2:]
        if "hybrid" in self.pair_style.coefficients and words[:1] and words[0] in (*GRAN_STYLES, "granular"):
            words = words[1:]
        if self.pair_style.model != "granular":
            return None  # gran/hooke* and gran/hertz/history: the pair style's coefficients for every pair
        self.need(where, words, 1, "pair_coeff I J NORMAL-MODEL …")
        model, coeffs, contact = self.granular_law(where, words, f"pair_coeff {args[0]} {args[1]} {words[0]}")
        self.coeff_rules.append((types[0], types[1], (model, coeffs, where), contact))
        return None

    def resolve_pair_coeffs(self, types):
        """Each pair of the classes' types gets the last pair_coeff whose I J cover it (wildcards are not
        expanded over every type the box declares, only over the types that have particles)."""
        for i in types:
            for j in types:
                if j < i:
                    continue
                for ri, rj, law, contact in reversed(self.coeff_rules):
                    if (i in ri and j in rj) or (j in ri and i in rj):
                        self.granular_coeffs[(i, j)] = law
                        self.contacts[(i, j)] = contact
                        break

    def granular_law(self, where, words, what):
        """(model, coefficients, ContactDescription) of a LAMMPS ``granular`` law: the normal model and its
        coefficients, then ``damping``, ``tangential``, ``rolling``, ``twisting`` and ``limit_damping``."""
        model = words[0]
        if model not in NORMAL:
            self.fail(where, f"{what}: the normal model {model} is not one of LAMMPS' {', '.join(NORMAL)}")
        names = NORMAL[model]
        self.need(where, words[1:], len(names), f"{what}: {' '.join(n.upper() for n in names)}")
        raw = {n: self.number(w, where, f"{model} {n}") for n, w in zip(names, words[1 : 1 + len(names)], strict=True)}
        damping, tangential, tangential_coeffs, not_judged = "viscoelastic", None, {}, []
        i = 1 + len(names)
        while i < len(words):
            word = words[i]
            if word == "damping":
                self.need(where, words[i + 1 :], 1, "damping velocity|mass_velocity|viscoelastic|tsuji")
                damping = words[i + 1]
                if damping not in DAMPING:
                    self.fail(where, f"{what}: damping {damping}: LAMMPS' {', '.join(DAMPING)}")
                i += 2
            elif word == "tangential":
                self.need(where, words[i + 1 :], 1, f"tangential {'|'.join(TANGENTIAL)} …")
                tangential = words[i + 1]
                if tangential not in TANGENTIAL:
                    self.fail(where, f"{what}: tangential {tangential}: LAMMPS' {', '.join(TANGENTIAL)}")
                tnames = TANGENTIAL[tangential]
                values = words[i + 2 : i + 2 + len(tnames)]
                self.need(where, values, len(tnames), f"tangential {tangential} {' '.join(n.upper() for n in tnames)}")
                for n, w in zip(tnames, values, strict=True):
                    tangential_coeffs[n] = None if (w == "NULL" and n == "kt") else self.number(w, where, n)
                i += 2 + len(tnames)
            elif word in ("rolling", "twisting"):
                table = ROLLING if word == "rolling" else TWISTING
                self.need(where, words[i + 1 :], 1, f"{word} {'|'.join(table)} …")
                sub = words[i + 1]
                if sub not in table:
                    self.fail(where, f"{what}: {word} {sub}: LAMMPS' {', '.join(table)}")
                self.need(where, words[i + 2 :], table[sub], f"{word} {sub}: {table[sub]} coefficients")
                for w in words[i + 2 : i + 2 + table[sub]]:
                    self.number(w, where, f"{word} {sub}")
                not_judged.append(f"{word} {sub}")
                self.not_judged.setdefault(f"{word} {sub}", None)
                i += 2 + table[sub]
            elif word == "heat":
                i = self.granular_heat(where, words, i, what)
            elif word == "limit_damping":
                i += 1
            else:
                self.fail(where, f"{what}: {word} is not a keyword of pair granular (damping, tangential, rolling, "
                          "twisting, limit_damping)")  # fmt: skip
        if tangential is None:
            self.fail(where, f"{what}: a tangential model is required (LAMMPS: tangential linear_history …)")
        kind = {"kn": "stiffness" if model == "hooke" else "pressure", "youngs": "pressure", "poisson": None,
                "surface_energy": "surface energy", "damping": DAMPING[damping]}  # fmt: skip
        normal = {n: (self.si(v, kind[n]) if kind[n] else v) for n, v in raw.items()}
        if normal.get("youngs", 1) <= 0 or normal.get("kn", 1) <= 0 or normal["damping"] < 0:
            self.fail(where, f"{what}: the stiffness must be > 0 and the damping ≥ 0")
        if "poisson" in normal and not -1 < normal["poisson"] <= 0.5:
            self.fail(where, f"{what}: Poisson's ratio {normal['poisson']:g} out of (−1, 0.5]")
        self.restitution_damping(where, what, model, damping, normal["damping"])
        if tangential_coeffs.get("kt") is not None:
            tangential_coeffs["kt"] = self.si(tangential_coeffs["kt"], "stiffness" if "linear" in tangential else
                                              "pressure")  # fmt: skip
        friction = tangential_coeffs.get("friction")
        contact = ContactDescription(
            what, {"hertz": "hertz/kn"}.get(model, model), {k: v for k, v in normal.items() if k != "damping"},
            damping, normal["damping"], tangential, tangential_coeffs, friction,
            model if model in ("dmt", "jkr") else None, None, tuple(not_judged), where, "limit_damping" in words,
        )  # fmt: skip
        return model, dict(normal), contact  # (the contact is the law: dtcalc.decks.laws reads it alone)

    def granular_heat(self, where, words, i, what) -> int:
        """``heat none|area K|radius K`` (LAMMPS 2023+, gran_sub_mod_heat.cpp): heat transfer, read and ignored as
        heat is; the index after it."""
        self.need(where, words[i + 1 :], 1, "heat none|area|radius …")
        if words[i + 1] not in HEAT:
            self.fail(where, f"{what}: heat {words[i + 1]}: LAMMPS' {', '.join(HEAT)}")
        self.need(where, words[i + 2 :], HEAT[words[i + 1]], f"heat {words[i + 1]} coefficients")
        self.ignore("heat transfer (pair granular heat)")
        return i + 2 + HEAT[words[i + 1]]

    def restitution_damping(self, where, what, model, damping, value):
        """The dampings whose coefficient is a restitution: tsuji in [0, 1]; coeff_restitution in (0, 1], with
        the hooke and hertz/material normal models (dtcalc.decks.models builds those two)."""
        if damping == "tsuji" and not 0 <= value <= 1:
            self.fail(where, f"{what}: damping tsuji: its coefficient is a restitution in [0, 1]")
        if damping == "coeff_restitution" and not 0 < value <= 1:
            self.fail(where, f"{what}: damping coeff_restitution: its coefficient is a restitution in (0, 1]")
        if damping == "coeff_restitution" and model not in ("hooke", "hertz/material"):
            self.fail(where, f"{what}: damping coeff_restitution with {model}: dtcalc reads it with hooke and "
                      "hertz/material")  # fmt: skip

    # -- walls

    def lammps_wall(self, where, fid, rest, region=False):
        fix = "wall/gran/region" if region else "wall/gran"
        self.need(where, rest, 1, f"fix {fix} STYLE …")
        style = rest[0]
        if style in ("hooke", "hooke/history", "hertz/history"):
            self.need(where, rest[1:], 7, f"fix {fix} {style}: {GRAN_USAGE} WALLSTYLE …")
            contact, coeffs = self.gran_law(where, rest[1:7], f"fix {fix} {style}", "gran/" + style)
            law = ("gran/hooke" if "hooke" in style else "gran/hertz/history", coeffs)
            after = rest[7:]
        elif style == "granular":
            ends = [i for i, w in enumerate(rest) if w in WALL_STYLES]
            if not ends:
                self.fail(where, f"fix {fix} granular: the wall style ({', '.join(WALL_STYLES)}) is missing")
            model, coeffs, contact = self.granular_law(where, rest[1 : ends[0]], f"fix {fix} granular")
            law = (model, coeffs)
            after = rest[ends[0] :]
        else:
            self.fail(where, f"fix {fix} {style}: hooke, hooke/history, hertz/history or granular expected")
        limited = after[:1] == ["limit_damping"]
        if limited:
            after = after[1:]
        self.need(where, after, 1, f"fix {fix}: WALLSTYLE (xplane|yplane|zplane|zcylinder|region) …")
        wallstyle = after[0]
        if wallstyle not in WALL_STYLES or (region and wallstyle != "region"):
            self.fail(where, f"fix {fix}: wall style {wallstyle!r}: "
                      f"{'region ID' if region else 'xplane, yplane, zplane or zcylinder'} expected")  # fmt: skip
        n = WALL_STYLES[wallstyle]
        self.need(where, after[1:], n, f"fix {fix} {wallstyle}: {n} argument{'s' * (n > 1)}")
        for w in after[1 : 1 + n]:
            if wallstyle != "region" and w != "NULL":
                self.number(w, where, wallstyle)
        rest_words = after[1 + n :]
        i = 0
        while i < len(rest_words):
            word = rest_words[i]
            if word not in WALL_KEYWORDS:
                self.fail(where, f"fix {fix}: {word} is not a keyword of the wall ({', '.join(WALL_KEYWORDS)})")
            values = rest_words[i + 1 : i + 1 + WALL_KEYWORDS[word]]
            self.need(where, values, WALL_KEYWORDS[word], f"fix {fix} {word}: {WALL_KEYWORDS[word]} values")
            if word == "wiggle":
                amplitude = self.si(abs(self.number(values[1], where, "wiggle amplitude")), "length")
                period = self.positive(values[2], where, "wiggle period")
                self.speeds.append((2 * math.pi * amplitude / period, f"wall wiggle, 2πA/T ({where})", "wall"))
            elif word == "shear":
                speed = self.si(abs(self.number(values[1], where, "shear velocity")), "velocity")
                self.speeds.append((speed, f"wall shear ({where})", "wall"))
            i += 1 + WALL_KEYWORDS[word]
        label = f"{fid}(region)" if wallstyle == "region" else f"{fid}(wall)"
        style_words = f"fix {fix} {style}" + (f" region {after[1]}" if region else "")
        contact = ContactDescription(**{**{f: getattr(contact, f) for f in ContactDescription._fields},
                                        "style": style_words, "where": where,
                                        "limit": contact.limit or limited})  # fmt: skip
        if region:
            self.region_walls.append((after[1], where))
        if not region or contact.normal in CURVATURE_FREE:
            self.walls.append(DeckWall(label, None, law, where, contact))
            return
        # a Hertzian law sees the region's curvature: one wall per curvature of the surfaces a particle meets
        try:
            surfaces = merged(surfaces_of(self.region_shapes, after[1], self.region_length))
        except ValueError as exc:
            self.fail(where, f"cannot be judged: {style_words}: {exc}")
        labels = {w.label for w in self.walls}
        for surface in surfaces:
            label = f"{fid}(region {surface.words})"
            if label in labels:  # the same fix ID defined again (after an unfix): its line tells them apart
                label = f"{fid}(region {surface.words}; line {where.line})"
            self.walls.append(DeckWall(label, None, law, where, contact, surface.curvature))

    # -- moving regions: their walls' speeds in the impact estimate

    def motion_rates(self, region, final: bool = False):
        """Per ``move``/``rotate`` of ``region``: ("rotate", ω, point, axis) or ("move", |v|), the rates of its
        variables (deck units per deck time) as they are defined now; None for a motion whose rate is not
        constant (then it is named in a note)."""
        out = []
        for words in region.motion:
            names = [w[2:] for w in words[1:] if w.startswith("v_")]
            rates = []
            for name in names:
                rate = self._rate(name, region.where)
                if rate is None:
                    out.append(None)
                    break
                rates.append(rate)
            else:
                if words[0] == "rotate" and rates:
                    point = [self.region_number(w) for w in words[2:5]]
                    axis = [self.region_number(w) for w in words[5:8]]
                    norm = math.sqrt(sum(a * a for a in axis)) or 1.0
                    out.append(("rotate", abs(rates[0]), point, [a / norm for a in axis]))
                elif words[0] == "move":  # (its displacements in box units, whatever the region's: read_region)
                    out.append(("move", math.sqrt(sum(r * r for r in rates))))
        return out

    def region_number(self, word):
        try:
            return float(word)
        except ValueError:
            return 0.0

    def _rate(self, name, where):
        """d(v_name)/dt of an equal-style variable linear in the step (step, elapsed, elaplong, time), or None."""
        dt = self.timestep
        if dt is None or name not in self.pre.variables:
            return None
        try:
            values = [self.pre.value(name, where, thermo={"step": float(n), "elapsed": float(n), "elaplong": float(n),
                                                          "time": n * dt, "dt": dt}) for n in (0, 1, 2)]  # fmt: skip
        except BadInputFile:
            return None
        first, second = values[1] - values[0], values[2] - values[1]
        if not math.isclose(first, second, rel_tol=1e-9, abs_tol=1e-300):
            return None
        return first / dt

    def region_wall_speeds(self):
        """The fastest point of each moving region a region wall is made of, as a wall speed (met head on, like
        fix wall/gran's shear): ω × the region's farthest point from its rotation axis, or |v| of ``move``;
        each definition of the region with its variables as they were then and as the deck leaves them."""
        scale = self.si(1.0, "length")  # the regions' words are in the deck's units, the box in SI
        bounds = [b / scale for b in self.box[0]] if self.box is not None else None
        for name, _where in self.region_walls:
            for sub in sorted(_region_names(self.region_shapes, name)):
                for region, rates in self.region_history.get(sub, []):
                    for rate in [*rates, *self.motion_rates(region)]:
                        if rate is None:
                            self.notes.append(f"region {sub} ({region.where}) moves at a rate that is not constant: "
                                              "its speed is not in the impact estimate; give --velocity")  # fmt: skip
                            continue
                        if rate[0] == "move":
                            speed, how = rate[1], "move"
                        else:
                            try:
                                reach = farthest_from_axis(region, self.region_shapes, rate[2], rate[3], bounds,
                                                           lambda w, what: float(w))  # fmt: skip
                            except (ValueError, IndexError):
                                continue
                            speed, how = rate[1] * reach, f"rotate, ω·r = {rate[1]:.6g} × {reach:.6g}"
                        self.speeds.append((self.si(speed, "velocity"), f"region {sub} {how} ({region.where})", "wall"))

    def region_length(self, word, what):
        """A region's length in SI (a number or a variable the preprocessor has substituted)."""
        if word.startswith("v_"):
            raise ValueError(f"{what} {word}: a region whose size changes during the run")
        try:
            value = float(word)
        except ValueError:
            raise ValueError(f"{what} {word}: not a number") from None
        return self.si(value, "length")

    def f_wall_gran_region(self, where, fid, rest):
        self.lammps_wall(where, fid, rest, region=True)

    # -- particles

    def f_pour(self, where, fid, rest):
        self.need(where, rest, 3, "fix pour N TYPE SEED KEYWORD …")
        self.integer(rest[0], where, "fix pour N")
        atom_type = self.integer(rest[1], where, "fix pour type")
        keys = keywords(rest[3:])
        if "mol" in keys:
            self.fail(where, "fix pour … mol: molecules (clumps of spheres) are not single spheres, which dtcalc "
                      "cannot judge")  # fmt: skip
        if atom_type < 1:
            self.fail(where, f"fix pour type {rest[1]}: types count from 1")
        diam = keys.get("diam", ["one", "1.0"])
        self.need(where, diam, 2, "diam one D | range LO HI | poly N D1 P1 …")
        kind = diam[0]
        if kind == "one":
            radius, note = self.positive(diam[1], where, "diam") / 2, ""
        elif kind == "range":
            self.need(where, diam, 3, "diam range LO HI")
            lo, hi = (self.positive(d, where, "diam") for d in diam[1:3])
            radius, note = min(lo, hi) / 2, "range: judged at its smallest diameter"
        elif kind == "poly":
            n = self.integer(diam[1], where, "poly")
            self.need(where, diam[2:], 2 * n, f"diam poly {n}: {n} diameter–fraction pairs")
            if n < 1:
                self.fail(where, "diam poly: at least one diameter")
            sizes = [self.positive(d, where, "diam") for d in diam[2 : 2 + 2 * n : 2]]
            radius, note = min(sizes) / 2, "poly: judged at its smallest diameter"
        else:
            self.fail(where, f"fix pour diam {kind}: one, range or poly")
        dens = keys.get("dens", ["1.0", "1.0"])
        self.need(where, dens, 2, "dens LO HI")
        rho = min(self.positive(d, where, "dens") for d in dens[:2])
        self.add_class(atom_type, self.si(radius, "length"), self.si(rho, "density"), where, note)
        if "vel" in keys:
            n = 5 if self.dimension == 3 else 3
            self.need(where, keys["vel"], n, f"vel: {n} values")
            numbers = [self.number(w, where, "vel") for w in keys["vel"][:n]]
            speed = math.hypot(max(abs(x) for x in numbers[: n - 1]), numbers[-1]) if numbers else 0.0
            self.speeds.append((self.si(speed, "velocity"), f"fix pour vel ({where})", "particle"))
        self.ignore("fix pour (its particles read)")


__all__ = ["LammpsCommands"]
