"""poise: exact planar equilibrium and stability regions of a rigid body touching curves, DeNOC dynamics
and walkers, from Python.

Frame and units everywhere: the world frame W (x right, y up, gravity along -y), metres, kilograms,
newtons, seconds; angles only in arguments whose name ends in ``_deg``.

Exactness across the boundary
-----------------------------
* Exact results are ``fractions.Fraction`` (the CLI's JSON strings "a/b"); beside each, the key
  ``<key>_decimal`` holds a float for plotting. Floats are never exact: never decide on them.
* Exact inputs accept ``int``, ``fractions.Fraction``, ``decimal.Decimal`` and strings spelling a decimal
  or a rational (``"0.1"``, ``"1/3"``, ``"2.5e-3"``): ``"0.1"`` is exactly 1/10.
* A Python ``float`` is REFUSED (``poise.InexactInputError``, a TypeError): ``0.1`` in Python is the binary
  number 0.1000000000000000055511151231257827..., not 1/10, and a certificate for that number is not one for
  the design you meant. Write ``"0.1"`` or ``Fraction(1, 10)``; if you really mean the float's binary
  value, say so with ``Fraction(x)``.
* The one exception is the NumPy classifier ``classify(scene, cgs)``: its float64 array is taken at the
  exact binary value of each entry (a map for plotting; classify the CGs you certify exactly with
  ``check``).

Errors
------
Bad scene, walker spec or model files raise ``poise.InputError`` (a ValueError) with the attributes
``file``, ``path`` (JSON path such as ``contacts[1].friction``), ``expected`` and ``found``, as the CLI
prints them; bad arguments raise ``poise.InvalidArgument`` (a ValueError).
"""

import collections
import decimal
import enum
import fractions
import json
import os
import re

import numpy as np

__all__ = [
    "Scene", "read_scene", "scene_from_string", "scene_from_dict", "scene", "contacts",
    "flat", "stairs", "incline", "circle", "point_foot", "flat_foot", "arc_foot",
    "equilibrium_region", "stability_region", "region", "check", "certify", "classify", "Verdict",
    "exact", "to_exact_text", "Model", "inverse_dynamics", "forward_dynamics", "gravity_torque",
    "generalized_inertia", "walk", "limit_cycle", "push", "has_push",
    "InputError", "InvalidArgument", "InexactInputError",
]


class InputError(ValueError):
    """Bad input file or document (scene, walker spec, model), as the CLI reports it (exit status 2).

    Attributes: ``file`` (file or source name), ``path`` (JSON path, e.g. ``contacts[1].friction``; URDF
    element for models; "" for the whole document), ``expected``, ``found``.
    """

    def __init__(self, message, file="", path="", expected="", found=""):
        super().__init__(message)
        self.file, self.path, self.expected, self.found = file, path, expected, found


class InvalidArgument(ValueError):
    """An argument that breaks a documented precondition (wrong array size, empty box, ...)."""


class InexactInputError(TypeError):
    """A Python float where an exact number is needed (see the module docstring: 0.1 != 1/10)."""


from . import _core  # noqa: E402  (the classes above are handed to the C++ exception translator)

_core._set_error_classes(InputError, InvalidArgument)


# ---------------------------------------------------------------------------------------------- exactness
_RATIONAL = re.compile(r"^-?[0-9]+(/[0-9]+)?$")


def _float_message(where, x):
    return (f"{where}: expected an exact number (int, Fraction, Decimal or a string like '0.1' or '1/3'), "
            f"found float {x!r}: a Python float is the binary number {decimal.Decimal(x)}, not the decimal "
            f"it prints as; write {str(x)!r} or Fraction(...) for the decimal, or Fraction({x!r}) for the "
            f"binary value")


