"""LIGGGHTS' own commands: ``property/global`` materials, ``pair_style gran``, templates, distributions,
meshes, primitive and mesh walls, moving meshes; and LIGGGHTS' own run rules (warned about)."""

from __future__ import annotations

import math

from .meshes import MeshNotPlaced, mesh_vertices
from .reader import is_number, keywords
from .records import ContactDescription, DeckWall, PairLaw

# material properties the laws dtcalc reads use
READ_PROPERTIES = {"youngsModulus", "poissonsRatio", "coefficientRestitution", "coefficientFriction",
                   "characteristicVelocity", "cohesionEnergyDensity", "coefficientRollingFriction",
                   "coefficientRollingViscousDamping", "coefficientRollingStiffness",
                   "kn", "kt", "gamman", "gammat", "gamman_abs", "gammat_abs"}  # fmt: skip
# model hooke/stiffness's own properties (normal_model_hooke_stiffness.h); ignored under the other models
STIFFNESS_PROPERTIES = ("kn", "kt", "gamman", "gammat", "gamman_abs", "gammat_abs")
# material properties of models that do not set the step: ignored
OTHER_PROPERTIES = {
    "thermalConductivity", "thermalCapacity", "k_finnie", "coefficientMaxElasticStiffness",
    "coefficientAdhesionStiffness", "coefficientPlasticityDepth", "coefficientUnloadingStiffness", "liquidDensity",
    "surfaceTension", "contactAngle", "fluidViscosity", "minSeparationDistanceRatio", "maxSeparationDistanceRatio",
    "coefficientRestitutionLiquid", "coefficientFrictionLiquid",
    "youngsModulusOriginal", "coefficientRollingFrictionWall", "cohesionEnergyDensityWall",
    "wearCoefficient", "hardness", "thermalExpansion", "heatTransferCoefficient", "emissivity",
    "coefficientBondStiffness", "coefficientCoulombFriction", "initialLiquidContent",
}  # fmt: skip
NORMAL_MODELS = {"hertz": "hertz", "hooke": "hooke/characteristic", "hooke/stiffness": "hooke"}
REFUSED_MODELS = {"hooke/hysteresis": "a hysteretic (plastic) contact", "hertz/break": "breaking contacts",
                  "hooke/break": "breaking contacts", "edinburgh": "an elasto-plastic adhesive contact",
                  "luding": "an elasto-plastic adhesive contact", "thornton": "an elasto-plastic contact",
                  "sph": "smoothed-particle hydrodynamics"}  # fmt: skip
COHESION = {"sjkr", "sjkr2", "off"}
TANGENTIAL = {"history", "no_history", "off"}
ROLLING = {"cdt", "epsd", "epsd2", "epsd3", "off"}
REFUSED_SURFACES = {"multicontact": "multi-contact surfaces (superquadric or non-convex particles)",
                    "superquadric": "superquadric particles"}  # fmt: skip
# LIGGGHTS' legacy style names (pair_style gran/hertz/history with no coefficients, fix wall/gran/hertz/history)
LEGACY = {"gran/hertz/history": ["model", "hertz", "tangential", "history"],
          "gran/hooke/history": ["model", "hooke", "tangential", "history"],
          "gran/hooke": ["model", "hooke", "tangential", "no_history"]}  # fmt: skip
# LIGGGHTS' sanity check of youngsModulus (global_properties.cpp), in Pa: si and cgs alike (1e10 and 5e7 Ba)
LIGGGHTS_HARD_MODULUS = 1e9  # above it, LIGGGHTS runs only with `hard_particles yes`
LIGGGHTS_SOFT_MODULUS = 5e6  # below it, only with `soft_particles yes`