def to_exact_text(x, where="value"):
    """The exact text ("a/b" or a decimal) of an exact Python number, as the scene format reads it.

    Accepts int, fractions.Fraction, decimal.Decimal (finite) and str (a decimal or "a/b", checked by the
    same parser as the scene reader). Raises InexactInputError for float (and NumPy floating scalars), and
    InvalidArgument for anything else.
    """
    if isinstance(x, bool):
        raise InvalidArgument(f"{where}: expected an exact number, found bool {x!r}")
    if isinstance(x, (float, np.floating)):
        raise InexactInputError(_float_message(where, float(x)))
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, fractions.Fraction):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, decimal.Decimal):
        if not x.is_finite():
            raise InvalidArgument(f"{where}: expected a finite number, found Decimal {x}")
        return str(x)
    if isinstance(x, str):
        if _core._parse_exact(x.strip()) is None:
            raise InvalidArgument(f"{where}: expected an exact number (decimal or a/b), found {x!r}")
        return x.strip()
    raise InvalidArgument(f"{where}: expected an exact number (int, Fraction, Decimal or str), "
                          f"found {type(x).__name__} {x!r}")


def exact(x):
    """The exact value of an exact input as a Fraction: ``exact("0.1") == Fraction(1, 10)``; floats refused."""
    return fractions.Fraction(_core._parse_exact(to_exact_text(x)))


# keys whose string values are names or text, never numbers (contact ids may be digits)
_TEXT_KEYS = {"id", "persisting", "name", "scene", "file", "files", "notes", "reason", "equilibrium_reason",
              "kind", "deciding_mode", "explanation", "side", "coordinate", "failing_file", "failing_scene",
              "stability", "min_eigenvalue_note", "format", "shape", "ends", "nu"}


def _exactify(value, key=None):
    """JSON result → Python: exact rational strings become Fractions (except under text keys)."""
    if isinstance(value, dict):
        return {k: _exactify(v, k) for k, v in value.items()}
    if isinstance(value, list):
        return [_exactify(v, key) for v in value]
    if isinstance(value, str) and key not in _TEXT_KEYS and _RATIONAL.match(value):
        return fractions.Fraction(value)
    return value


def _results(text):
    return _exactify(json.loads(text))