class LiggghtsCommands:
    """Mixed into the reader: the commands of LIGGGHTS decks."""

    def liggghts_law(self, where, words, what):
        """The words of a ``pair_style gran`` or ``wall/gran`` law → its keywords (model, tangential, …)."""
        keys = {}
        i = 0
        while i < len(words):
            word = words[i]
            if word in ("model", "tangential", "cohesion", "rolling_friction", "surface"):
                self.need(where, words[i + 1 :], 1, f"{what} {word} NAME")
                keys[word] = words[i + 1]
                i += 2
                continue
            if word in ("primitive", "mesh", "n_meshes", "meshes", "type"):
                break
            if word in ("limitForce", "absolute_damping", "tangential_damping"):  # normal_model_*.h settings
                self.need(where, words[i + 1 :], 1, f"{what} {word} on|off")  # limitForce: the normal force ≥ 0
                keys[word] = words[i + 1] == "on"
                i += 2
                continue
            keys.setdefault("options", []).append(word)
            i += 1
        model = keys.get("model")
        if model is None:
            self.fail(where, f"{what}: model NAME expected")
        if model in REFUSED_MODELS:
            self.fail(where, f"{what} model {model}: {REFUSED_MODELS[model]}, which dtcalc cannot judge")
        if model not in NORMAL_MODELS:
            self.fail(where, f"{what} model {model}: dtcalc reads the hertz, hooke and hooke/stiffness models")
        surface = keys.get("surface", "default")
        if surface in REFUSED_SURFACES:
            self.fail(where, f"{what} surface {surface}: {REFUSED_SURFACES[surface]}, which dtcalc cannot judge")
        if surface != "default":
            self.fail(where, f"{what} surface {surface}: dtcalc reads the default surface model")
        cohesion = keys.get("cohesion", "off")
        if cohesion not in COHESION:
            self.fail(where, f"{what} cohesion {cohesion}: dtcalc reads cohesion sjkr (and sjkr2)")
        # LIGGGHTS 3.8 without a tangential keyword runs no tangential force: src/contact_models.cpp
        # Factory::select_model reads `tangential` with the default "off" (the manual: "Default: tangential = 'off'")
        tangential = keys.setdefault("tangential", "off")
        if "tangential" not in words:
            self.notes.append(f"{where}: {what} has no tangential keyword: LIGGGHTS runs it with no tangential "
                              "force (tangential off), so it is judged without friction")  # fmt: skip
        if tangential not in TANGENTIAL:
            self.fail(where, f"{what} tangential {tangential}: dtcalc reads tangential history and no_history")
        rolling = keys.get("rolling_friction", "off")
        if rolling not in ROLLING:
            self.fail(where, f"{what} rolling_friction {rolling}: dtcalc reads cdt, epsd, epsd2 and epsd3")
        if rolling != "off":
            self.not_judged.setdefault(f"rolling_friction {rolling}", None)
        options = [w for w in keys.get("options", []) if not is_number(w) and w not in ("on", "off", "yes", "no")]
        for option in options:
            self.unknown(where, f"{what} option {option}")
        return keys

    def c_pair_style(self, where, args):
        self.need(where, args, 1, "pair_style STYLE …")
        words = args[1:]
        if args[0] in LEGACY and not (words and is_number(words[0])):  # LIGGGHTS: no kn kt … after the name
            words = LEGACY[args[0]] + words
        elif args[0] != "gran":
            return self.lammps_pair_style(where, args)
        self.engine = "liggghts"
        keys = self.liggghts_law(where, words, f"pair_style {args[0]}")
        self.pair_style = PairLaw("liggghts", keys["model"], keys, where)
        return None

    def c_coarsegraining(self, where, args):
        """LIGGGHTS-PFM ``coarsegraining F [model_check error|warn]``: the engine simulates grains of F·r for the
        templates' r (force->cg() in its contact models), with the same density; those grains are judged."""
        self.need(where, args, 1, "coarsegraining FACTOR")
        factor = self.positive(args[0], where, "coarsegraining")
        if factor < 1:
            self.fail(where, f"coarsegraining {args[0]}: a factor ≥ 1 expected")
        self.coarse_graining = (factor, where)

    def coarse_grained(self):
        """The deck as LIGGGHTS-PFM runs it under ``coarsegraining F`` (its doc/coarsegraining.txt table, and the
        sources named below): grains of F·r (fix_template_sphere.cpp: ``radius constant R`` → R·cg; ``set
        diameter`` alike; the density as given; read_data's diameters as written, atom_vec_sphere.cpp), the
        neighbour skin F·skin; Hertz and hooke need nothing more (normal_model_hertz.h reads no cg), and
        hooke/stiffness's kn → F·kn, gamman → gamman/F, gamman_abs → F²·gamman_abs (global_properties.cpp
        createKn, createGamman, createGammanAbs; kt, gammat as given). Cohesion and rolling friction LIGGGHTS-PFM
        calls inconsistent with coarse graining (cohesion_model_sjkr.h: error->cg, an error under ``model_check
        error``): judged as written, and warned about."""
        if self.coarse_graining is None:
            return
        factor, where = self.coarse_graining
        classes, self.classes = self.classes, []
        for c in classes:  # (atom_vec_sphere.cpp data_atom: radius 0.5·d, no cg)
            scale = 1.0 if c.where in self.read_data_lines else factor
            self.add_class(c.atom_type, c.radius * scale, c.density, c.where, c.note)
        if self.skin is not None:
            self.skin = (self.skin[0] * factor, self.skin[1])
        law = self.pair_style
        if law is not None and law.engine == "liggghts" and law.model == "hooke/stiffness":
            for name, power in (("kn", 1), ("gamman", -1), ("gamman_abs", 2)):
                if name in self.props:
                    style, values, pwhere = self.props[name]
                    self.props[name] = (style, [v * factor**power for v in values], pwhere)
        scaled = "; kn·F, gamman/F, gamman_abs·F² (hooke/stiffness)" if law is not None and law.model == (
            "hooke/stiffness") else ""  # fmt: skip
        self.notes.append(f"{where}: coarsegraining {factor:g}: LIGGGHTS-PFM simulates grains of {factor:g}·r; "
                          f"judged at those radii{scaled}")  # fmt: skip
        keys = law.coefficients if law is not None and law.engine == "liggghts" else {}
        parts = [f"{k} {keys[k]}" for k in ("cohesion", "rolling_friction") if keys.get(k, "off") != "off"]
        if parts:
            self.warnings.append(f"{where}: coarsegraining with {' and '.join(parts)}: LIGGGHTS-PFM calls these models "
                                 "inconsistent with coarse graining (it stops under model_check error); judged as "
                                 "written, at the grains of F·r")  # fmt: skip

    def f_property_global(self, where, fid, rest):
        self.need(where, rest, 2, "fix property/global NAME STYLE VALUES")
        name, style, values = rest[0], rest[1], rest[2:]
        if name in OTHER_PROPERTIES:
            self.ignore(f"property {name}")
            return
        if name not in READ_PROPERTIES:
            self.unknown(where, f"fix property/global {name}")
            return
        if style in ("peratomtypepair", "peratomtypepairmultiple"):
            self.need(where, values, 1, f"{name} {style} N VALUES")
            n = self.integer(values[0], where, f"{name} size")
            if not 1 <= n <= 1000:
                self.fail(where, f"{name} {style} {values[0]}: a number of types from 1 to 1000 expected")
            numbers = [self.number(v, where, name) for v in values[1:]]
            if len(numbers) != n * n:
                self.fail(
                    where,
                    f"{name} peratomtypepair {n}: {n * n} values expected (an {n}×{n} matrix), found {len(numbers)}",
                )
            matrix = [numbers[i * n + j] for i in range(n) for j in range(n)]
            if any(matrix[i * n + j] != matrix[j * n + i] for i in range(n) for j in range(n)):
                self.fail(where, f"{name} peratomtypepair {n}: the matrix is not symmetric")
        elif style in ("peratomtype", "peratomtypemultiple", "scalar", "vector", "scalarmultiple"):
            numbers = [self.number(v, where, name) for v in values]
            if not numbers:
                self.fail(where, f"{name} {style}: values expected")
        else:
            self.fail(where, f"fix property/global {name} {style}: peratomtype, peratomtypepair or scalar expected")
        kind = {"youngsModulus": "pressure", "characteristicVelocity": "velocity",
                "cohesionEnergyDensity": "energy density", "kn": "stiffness", "kt": "stiffness",
                "gamman_abs": "mass/time", "gammat_abs": "mass/time"}.get(name)  # fmt: skip
        if kind:
            numbers = [self.si(v, kind) for v in numbers]
        checks = {"youngsModulus": (0, math.inf), "poissonsRatio": (-1, 0.5), "coefficientRestitution": (0, 1),
                  "coefficientFriction": (0, math.inf), "characteristicVelocity": (0, math.inf)}  # fmt: skip
        if name in checks:
            lo, hi = checks[name]
            for v in numbers:
                if not (lo < v <= hi if name != "coefficientFriction" else lo <= v):
                    self.fail(where, f"{name} {v:g}: out of its range ({lo:g}, {hi:g}]")
        self.props[name] = (style, numbers, where)

    def f_particletemplate_sphere(self, where, fid, rest):
        keys = keywords(rest)
        if "atom_type" not in keys:
            self.fail(where, "particletemplate/sphere: atom_type T expected")
        self.need(where, keys["atom_type"], 1, "atom_type T")
        atom_type = self.integer(keys["atom_type"][0], where, "atom_type")
        density = keys.get("density", [])
        if density[:1] != ["constant"]:
            self.fail(where, "particletemplate/sphere: density constant RHO expected")
        self.need(where, density, 2, "density constant RHO")
        rho = self.si(self.positive(density[1], where, "density"), "density")
        radius_words = keys.get("radius", [])
        kind = radius_words[0] if radius_words else ""
        if kind in ("constant", "uniform"):
            self.need(where, radius_words, 2 if kind == "constant" else 3, f"radius {kind} …")
            radius = self.positive(radius_words[1], where, "radius")
            note = "" if kind == "constant" else "uniform: judged at its smallest radius"
        elif kind in ("gaussian", "lognormal"):
            self.need(where, radius_words, 3, f"radius {kind} MU SIGMA")
            mu, sigma = (self.number(w, where, "radius") for w in radius_words[1:3])
            if kind == "lognormal":  # LIGGGHTS: mu and sigma of log(r)
                mu, sigma = math.exp(mu), math.exp(mu) * sigma
            radius, note = mu - 3 * sigma, f"{kind}: judged at μ − 3σ"
            if radius <= 0:
                self.fail(where, f"radius {kind}: μ − 3σ = {radius:g} is not a radius")
        else:
            self.fail(where, f"particletemplate/sphere radius {kind}: constant, uniform, gaussian or lognormal")
        self.templates[fid] = (atom_type, self.si(radius, "length"), rho, note, where)

    def f_particledistribution_discrete(self, where, fid, rest):
        self.need(where, rest, 4, "particledistribution/discrete SEED N TEMPLATE WEIGHT …")
        n = self.integer(rest[1], where, "particledistribution/discrete N")
        pairs = rest[2:]
        if n < 1 or len(pairs) < 2 * n:
            self.fail(where, f"particledistribution/discrete {rest[1]}: {n} template–weight pairs expected")
        for name in pairs[0 : 2 * n : 2]:
            if name not in self.templates:
                self.fail(where, f"particledistribution/discrete: template {name} is not defined")
            atom_type, radius, rho, note, twhere = self.templates[name]
            self.add_class(atom_type, radius, rho, twhere, note)

    # LIGGGHTS 3.8: the weights are by number or by mass; the classes are the templates either way
    f_particledistribution_discrete_numberbased = f_particledistribution_discrete
    f_particledistribution_discrete_massbased = f_particledistribution_discrete

    def f_mesh_surface(self, where, fid, rest):
        keys = keywords(rest)
        if "type" in keys:
            self.need(where, keys["type"], 1, "type T")
            self.meshes[fid] = (self.integer(keys["type"][0], where, "type"), where)
        else:
            self.fail(where, "mesh/surface: type T expected")
        self.mesh_points[fid] = self.placed_mesh(where, rest)
        if "surface_vel" in keys:  # a conveyor belt: the surface moves, the mesh stays
            self.need(where, keys["surface_vel"], 3, "surface_vel VX VY VZ")
            v = [self.si(self.number(w, where, "surface_vel"), "velocity") for w in keys["surface_vel"][:3]]
            self.speeds.append((math.sqrt(sum(x * x for x in v)), f"mesh surface_vel ({where})", "wall"))
        if "vel_max" in keys:  # mesh/surface/stress/servo: the servo moves the wall at up to vel_max
            self.need(where, keys["vel_max"], 1, "vel_max V")
            v = abs(self.si(self.number(keys["vel_max"][0], where, "vel_max"), "velocity"))
            self.speeds.append((v, f"mesh/surface/stress/servo vel_max ({where})", "wall"))

    def placed_mesh(self, where, rest):
        """The vertices of a mesh/surface fix's file as LIGGGHTS places them (SI), or why they are not known."""
        try:
            points = mesh_vertices(self.name, rest, lambda word, what: self.number(word, where, what))
        except FileNotFoundError:
            return None  # (the engine would not run; dtcalc judges the deck without the mesh's height)
        except (MeshNotPlaced, IndexError) as exc:
            return str(exc) or "its move, rotate or scale keyword is short of numbers"
        return points * self.si(1.0, "length")

    def f_move_mesh(self, where, fid, rest):
        self.need(where, rest, 3, "fix move/mesh mesh NAME STYLE …")
        keys = keywords(rest)
        if "linear" in keys:
            self.need(where, keys["linear"], 3, "linear VX VY VZ")
            v = [self.si(self.number(w, where, "linear"), "velocity") for w in keys["linear"][:3]]
            self.speeds.append((math.sqrt(sum(x * x for x in v)), f"move/mesh linear ({where})", "wall"))
        elif "wiggle" in keys:
            words = keys["wiggle"]
            self.need(where, words, 6, "wiggle amplitude AX AY AZ period T")
            amp = [self.si(self.number(w, where, "amplitude"), "length") for w in words[1:4]]
            period = self.positive(words[5], where, "period")
            speed = 2 * math.pi * math.sqrt(sum(a * a for a in amp)) / period
            self.speeds.append((speed, f"move/mesh wiggle, 2πA/T ({where})", "wall"))
        elif "rotate" in keys or "riggle" in keys:
            self.notes.append(f"{where}: move/mesh rotate: the rim speed needs the mesh's radius, which dtcalc "
                              "does not read; give --velocity if the wall is faster than the particles")  # fmt: skip
        self.ignore("fix move/mesh")

    def f_wall_gran_hertz_history(self, where, fid, rest):  # LIGGGHTS' legacy wall styles
        return self.f_wall_gran(where, fid, LEGACY["gran/hertz/history"] + rest)

    def f_wall_gran_hooke_history(self, where, fid, rest):
        return self.f_wall_gran(where, fid, LEGACY["gran/hooke/history"] + rest)

    def f_wall_gran_hooke(self, where, fid, rest):
        return self.f_wall_gran(where, fid, LEGACY["gran/hooke"] + rest)

    def f_wall_gran(self, where, fid, rest):
        if rest[:1] != ["model"]:
            return self.lammps_wall(where, fid, rest)
        law = self.liggghts_law(where, rest, "wall/gran")
        first = len(self.walls)
        keys = keywords(rest)
        if "primitive" in keys:
            words = keys["primitive"]
            self.need(where, words, 4, "primitive type T SHAPE ARGS")
            if words[0] != "type":
                self.fail(where, "wall/gran primitive: type T expected")
            atom_type = self.integer(words[1], where, "type")
            self.walls.append(DeckWall(f"{fid}({words[2]})", atom_type, None, where))
        elif "mesh" in keys:
            names = keys.get("meshes", [])
            count = keys.get("n_meshes", ["1"])
            n = self.integer(count[0], where, "n_meshes")
            if n < 1 or len(names) < n:
                self.fail(where, f"wall/gran mesh: n_meshes {n} and {n} mesh names expected")
            for name in names[:n]:
                if name not in self.meshes:
                    self.fail(where, f"wall/gran: mesh {name} is not defined (fix … mesh/surface … type T)")
                self.walls.append(DeckWall(f"{name}(mesh)", self.meshes[name][0], None, where))
        else:
            self.fail(where, "wall/gran: primitive or mesh expected")
        for index in range(first, len(self.walls)):
            self.liggghts_wall_laws[index] = (law, where)
        return None

    def check_liggghts(self):
        law = self.pair_style
        if law.model == "hooke/stiffness":
            return self.check_hooke_stiffness()
        for name in STIFFNESS_PROPERTIES:
            if name in self.props:
                self.ignore(f"property {name} (model {law.model})")
        for name in ("youngsModulus", "poissonsRatio", "coefficientRestitution"):
            if name not in self.props:
                self.fail(law.where, f"pair_style gran needs fix … property/global {name}")
        if law.model == "hooke" and "characteristicVelocity" not in self.props:
            self.fail(law.where, "model hooke needs fix … property/global characteristicVelocity scalar V")
        cohesion = law.coefficients.get("cohesion", "off")
        if cohesion != "off" and "cohesionEnergyDensity" not in self.props:
            self.fail(law.where, f"cohesion {cohesion} needs fix … property/global cohesionEnergyDensity")
        if cohesion == "off" and "cohesionEnergyDensity" in self.props:
            self.ignore("property cohesionEnergyDensity (no cohesion model)")
        if law.model != "hooke" and "characteristicVelocity" in self.props:
            self.ignore("property characteristicVelocity (model hertz)")
        if law.coefficients.get("rolling_friction", "off") == "off":
            for name in ("coefficientRollingFriction", "coefficientRollingViscousDamping"):
                if name in self.props:
                    self.ignore(f"property {name} (no rolling model)")
        n = len(self.props["youngsModulus"][1])
        for name in ("poissonsRatio",):
            if len(self.props[name][1]) != n:
                self.fail(self.props[name][2], f"{name}: {n} values expected (one per type, as youngsModulus)")
        for name in ("coefficientRestitution", "coefficientFriction", "cohesionEnergyDensity"):
            if name in self.props and len(self.props[name][1]) != n * n:
                self.fail(self.props[name][2], f"{name}: an {n}×{n} matrix expected (youngsModulus has {n} types)")
        types = {c.atom_type for c in self.classes} | {w.atom_type for w in self.walls}
        for t in types:
            if not 1 <= t <= n:
                self.fail(self.props["youngsModulus"][2], f"type {t} has no youngsModulus (the list has {n})")
        moduli, mwhere = self.props["youngsModulus"][1], self.props["youngsModulus"][2]
        hard = [e for e in moduli if e > LIGGGHTS_HARD_MODULUS]
        soft = [e for e in moduli if e < LIGGGHTS_SOFT_MODULUS]
        if hard and not self.hard_particles and self.units != "lj":
            self.warnings.append(
                f"{mwhere}: youngsModulus {max(hard):g} Pa > 1e9 Pa without `hard_particles yes`: LIGGGHTS stops "
                "with 'youngsModulus <= 1e9 required'; judged as written"
            )
        if soft and not self.soft_particles and self.units != "lj":
            self.warnings.append(
                f"{mwhere}: youngsModulus {min(soft):g} Pa < 5e6 Pa without `soft_particles yes`: LIGGGHTS stops "
                "with 'youngsModulus >= 5e6 required'; judged as written"
            )
        self.describe_liggghts(types)

    def check_hooke_stiffness(self):
        """``model hooke/stiffness`` (normal_model_hooke_stiffness.h): F = kn·δ − γn·v_n with kn, kt, γn, γt per
        type pair; γ = m*·gamman (``absolute_damping on``: gamman_abs itself); γt 0 with ``tangential_damping
        off``. No Young's modulus: the pairs have no Rayleigh time."""
        law = self.pair_style
        keys = law.coefficients
        absolute = bool(keys.get("absolute_damping"))
        names = ("kn", "kt", "gamman_abs", "gammat_abs") if absolute else ("kn", "kt", "gamman", "gammat")
        for name in names:
            if name not in self.props:
                self.fail(law.where, f"model hooke/stiffness needs fix … property/global {name} peratomtypepair")
        n = math.isqrt(len(self.props["kn"][1]))
        types = {c.atom_type for c in self.classes} | {w.atom_type for w in self.walls}
        for t in types:
            if not 1 <= t <= n:
                self.fail(self.props["kn"][2], f"type {t} has no kn (the matrix has {n} types)")
        mat = lambda name, i, j: self.props[name][1][(i - 1) * n + (j - 1)] if name in self.props else None  # noqa: E731
        rolling = keys.get("rolling_friction", "off")
        damping = "velocity" if absolute else "mass_velocity"
        for i in sorted(types):
            for j in sorted(types):
                if j < i:
                    continue
                gamma_n, gamma_t = mat(names[2], i, j), mat(names[3], i, j)
                if keys.get("tangential_damping") is False:
                    gamma_t = 0.0
                tangential = {"kt": mat("kt", i, j), "gammat": gamma_t, "absolute": absolute}
                self.contacts[(i, j)] = ContactDescription(
                    "pair_style gran model hooke/stiffness", "hooke", {"kn": mat("kn", i, j)}, damping, gamma_n,
                    keys["tangential"], tangential, mat("coefficientFriction", i, j), None, None,
                    () if rolling == "off" else (f"rolling_friction {rolling}",), law.where,
                    bool(keys.get("limitForce")),
                )  # fmt: skip
        self.liggghts_walls_own_laws()

    def describe_liggghts(self, types):
        """One :class:`ContactDescription` per pair of types the deck's classes and walls meet."""
        law = self.pair_style
        keys = law.coefficients
        e_mod = self.props["youngsModulus"][1]
        nu = self.props["poissonsRatio"][1]
        n = len(e_mod)
        mat = lambda name, i, j: self.props[name][1][(i - 1) * n + (j - 1)] if name in self.props else None  # noqa: E731
        cohesion = keys.get("cohesion", "off")
        rolling = keys.get("rolling_friction", "off")
        cohesionless = []
        for i in sorted(types):
            for j in sorted(types):
                if j < i:
                    continue
                normal = {"youngs": (e_mod[i - 1], e_mod[j - 1]), "poisson": (nu[i - 1], nu[j - 1]),
                          "restitution": mat("coefficientRestitution", i, j)}  # fmt: skip
                if law.model == "hooke":
                    normal["characteristic_velocity"] = self._scalar("characteristicVelocity")
                pair_cohesion = cohesion
                if cohesion == "sjkr" and mat("cohesionEnergyDensity", i, j) == 0:  # no cohesive force at all
                    pair_cohesion = "off"
                    cohesionless.append(f"{i}–{j}")
                self.contacts[(i, j)] = ContactDescription(
                    f"pair_style gran model {law.model}", NORMAL_MODELS[law.model], normal, "restitution",
                    normal["restitution"], keys.get("tangential", "history"), {}, mat("coefficientFriction", i, j),
                    None if pair_cohesion == "off" else cohesion,
                    None if pair_cohesion == "off" else mat("cohesionEnergyDensity", i, j),
                    () if rolling == "off" else (f"rolling_friction {rolling}",), law.where,
                    bool(law.coefficients.get("limitForce")),
                )  # fmt: skip
        if cohesionless:
            self.notes.append(f"{self.props['cohesionEnergyDensity'][2]}: cohesionEnergyDensity 0 for types "
                              f"{', '.join(cohesionless)}: cohesion sjkr adds no force there (cohesion_model_sjkr.h: "
                              "F = k·A), judged as cohesionless contacts")  # fmt: skip
        self.liggghts_walls_own_laws()

    def liggghts_walls_own_laws(self):
        """A LIGGGHTS wall runs its own fix's law (fix_wall_gran.cpp selects its model from its own keywords):
        the pair law of its type pair with the wall's tangential part; another normal model is refused."""
        law = self.pair_style
        particle_types = sorted({c.atom_type for c in self.classes})
        for index, (keys, where) in sorted(self.liggghts_wall_laws.items()):
            wall = self.walls[index]
            if keys["model"] != law.model:
                self.fail(where, f"wall/gran model {keys['model']} under pair_style gran model {law.model}: dtcalc "
                          "judges a LIGGGHTS wall under the pair style's normal model only")  # fmt: skip
            tangential = keys["tangential"]
            if tangential == law.coefficients["tangential"]:
                continue
            if wall.atom_type in particle_types and len(particle_types) > 1:
                self.fail(where, f"wall/gran tangential {tangential}: the wall's type {wall.atom_type} is also a "
                          "particle type, and dtcalc cannot give it a law of its own")  # fmt: skip
            for i in particle_types:
                key = (min(i, wall.atom_type), max(i, wall.atom_type))
                own = self.contacts[key]
                own = ContactDescription(**{**{f: getattr(own, f) for f in ContactDescription._fields},
                                            "style": "fix wall/gran model " + keys["model"],
                                            "tangential": tangential, "where": where})  # fmt: skip
                if wall.atom_type in particle_types:
                    self.walls[index] = DeckWall(wall.label, wall.atom_type, wall.law, wall.where, own, wall.curvature)
                else:
                    self.contacts[key] = own


__all__ = ["LiggghtsCommands"]