def _exact_json(value, path):
    """Python dict/list → JSON-ready structure with exact numbers as strings "a/b"; floats refused."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise InvalidArgument(f"{path or 'scene'}: expected string keys, found {type(k).__name__} {k!r}")
            out[k] = _exact_json(v, f"{path}.{k}" if path else k)
        return out
    if isinstance(value, (list, tuple)):
        return [_exact_json(v, f"{path}[{i}]") for i, v in enumerate(value)]
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating, fractions.Fraction, decimal.Decimal)):
        return to_exact_text(value, path)
    raise InvalidArgument(f"{path}: expected a JSON value or an exact number, found {type(value).__name__}")


# ------------------------------------------------------------------------------------------------- scenes
class Scene:
    """A scene (poise-scene/1): one planar rigid body touching fixed curves, in W, SI units, exact.

    Build it with ``read_scene(path)``, ``scene_from_string(text)``, ``scene_from_dict(d)`` or the builder
    call ``scene(terrain=..., feet=...)``. The analysis (equilibrium and stability regions) is computed on
    first use and kept. Attributes: ``name``, ``source`` (file or source name used in messages),
    ``warnings`` (unknown fields, ignored), ``notes`` (facts the output must state, e.g. a ``normal_deg``
    turned into a rational unit vector).
    """

    def __init__(self, core):
        self._core = core

    name = property(lambda self: self._core.name, doc="scene name (defaults to the file name)")
    source = property(lambda self: self._core.source, doc="file name, or the source name of a string/dict")
    warnings = property(lambda self: list(self._core.warnings), doc="reader warnings (unknown fields)")
    notes = property(lambda self: list(self._core.notes), doc="notes the output must state")

    def __repr__(self):
        return f"<poise.Scene {self.name!r} from {self.source!r}, {self._core.num_contacts} contacts>"


def read_scene(path):
    """Reads a scene file (poise-scene/1 JSON; ``contacts`` and/or the ``terrain`` + ``feet`` builders).

    Numbers are read from their JSON text exactly (0.1 is 1/10). Raises InputError(file, path, expected,
    found) on bad input, like ``poise check``.
    """
    return Scene(_core._read_scene_file(os.fspath(path)))


def scene_from_string(text, source="<string>"):
    """A scene from JSON text; ``source`` names it in error messages and is the default scene name."""
    return Scene(_core._read_scene_string(text, source))


def scene_from_dict(d, source="<dict>"):
    """A scene from a Python dict shaped like the JSON file (the ``format`` tag may be omitted).

    Numbers must be exact: int, Fraction, Decimal or str ("0.1", "1/3"); a float raises InexactInputError
    naming its path, e.g. ``contacts[0].friction`` (0.1 as a float is not 1/10).
    """
    if not isinstance(d, dict):
        raise InvalidArgument(f"{source}: expected a dict, found {type(d).__name__}")
    doc = _exact_json(d, "")
    doc.setdefault("format", "poise-scene/1")
    return scene_from_string(json.dumps(doc), source)


def _piece(kind, fields):
    d = {"type": kind}
    d.update({k: v for k, v in fields.items() if v is not None})
    return d


def flat(height=None, *, id=None, from_=None, to=None):
    """Terrain piece: the line y = height [m] (default 0); ``from_``/``to`` the drawn x extent [m]."""
    return _piece("flat", {"height": height, "id": id, "from": from_, "to": to})


def stairs(*, rise, run, steps, origin=None, id=None):
    """Terrain piece: stairs from ``origin`` [x0, y0] (left end of tread 0) [m], ``rise``/``run`` > 0 [m],
    ``steps`` risers (treads 0..steps)."""
    return _piece("stairs", {"rise": rise, "run": run, "steps": steps, "origin": origin, "id": id})


def incline(*, origin=None, rise=None, run=None, slope_deg=None, id=None, from_=None, to=None):
    """Terrain piece: a straight slope through ``origin`` [m], direction (run, rise) exactly, or
    ``slope_deg`` (degrees from +x, CCW; becomes a rational unit vector within 1e-15 rad, noted)."""
    return _piece("incline", {"origin": origin, "rise": rise, "run": run, "slope_deg": slope_deg, "id": id,
                              "from": from_, "to": to})


def circle(*, radius, side, center=None, through=None, tilt_deg=None, id=None):
    """Terrain piece: a circle of ``radius`` R [m], ``side`` "hill" (solid disc) or "valley" (ground outside),
    given by ``center`` [m] or by ``through`` (a point [m]) and ``tilt_deg`` (normal tilt from vertical)."""
    return _piece("circle", {"radius": radius, "side": side, "center": center, "through": through,
                             "tilt_deg": tilt_deg, "id": id})


def _foot(kind, fields):
    return _piece(kind, fields)


def point_foot(*, x=None, step=None, at=None, tilt_deg=None, on=None, friction=None, id=None):
    """Foot: a corner. Placement: ``x`` [m] on flat/incline, ``step`` + ``at`` [m] on stairs, ``tilt_deg``
    on a circle; ``on`` the terrain piece (index or id); ``friction`` Coulomb mu >= 0 (default 0)."""
    return _foot("point", {"x": x, "step": step, "at": at, "tilt_deg": tilt_deg, "on": on,
                           "friction": friction, "id": id})


def flat_foot(*, length, x=None, step=None, at=None, tilt_deg=None, on=None, friction=None, id=None):
    """Foot: a straight sole of ``length`` [m] centred at the placement (contacts ``<id>.heel``, ``<id>.toe``)."""
    return _foot("flat", {"length": length, "x": x, "step": step, "at": at, "tilt_deg": tilt_deg, "on": on,
                          "friction": friction, "id": id})


def arc_foot(*, radius, x=None, step=None, at=None, tilt_deg=None, on=None, friction=None, id=None):
    """Foot: a convex circular sole of ``radius`` r [m] touching at the placement point."""
    return _foot("arc", {"radius": radius, "x": x, "step": step, "at": at, "tilt_deg": tilt_deg, "on": on,
                         "friction": friction, "id": id})


def scene(*, terrain=None, feet=None, contacts=None, applied=None, mass=None, gravity=None, cg=None,
          name=None, source="<builder>"):
    """Builds a scene from Python calls: ``terrain`` (a piece or a list of pieces from flat/stairs/incline/
    circle), ``feet`` (point_foot/flat_foot/arc_foot), optional low-level ``contacts`` and ``applied`` forces
    (dicts as in the file), ``mass`` [kg], ``gravity`` [m/s^2], ``cg`` [x, y] [m]. All numbers exact.

    >>> s = scene(terrain=stairs(rise=1, run=1, steps=1, origin=["-0.5", 0]),
    ...           feet=[point_foot(id="c1", step=0, at="0.5", friction="0.4"),
    ...                 point_foot(id="c2", step=1, at="0.5", friction="0.41")])
    """
    d = {"format": "poise-scene/1"}
    for k, v in (("name", name), ("mass", mass), ("gravity", gravity), ("terrain", terrain), ("feet", feet),
                 ("contacts", contacts), ("applied", applied), ("cg", cg)):
        if v is not None:
            d[k] = v
    return scene_from_dict(d, source)


def _as_scene(s):
    if isinstance(s, Scene):
        return s
    if isinstance(s, dict):
        return scene_from_dict(s)
    if isinstance(s, (str, os.PathLike)):
        return read_scene(s)
    raise InvalidArgument(f"scene: expected a poise.Scene, a dict or a file path, found {type(s).__name__}")


def contacts(scene):
    """The low-level contacts of the scene (given ones, then those derived from terrain + feet), as
    ``poise contacts`` prints them: id, point [m, W], normal (into the body), friction, body/ground curves
    with signed radii [m]; numbers are Fractions."""
    doc = _exactify(json.loads(_as_scene(scene)._core.low_level_json()))
    return doc.get("contacts", [])


# ------------------------------------------------------------------------------------------------ statics
def equilibrium_region(scene):
    """The equilibrium region of CG positions (``equilibrium_region`` of ``poise check --json``).

    Keys: kind, load (L_W, exact), s_lo/s_hi (bounds of s(G) = L x G [N m]), x_lo/x_hi when vertical,
    bounding_lines; exact values are Fractions, ``*_decimal`` floats. On a scene with irrational contact
    points an irrational bound stays exact text ("4/5*sqrt(5)"), with s_lo_decimal/s_hi_decimal beside it.
    """
    return _results(_as_scene(scene)._core.equilibrium_region_json())


def stability_region(scene):
    """The stability region (``stability_region`` of ``poise region --json``): pieces (bands and line
    pieces with exact parameters and open/closed ends), empty, complete, notes, modes."""
    return region(scene)["stability_region"]


def region(scene):
    """Everything ``poise region --json`` prints: scene, file, weight [N], equilibrium_region,
    stability_region, notes."""
    return _results(_as_scene(scene)._core.region_json())


def check(scene, cg=None):
    """The equilibrium and second-order stability verdict for one CG position, with the fields of
    ``poise check --json``.

    scene: a Scene, dict or file path. cg: (x, y) [m, W], exact numbers (int, Fraction, Decimal, str);
    default the scene's ``cg`` field. Floats are refused (0.1 != 1/10).

    Returns a dict: ``stability`` ("stable", "unstable", "critical", "none"), ``reason``, ``neutral``,
    ``modes`` (name, persisting contact ids, pole, inflection_pole, inflection_circle {center,
    squared_radius}, J_g; points in W [m]), ``deciding_mode``, ``margins`` (strip_margin_squared [m^2],
    s_lim_minus_s [N m], float ``min_eigenvalue_decimal``), ``cg``, ``equilibrium``, ``equilibrium_reason``,
    ``on_boundary``, ``friction_saturated``, ``contacts`` (witness forces [N, W] per contact: id, active,
    force, and ``nu`` as exact text: a rational or "sqrt(a/b)"), ``equilibrium_region``, ``notes``. Exact values are Fractions; ``*_decimal`` keys are
    floats for plotting only.
    """
    s = _as_scene(scene)
    if cg is None:
        return _results(s._core.check_json(None, None))
    x, y = _pair(cg, "cg")
    return _results(s._core.check_json(x, y))


def _pair(p, where):
    try:
        x, y = p
    except (TypeError, ValueError):
        raise InvalidArgument(f"{where}: expected two numbers (x, y), found {p!r}") from None
    return to_exact_text(x, f"{where}[0]"), to_exact_text(y, f"{where}[1]")


def certify(scenes, box):
    """Decides exactly whether every CG in the closed box is stable in every scene (``poise certify --json``).

    scenes: one scene or a list (terrain variants; all must hold). box: (x_min, y_min, x_max, y_max) [m, W],
    exact numbers. Returns a dict: ``certified``, ``cg_box``, ``explanation``, and when not certified
    ``failing_file``, ``failing_scene`` and ``counterexample`` {cg (exact, inside the box), equilibrium,
    stability, reason}.
    """
    if isinstance(scenes, (Scene, dict, str, os.PathLike)):
        scenes = [scenes]
    cores = [_as_scene(s)._core for s in scenes]
    try:
        b = list(box)
    except TypeError:
        raise InvalidArgument(f"box: expected (x_min, y_min, x_max, y_max), found {box!r}") from None
    if len(b) != 4:
        raise InvalidArgument(f"box: expected four numbers (x_min, y_min, x_max, y_max), found {len(b)}")
    texts = [to_exact_text(v, f"box[{i}]") for i, v in enumerate(b)]
    return _results(_core._certify_json(cores, texts))


class Verdict(enum.IntEnum):
    """Verdict codes of ``classify`` (same order as the stability strings of ``check``)."""
    NONE = 0       # no equilibrium
    UNSTABLE = 1
    CRITICAL = 2   # the second-order test cannot decide (scene-format.md); never reported as stable
    STABLE = 3

    @property
    def text(self):
        """The ``check`` string: "none", "unstable", "critical", "stable"."""
        return self.name.lower()


def classify(scene, cgs):
    """Classifies many CG positions at once: ``cgs`` an array-like of shape (N, 2) of (x, y) [m, W];
    returns an int8 NumPy array of Verdict codes (0 none, 1 unstable, 2 critical, 3 stable), the same
    answers as ``check(scene, cg)["stability"]``.

    Each float64 is taken at its exact binary value (0.1 means 0.1000000000000000055..., not 1/10): this
    is for maps and plots. Exact filtered classifiers against the region computed once, GIL released;
    non-finite entries raise InvalidArgument. A single exact CG: ``classify_exact``.
    """
    a = np.asarray(cgs, dtype=np.float64)
    if a.ndim == 1 and a.shape == (2,):
        a = a.reshape(1, 2)
    return _as_scene(scene)._core.classify(a)


def classify_exact(scene, cg):
    """Verdict of one CG (x, y) [m, W] given exactly (floats refused), from the same classifier."""
    x, y = _pair(cg, "cg")
    return Verdict(_as_scene(scene)._core.classify_exact(x, y))


# ----------------------------------------------------------------------------------------------- dynamics
class Model:
    """Multibody tree model (DeNOC; revolute/prismatic joints; fixed or 6-dof floating base).

    Generalized coordinates: one per link in link order; a floating base's first 6 are x, y, z along W
    [m] then ZYX Euler angles [rad]. Gravity ``gravity_W`` [m/s^2] (URDF: (0, 0, -9.81)).
    """

    def __init__(self, core):
        self._core = core

    @classmethod
    def from_urdf(cls, path, floating_base=False, allow_unphysical_inertia=False):
        """Reads a URDF (urdfdom): revolute/continuous and prismatic joints become links, fixed joints are
        merged into their parent; ``floating_base`` adds a 6-dof base. Inertias must be physical (positive
        semi-definite, principal moments satisfying the triangle inequalities); ``allow_unphysical_inertia``
        accepts triangle violations (as ``poise dynamics --allow-unphysical-inertia``; CAD exports such as
        the biped12 model need it). Raises InputError."""
        return cls(_core._read_urdf(os.fspath(path), bool(floating_base), bool(allow_unphysical_inertia)))

    @classmethod
    def from_file(cls, path, floating_base=False, allow_unphysical_inertia=False):
        """Reads a model by extension: ``.urdf`` or ``.json`` (JSON DH, lib/poise/dyn/README.md);
        ``allow_unphysical_inertia`` as in ``from_urdf``."""
        return cls(_core._read_model(os.fspath(path), bool(floating_base), bool(allow_unphysical_inertia)))

    @classmethod
    def from_dh_json(cls, text, source="<string>"):
        """A JSON DH model from text; ``source`` names it in errors."""
        return cls(_core._parse_dh_json(text, source))

    nv = property(lambda self: self._core.nv, doc="number of generalized coordinates")
    name = property(lambda self: self._core.name)
    num_floating = property(lambda self: self._core.num_floating, doc="6 with a floating base, else 0")
    gravity_W = property(lambda self: self._core.gravity_W, doc="gravity acceleration in W [m/s^2]")
    total_mass = property(lambda self: self._core.total_mass, doc="total mass [kg]")
    link_names = property(lambda self: self._core.link_names)
    joint_names = property(lambda self: self._core.joint_names)
    parents = property(lambda self: self._core.parents, doc="parent link index per link, -1 = the base")

    def __repr__(self):
        return f"<poise.Model {self.name!r}, nv={self.nv}, mass={self.total_mass:.6g} kg>"


InverseDynamics = collections.namedtuple("InverseDynamics", ["tau", "jarf", "qdd"])
InverseDynamics.__doc__ = ("tau: joint torques/forces (nv) [N m | N]; jarf: joint-axis reaction forces (nv) [N] "
                           "(moment [N m] for prismatic joints); qdd: the accelerations used (floating base: "
                           "with the solved base accelerations)")


def _vec(x, where):
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 1:
        raise InvalidArgument(f"{where}: expected a 1-D array, found shape {a.shape}")
    return a


def inverse_dynamics(model, q, qd, qdd, floating_base=False):
    """Recursive O(n) inverse dynamics: tau = I(q) qdd + C(q, qd) qd + gamma(q), with the JARF.

    q [rad | m], qd [rad/s | m/s], qdd [rad/s^2 | m/s^2], each nv. ``floating_base``: the base
    accelerations qdd[0:6] are solved (unactuated base) instead of prescribed. Returns InverseDynamics
    (tau, jarf, qdd) as NumPy arrays.
    """
    tau, jarf, acc = _core._inverse_dynamics(model._core, _vec(q, "q"), _vec(qd, "qd"), _vec(qdd, "qdd"),
                                             bool(floating_base))
    return InverseDynamics(tau, jarf, acc)


def gravity_torque(model, q):
    """Gravity vector gamma(q) (nv) [N m | N] and its JARF counterpart: a tuple (gamma, jarf)."""
    return _core._gravity_torque(model._core, _vec(q, "q"))


def forward_dynamics(model, q, qd, tau):
    """Accelerations qdd (nv) [rad/s^2 | m/s^2] from q, qd and tau (O(n) articulated recursion)."""
    return _core._forward_dynamics(model._core, _vec(q, "q"), _vec(qd, "qd"), _vec(tau, "tau"))


def generalized_inertia(model, q, reaction=False):
    """Generalized inertia matrix I(q) (nv x nv, symmetric positive definite) [kg m^2, kg m, kg] by composite
    bodies; with ``reaction=True`` the tuple (I, I_r) with the reaction inertia matrix (row i maps qdd to
    the inertial part of the JARF of joint i)."""
    I, Ir = _core._generalized_inertia(model._core, _vec(q, "q"))
    return (I, Ir) if reaction else I


# --------------------------------------------------------------------------------------------------- gait
def _spec_arg(spec):
    if isinstance(spec, dict):
        return json.dumps(_exact_json_walker(spec)), False
    if isinstance(spec, os.PathLike) or (isinstance(spec, str) and not spec.lstrip().startswith("{")):
        return os.fspath(spec), True
    if isinstance(spec, str):
        return spec, False
    raise InvalidArgument(f"spec: expected a walker spec file path, JSON text or dict, found {type(spec).__name__}")


def _exact_json_walker(d):
    # walker specs are floating point (dynamics): floats are fine here
    return d


class WalkResult:
    """A simulated walk: ``steps`` (list of dicts: time [s], knee_strike, length [m], clearance [m],
    hip_vx_min/max [m/s], work_* [J], contact [m, W], theta/theta_dot before/after heel strike [rad, rad/s]),
    ``fell``, ``fall_reason``, ``fall_step``, ``total_time`` [s], ``contacts`` (N x 2 stance-foot positions
    [m, W]), ``starts`` (state (theta, theta_dot) at each step start), ``power_repo``/``power_hip`` [W];
    ``units`` says SI or nondimensional (simplest walker)."""

    def __init__(self, d):
        self.__dict__.update(d)

    def __repr__(self):
        return f"<poise.WalkResult {self.name!r}: {len(self.steps)} steps, fell={self.fell}>"


class LimitCycle:
    """A period-k limit cycle: ``converged``, ``applicable``, ``message``, state ``theta``/``theta_dot``
    after heel strike [rad, rad/s], section coordinates ``x``, ``period`` [s], ``steps``, ``jacobian`` of the
    step map, ``floquet`` multipliers (complex NumPy array, by decreasing modulus), ``max_abs``, ``stable``
    (all |lambda| < 1), ``residual``, ``iterations``."""

    def __init__(self, d):
        d = dict(d)
        d["floquet"] = np.asarray(d["floquet"], dtype=np.complex128)
        self.__dict__.update(d)

    def __repr__(self):
        return f"<poise.LimitCycle converged={self.converged} period={self.period:.6g} stable={self.stable}>"


def walk(spec, steps=None):
    """Simulates a walker spec (poise-walker/1: kneed biped, compass gait, simplest walker) step by step, as
    ``poise walk``. spec: file path, JSON text or dict; ``steps`` overrides the spec's count. Raises
    InputError on a bad spec."""
    text, is_path = _spec_arg(spec)
    return WalkResult(_core._walk(text, is_path, -1 if steps is None else int(steps)))


def limit_cycle(spec, period=1, warmup_steps=10):
    """Finds the period-``period`` limit cycle of the walker (Newton on the step-to-step map after
    ``warmup_steps`` steps) and its Floquet multipliers, as ``poise walk --limit-cycle``."""
    text, is_path = _spec_arg(spec)
    return LimitCycle(_core._limit_cycle(text, is_path, int(period), int(warmup_steps)))


# ------------------------------------------------------------------------------------------ push recovery
has_push = _core.has_push  # False when poise was built without the MuJoCo plant (module sim)


class PushResult:
    """A push-recovery run (``poise push --json`` fields, SI units, W): ``recovered``, ``fall_reason``,
    ``fall_time`` [s] or None, ``recovery_time`` [s after the push start] or None, ``peak_com_excursion`` [m],
    ``min_vzmp_margin`` [m], ``friction_violations``, ``statics_left_at`` [s] or None (first time the CoM
    left the exact equilibrium strip), ``impulse`` [N s], ``mass`` [kg], ``com_height`` [m]; logged samples
    (one per control step) as NumPy arrays: ``t`` [s], ``p_WG``/``v_WG`` (N x 3) [m, m/s], ``L_W`` (N x 3)
    [kg m/s], ``vzmp`` (N x 2) [m], ``vzmp_margin`` (N, NaN without normal force) [m], ``f_contact_W``
    (N x 3) [N], ``tau`` (N x joints) [N m]."""

    def __init__(self, d):
        self.__dict__.update(d)

    def __repr__(self):
        return f"<poise.PushResult {self.name!r} {self.controller}: recovered={self.recovered}>"


def push(spec, controller=None):
    """Runs a push-recovery experiment of the biped (poise-push/1 spec: file path, JSON text or dict; the
    MuJoCo plant and a poise::ctrl controller), as ``poise push``. ``controller`` overrides the spec's:
    "momentum", "posture_hold" or "capture_point". Raises InputError on a bad spec. Relative model paths in
    text/dict specs resolve against the current directory."""
    if not has_push:
        raise RuntimeError("poise was built without push recovery (module sim / MuJoCo)")
    if isinstance(spec, dict):
        text, is_path = json.dumps(spec), False
    else:
        text, is_path = _spec_arg(spec)
    return PushResult(_core._push(text, is_path, os.getcwd(), controller or ""))
