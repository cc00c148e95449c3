"""steadfast: does a modular robot stay put on the ground, and how sure is that?

Python bindings of the steadfast library (the engine of the 2005 thesis
"Dynamic stability analysis of modular, self-reconfigurable robotic systems",
chapters 4-6): potential, percentage and guaranteed stability of a rigid body
on Coulomb-friction contacts, and the ground loads of an I-Cubes motion.

Quick start::

    import numpy as np, steadfast as sf
    d = 0.06
    pts = np.array([[0, 0, 0], [0, d, 0], [d, d, 0], [d, 0, 0], [d / 2, d / 2, 0]])
    problem = sf.Problem(pts, mu=0.3, friction="pyramid:4")
    report = sf.check(problem, reaction=[0, 0, 1, 0.03, -0.03, -0.01])
    report.verdict, report.forces.shape, report.percentage     # 'stable', (5, 3), 38.27...
    stable = sf.check_many(problem, np.tile(report.reaction, (1000, 1)))

Entry points
------------
Problem           contacts (points n x 3, normals, mu common or per contact) + friction model
ground_reaction   eq. (4.1): (F_R, M_O) from mass, centre of mass, forces, moments
loads_from_com    (F_R, M_O) of a moving body from m, CoM, its acceleration, dL/dt; O explicit
check             the full static analysis -> Report (the fields of `steadfast check --format json`)
potential         potential stability of one load by the fast path -> Verdict
Checker           fixed contacts: checker(w) -> bool in a fraction of a microsecond, .verdict, .many
check_many        many loads (m x 6) -> bool array (GIL released, rayon inside)
query_many        many loads (m x 6) -> bool array, fast answers without evidence
margin_many, mu_min_many, percentage_many   check()'s numbers for many loads
load_scenario     a scenario file (TOML / JSON) -> Scenario
urdf_scenario     a URDF robot's motion from its URDF text and arrays -> Scenario
analyze           stability of a motion -> Motion (arrays per step + the intervals)
InvalidInput      the exception for bad input (a ValueError) with .field, .reason, .line, .column

Batches take on_invalid="raise" (default) or "unknown" (a masked array
marks invalid rows). Problem, Scenario, Checker and the results pickle.

Arrays
------
Inputs are read as float64. A C- or F-ordered or strided float64 array is
borrowed without a copy; other real dtypes (float32, integers) are converted
to float64 once (one copy, documented here: ``np.asarray(x, dtype=float64)``);
bool, complex and object arrays are rejected with InvalidInput naming the field.
Outputs are fresh numpy arrays that own the library's results (no copy).
"""

from __future__ import annotations

import inspect
import json
import numbers
from dataclasses import dataclass, field as _field
from typing import Any, Optional, Sequence, Union

import numpy as np

from . import _native
from ._native import InvalidInput, Problem, Scenario, MAX_CONTACTS, MAX_LOADS, STANDARD_GRAVITY

__version__: str = _native.__version__

__all__ = [
    "__version__",
    "InvalidInput",
    "Problem",
    "Scenario",
    "Checker",
    "Report",
    "Verdict",
    "Motion",
    "ground_reaction",
    "loads_from_com",
    "check",
    "potential",
    "check_many",
    "query_many",
    "margin_many",
    "mu_min_many",
    "percentage_many",
    "load_scenario",
    "urdf_scenario",
    "equilibrium_region",
    "guaranteed_region",
    "robust_region",
    "analyze",
    "standard_instance",
    "standard_load",
    "STANDARD_GRAVITY",
    "MAX_CONTACTS",
    "MAX_LOADS",
]

ArrayLike = Any


def _invalid(field: str, reason: str) -> InvalidInput:
    e = InvalidInput(f"{field}: {reason}")
    e.field = field
    e.reason = reason
    e.line = e.column = None
    return e


def _plain(x: Any) -> Any:
    """`x` with numpy arrays and scalars as lists and floats, NaN as None
    (strict JSON has no NaN), recursively through dicts, lists and tuples."""
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, np.generic):
        return _plain(x.item())
    if isinstance(x, float) and x != x:
        return None
    return x


def _number(x: Any, field: str) -> float:
    """`x` as a float when it is a real number (not text, not a bool)."""
    v = x.item() if isinstance(x, np.ndarray) and x.ndim == 0 else x
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise _invalid(field, f"must be a number, got {x!r}")
    return float(v)


def _f64(x: ArrayLike, field: str, ndim: int) -> np.ndarray:
    """float64 view of `x` (no copy when it already is float64), or InvalidInput."""
    try:
        a = np.asarray(x)
    except Exception as e:  # ragged lists and the like
        raise _invalid(field, f"not an array of numbers: {e}") from None
    if a.dtype.kind not in "fiu":
        raise _invalid(field, f"must be real numbers, got dtype {a.dtype}")
    if a.ndim != ndim:
        want = {1: "(n,)", 2: "(n, k)"}[ndim]
        raise _invalid(field, f"must be a {ndim}-d array {want}, got shape {a.shape}")
    return a.astype(np.float64, copy=False)


def _vec(x: ArrayLike, field: str, n: int) -> list:
    a = _f64(x, field, 1)
    if a.shape[0] != n:
        raise _invalid(field, f"must have {n} components, got {a.shape[0]}")
    return a.tolist()


def _problem_init(
    points: ArrayLike,
    normals: Optional[ArrayLike] = None,
    mu: Union[float, ArrayLike] = 0.3,
    friction: str = "pyramid:4",
    reference_point: Optional[ArrayLike] = None,
    tangents: Optional[ArrayLike] = None,
) -> Problem:
    if np.ndim(mu) == 0:
        # A number, not text that parses as one (mu="0.5" is a mistake) nor a bool.
        m = mu.item() if isinstance(mu, np.ndarray) else mu
        if isinstance(m, (bool, np.bool_)) or not isinstance(m, numbers.Real):
            raise _invalid("mu", f"must be a number or one number per point, got {mu!r}")
        mu_arr, mu_common = None, float(m)
    else:
        mu_arr, mu_common = _f64(mu, "mu", 1), 0.0
    return _native.Problem(
        _f64(points, "points", 2),
        None if normals is None else _f64(normals, "normals", 2),
        mu_arr,
        mu_common,
        friction,
        None if reference_point is None else _vec(reference_point, "reference_point", 3),
        None if tangents is None else _f64(tangents, "tangents", 2),
    )


def make_problem(
    points: ArrayLike,
    normals: Optional[ArrayLike] = None,
    mu: Union[float, ArrayLike] = 0.3,
    friction: str = "pyramid:4",
    reference_point: Optional[ArrayLike] = None,
    tangents: Optional[ArrayLike] = None,
) -> Problem:
    """A contact problem (thesis §4, Fig. 4.2): contacts, a friction model
    and the reference point O of the moments.

    Parameters
    ----------
    points : array_like, (n, 3)
        The contact points P_i, m (n >= 1; a point or a line support is
        allowed, the moment about it must then vanish).
    normals : array_like, (n, 3), optional
        Inward normals (default +z, the ground); normalised.
    mu : float or array_like (n,), default 0.3
        The common friction coefficient, or one per contact (a number, not
        text).
    friction : str, default "pyramid:4"
        "pyramid:N" (inscribed, N even >= 4), "outer:N" or "cone".
    reference_point : array_like (3,), optional
        O, the point M_O is taken about, m (default: the first contact, as
        the thesis; hpp takes the world origin, see `loads_from_com`).
    tangents : array_like, (n, 3), optional
        The first tangent t1 orienting each pyramid (default: world x
        projected on the tangent plane).

    Returns
    -------
    Problem

    Raises
    ------
    InvalidInput
        Naming the field (``points``, ``mu``, ``contacts[2].normal``, ...).
    """
    return _problem_init(points, normals, mu, friction, reference_point, tangents)


# `steadfast.Problem(...)` takes the same arguments as make_problem (numpy
# conversion included); the native class stays the type.
class _ProblemMeta(type):
    def __instancecheck__(cls, obj: object) -> bool:
        return isinstance(obj, _native.Problem)

    def __call__(cls, *args: Any, **kwargs: Any) -> Problem:  # type: ignore[override]
        return _problem_init(*args, **kwargs)


class Problem(metaclass=_ProblemMeta):  # type: ignore[no-redef]
    __doc__ = make_problem.__doc__
    # What inspect.signature (and Jupyter's `Problem?`) shows, instead of
    # the metaclass' (*args, **kwargs).
    __signature__ = inspect.signature(make_problem)


def standard_instance(contacts: int, friction: str = "pyramid:4") -> _native.Problem:
    """The library's standard benchmark instance.

    Parameters
    ----------
    contacts : int
        n_c >= 4: the 4 corners of a 0.06 m square centred on O = the world
        origin, then grid-cell centres; normals +z, μ = 0.3.
    friction : str, default "pyramid:4"

    Returns
    -------
    Problem
    """
    return _native.standard_instance(int(contacts), friction)


def standard_load() -> np.ndarray:
    """The load of thesis eq. (4.21).

    Returns
    -------
    numpy.ndarray, (6,)
        F_R = (0.2, 0.1, 5) N, M_O = (0.01, 0.01, 0.05) N·m.
    """
    return np.array(_native.standard_load())


def ground_reaction(
    problem: _native.Problem,
    mass: float,
    center_of_mass: ArrayLike,
    forces: Optional[ArrayLike] = None,
    force_points: Optional[ArrayLike] = None,
    moments: Optional[ArrayLike] = None,
    gravity: Optional[ArrayLike] = None,
) -> np.ndarray:
    """Thesis eq. (4.1): the ground reaction that balances a static body.

    Parameters
    ----------
    problem : Problem
        Its O is the point M_O is taken about.
    mass : float
        m_b, kg.
    center_of_mass : array_like (3,)
        C_m, m.
    forces : array_like (k, 3), optional
        External forces F_ex, N, applied at `force_points`.
    force_points : array_like (k, 3), optional
        Their points of application, m.
    moments : array_like (j, 3), optional
        Free external moments, N·m.
    gravity : array_like (3,), optional
        g, m/s² (default 9.80665 m/s² along -z).

    Returns
    -------
    numpy.ndarray, (6,)
        (F_R in N, M_O in N·m about O), rounding noise removed.
    """

    def rows(x: Optional[ArrayLike], name: str) -> Optional[np.ndarray]:
        if x is None:
            return None
        a = _f64(x, name, 2) if np.ndim(x) == 2 else _f64(np.atleast_2d(x), name, 2)
        return a

    m = _number(mass, "mass")
    return np.array(
        _native.ground_reaction(
            problem,
            m,
            _vec(center_of_mass, "center_of_mass", 3),
            rows(forces, "forces"),
            rows(force_points, "force_points"),
            rows(moments, "moments"),
            None if gravity is None else _vec(gravity, "gravity", 3),
        )
    )


def loads_from_com(
    mass: float,
    com: ArrayLike,
    com_acc: ArrayLike = 0.0,
    dL: ArrayLike = 0.0,
    gravity: Optional[ArrayLike] = None,
    *,
    reference_point: Union[_native.Problem, ArrayLike],
) -> np.ndarray:
    """The ground reaction (F_R, M_O) that moves a body as its centroidal
    quantities say (Newton-Euler about the centre of mass), for the loads of
    a dynamic motion from a whole-body stack (pinocchio, hpp, a planner).

    F_R = m (c̈ − g) and M_O = (c − O) × F_R + L̇_G: what the contacts must
    supply, in the form `check`, `check_many`, `query_many` and `Checker`
    take. With c̈ = 0 and L̇_G = 0 this is thesis eq. (4.1) with only the
    weight (`ground_reaction`).

    Parameters
    ----------
    mass : float
        m, kg (> 0).
    com : array_like, (3,) or (k, 3)
        c, the centre of mass, m, in the problem's world frame.
    com_acc : array_like, (3,) or (k, 3), default 0
        c̈, the centre of mass' acceleration, m/s².
    dL : array_like, (3,) or (k, 3), default 0
        L̇_G, the rate of the angular momentum about the centre of mass
        (pinocchio's ``dhg.angular``, hpp's L̇), N·m.
    gravity : array_like, (3,), optional
        g, m/s²; default (0, 0, −STANDARD_GRAVITY), 9.80665 m/s² (hpp and
        pinocchio use 9.81: pass ``[0, 0, -9.81]`` to match them).
    reference_point : Problem or array_like (3,), keyword-only, required
        O, the point M_O is taken about: a Problem's own O (the first
        contact unless it was set; hpp takes the world origin, pinocchio's
        centroidal quantities the CoM), or a point, m.

    Returns
    -------
    numpy.ndarray, (6,) or (k, 6)
        Rows (F_R in N, M_O in N·m about O).
    """
    m = _number(mass, "mass")
    if not (m > 0 and np.isfinite(m)):
        raise _invalid("mass", f"must be a positive number of kg, got {mass!r}")
    if isinstance(reference_point, _native.Problem):
        o = np.array(reference_point.reference_point)
    else:
        o = np.array(_vec(reference_point, "reference_point", 3))
    g = np.array([0.0, 0.0, -STANDARD_GRAVITY]) if gravity is None else np.array(_vec(gravity, "gravity", 3))

    def rows(x: ArrayLike, name: str) -> np.ndarray:
        a = np.asarray(x)
        if a.ndim == 0:
            a = np.full(3, a)
        a = _f64(a, name, a.ndim)
        if a.shape[-1:] != (3,) or a.ndim > 2:
            raise _invalid(name, f"must have shape (3,) or (k, 3), got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise _invalid(name, "must be finite")
        return a

    c, a, dl = rows(com, "com"), rows(com_acc, "com_acc"), rows(dL, "dL")
    try:
        c, a, dl = np.broadcast_arrays(c, a, dl)
    except ValueError:
        raise _invalid("com_acc", f"shapes {c.shape}, {a.shape}, {dL!r} do not match") from None
    f = m * (a - g)
    out = np.concatenate([f, np.cross(c - o, f) + dl], axis=-1)
    return out


@dataclass
class Verdict:
    """Potential stability with its evidence (re-checked in plain arithmetic).

    verdict: "stable", "unstable" or "unknown" (a solver failure: never
    counted as stable). forces: (n, 3) witness contact forces when stable.
    certificate: {"direction": (6,), "load_value": float} when unstable: a
    wrench direction c with c·w_i >= 0 for everything the contacts can push
    and c·(F_R, M_O) = load_value < 0. reason: why, when unknown.
    """

    verdict: str
    forces: Optional[np.ndarray] = None
    certificate: Optional[dict] = None
    reason: Optional[str] = None

    @property
    def stable(self) -> bool:
        return self.verdict == "stable"

    @classmethod
    def _from(cls, d: dict) -> "Verdict":
        return cls(d["verdict"], d.get("forces"), d.get("certificate"), d.get("reason"))

    def to_dict(self) -> dict:
        """The verdict as plain JSON values (lists, floats, str), the form of
        `steadfast check --format json`'s "potential" entry (without its
        model and tolerance): ``json.dumps(v.to_dict())`` works."""
        return _plain({"verdict": self.verdict, "forces": self.forces,
                       "certificate": self.certificate, "reason": self.reason})


@dataclass
class Report:
    """Everything `check` found: the fields of `steadfast check --format json`.

    `data` is that JSON document as a dict (field for field); the attributes
    are shortcuts: verdict, forces ((n, 3) array or None), certificate,
    margin, mu_min, percentage (PS in %, or None), guaranteed (bool or None),
    reaction ((6,) array: F_R, M_O) and reference_point.
    """

    data: dict = _field(repr=False)

    @property
    def verdict(self) -> str:
        return self.data["potential"]["verdict"]

    @property
    def stable(self) -> bool:
        return self.verdict == "stable"

    @property
    def forces(self) -> Optional[np.ndarray]:
        f = self.data["potential"].get("forces")
        return None if f is None else np.array(f, dtype=np.float64).reshape(-1, 3)

    @property
    def certificate(self) -> Optional[dict]:
        c = self.data["potential"].get("certificate")
        if c is None:
            return None
        return {**c, "direction": np.array(c["direction"], dtype=np.float64)}

    @property
    def margin(self) -> Optional[float]:
        return self.data["margin"]

    @property
    def mu_min(self) -> Optional[float]:
        return self.data["mu_min"]

    @property
    def percentage(self) -> Optional[float]:
        p = self.data["percentage"]
        return None if p is None else p["value"]

    @property
    def guaranteed(self) -> Optional[bool]:
        g = self.data["guaranteed"]
        # None also when it is unknown (no proof either way).
        return None if g is None or "unknown" in g else bool(g["verdict"])

    @property
    def reaction(self) -> np.ndarray:
        loads = self.data["loads"]
        return np.array(loads["F_R"] + loads["M_O"], dtype=np.float64)

    @property
    def reference_point(self) -> np.ndarray:
        return np.array(self.data["loads"]["reference_point"], dtype=np.float64)

    def __getitem__(self, key: str) -> Any:
        return self.data[key]

    def to_dict(self) -> dict:
        """The JSON document of `steadfast check --format json` (a copy):
        ``json.dumps(report.to_dict())`` works."""
        return json.loads(json.dumps(self.data))

    def __repr__(self) -> str:
        return (
            f"Report(verdict={self.verdict!r}, margin={self.margin}, mu_min={self.mu_min}, "
            f"percentage={self.percentage}, guaranteed={self.guaranteed})"
        )


def _reaction_from(
    problem: _native.Problem,
    reaction: Optional[ArrayLike],
    F_R: Optional[ArrayLike],
    M_O: Optional[ArrayLike],
    mass: Optional[float],
    center_of_mass: Optional[ArrayLike],
    forces: Optional[ArrayLike],
    force_points: Optional[ArrayLike],
    moments: Optional[ArrayLike],
    gravity: Optional[ArrayLike],
) -> list:
    given = [
        name
        for name, v in (("reaction", reaction), ("F_R", F_R), ("mass", mass))
        if v is not None
    ]
    if reaction is not None and (F_R is not None or M_O is not None):
        raise _invalid("reaction", "give either `reaction` or (`F_R`, `M_O`), not both")
    if mass is not None and (reaction is not None or F_R is not None or M_O is not None):
        raise _invalid("mass", "give either the loads (mass, centre of mass, ...) or the reaction, not both")
    if not given and M_O is None:
        raise _invalid("reaction", "missing: give `reaction` (6,), `F_R` and `M_O`, or `mass` and `center_of_mass`")
    if reaction is not None:
        return _vec(reaction, "reaction", 6)
    if mass is not None:
        if center_of_mass is None:
            raise _invalid("center_of_mass", "missing: needed with `mass`")
        return ground_reaction(problem, mass, center_of_mass, forces, force_points, moments, gravity).tolist()
    if F_R is None or M_O is None:
        raise _invalid("F_R" if F_R is None else "M_O", "missing: give both F_R and M_O")
    return _vec(F_R, "F_R", 3) + _vec(M_O, "M_O", 3)


def check(
    problem: Union[_native.Problem, _native.Scenario],
    reaction: Optional[ArrayLike] = None,
    *,
    F_R: Optional[ArrayLike] = None,
    M_O: Optional[ArrayLike] = None,
    mass: Optional[float] = None,
    center_of_mass: Optional[ArrayLike] = None,
    forces: Optional[ArrayLike] = None,
    force_points: Optional[ArrayLike] = None,
    moments: Optional[ArrayLike] = None,
    gravity: Optional[ArrayLike] = None,
    friction: Optional[str] = None,
    bounds: bool = False,
    method: str = "auto",
    hs: Optional[float] = None,
    samples: int = 100_000,
    seed: int = 0,
    sampler: str = "auto",
    cone_width: float = 1e-6,
    independent: Optional[Sequence[int]] = None,
) -> Report:
    """The static analysis of one load (the library's `analyze_static`).

    Potential stability with its evidence (§4.1), robustness margin, μ_min,
    percentage stability PS (eq. 4.23) and guaranteed stability (§4.3).

    Parameters
    ----------
    problem : Problem or Scenario
        A static Scenario brings its own loads.
    reaction : array_like (6,), optional
        (F_R in N, M_O in N·m about the problem's O).
    F_R, M_O : array_like (3,), optional
        The same in two parts.
    mass, center_of_mass, forces, force_points, moments, gravity : optional
        The loads of eq. (4.1) instead (see `ground_reaction`; kg, m, N,
        N·m, m/s²).
    friction : str, optional
        Overrides the model ("pyramid:N", "outer:N", "cone").
    bounds : bool, default False
        Also the inscribed pyramid, cone and outer pyramid.
    method : {"auto", "exact", "grid", "monte-carlo"}, default "auto"
        How PS is computed.
    hs : float, optional
        Grid spacing of "grid", N.
    samples, seed, sampler : optional
        Monte Carlo settings (sampler "auto", "rejection", "hit-and-run").
    cone_width : float, default 1e-6
        Relative width of the band PS treats as the cone's boundary.
    independent : sequence of int, optional
        The chart's independent contacts as 1-based numbers (P1 … Pn, as in
        the scenario files and the CLI).

    Returns
    -------
    Report
        The fields of ``steadfast check --format json`` (`Report.data`).
    """
    pct = dict(
        bounds=bounds,
        method=method,
        hs=hs,
        samples=int(samples),
        seed=int(seed),
        sampler=sampler,
        cone_width=float(cone_width),
        independent=None if independent is None else [int(i) for i in independent],
    )
    if isinstance(problem, _native.Scenario):
        if any(v is not None for v in (reaction, F_R, M_O, mass)):
            raise _invalid("reaction", "a scenario brings its own loads")
        text = problem.check_json(friction=friction, **pct)
    else:
        if not isinstance(problem, _native.Problem):
            raise _invalid("problem", f"must be a Problem or a Scenario, got {type(problem).__name__}")
        if friction is not None:
            problem = problem.with_friction(friction)
        r = _reaction_from(problem, reaction, F_R, M_O, mass, center_of_mass, forces, force_points, moments, gravity)
        text = _native.check_json(problem, r, **pct)
    return Report(json.loads(text))


def potential(problem: _native.Problem, reaction: ArrayLike) -> Verdict:
    """Potential stability (§4.1) of one load by the fast path (edge
    simplex; its evidence re-checked, Clarabel where it cannot).

    Parameters
    ----------
    problem : Problem
    reaction : array_like (6,)
        (F_R in N, M_O in N·m about the problem's O).

    Returns
    -------
    Verdict
        Use a `Checker` for many single loads on the same contacts.
    """
    return Verdict._from(_native.potential(problem, _vec(reaction, "reaction", 6)))


class Checker(_native.Checker):
    """Potential stability of single loads on fixed contacts (the library's
    repeated checker): the face matrix of the contact wrench cone is built
    once, then each query is one mat-vec.

    Parameters
    ----------
    problem : Problem
        The contacts, friction model and reference point O the checker is
        bound to.

    Examples
    --------
    >>> checker = Checker(standard_instance(4))
    >>> bool(checker(standard_load()))
    True

    Calling the checker, ``checker(wrench)``, answers whether the wrench
    (F_R in N, M_O in N·m about the problem's O; a float64 array or any
    sequence of 6 numbers) is potentially stable: the face test of
    `query_many`, no evidence. `verdict` gives the re-checked verdict with
    its evidence, `many` the answers for the rows of an (m, 6) array.
    Checkers pickle (as their problem) and are safe to share between
    threads.
    """

    def verdict(self, wrench: ArrayLike) -> "Verdict":
        """The verdict on `wrench` = (F_R, M_O), (6,), with re-checked evidence.

        Returns
        -------
        Verdict
            "stable" with witness forces (n, 3) in N, "unstable" with a
            Farkas certificate, or "unknown" (a solver failure).
        """
        return Verdict._from(super().verdict(wrench))

    def many(self, loads: ArrayLike, *, on_invalid: str = "raise") -> np.ndarray:
        """The checker's answer for every row (F_R, M_O) of `loads`, (m, 6).

        Parameters
        ----------
        loads : array_like, (m, 6)
            Rows (F_R in N, M_O in N·m about the problem's O).
        on_invalid : {"raise", "unknown"}, default "raise"
            As for check_many.

        Returns
        -------
        numpy.ndarray of bool, (m,), or numpy.ma.MaskedArray with on_invalid="unknown"
            True where potentially stable. The GIL is released.
        """
        stable, mask = self._many(_f64(loads, "loads", 2), on_invalid)
        return _masked(stable, mask)


def _masked(stable: np.ndarray, mask: Optional[np.ndarray]) -> np.ndarray:
    """`stable`, or with a mask of invalid rows a numpy masked array."""
    return stable if mask is None else np.ma.MaskedArray(stable, mask=mask)


def check_many(
    problem: _native.Problem, loads: ArrayLike, *, detail: bool = False, on_invalid: str = "raise"
):
    """Potential stability (thesis §4.1) of every row of `loads`.

    Parameters
    ----------
    problem : Problem
    loads : array_like, (m, 6)
        Rows (F_R in N, M_O in N·m about the problem's O). A float64 array
        (any strides) is borrowed without a copy. At most MAX_LOADS rows
        per call: chunk larger sweeps.
    detail : bool, default False
        Also return the Verdict of every row (witness forces or certificate).
    on_invalid : {"raise", "unknown"}, default "raise"
        A row with a NaN, an infinity or a value out of range: "raise"
        raises InvalidInput naming it (``loads[5].F_R[0]``); "unknown"
        answers it not stable and returns a masked array whose mask marks
        the invalid rows (their Verdict is "unknown" with the reason).

    Returns
    -------
    numpy.ndarray of bool, (m,), or numpy.ma.MaskedArray with on_invalid="unknown"
        True = potentially stable with a re-checked witness; unstable and
        unknown are False. With ``detail=True``: (stable, [Verdict, ...]).

    The GIL is released while the library's rayon batch checker runs, so
    several Python threads may call it at once.
    """
    a = _f64(loads, "loads", 2)
    stable, mask, details = _native.check_many(problem, a, detail, on_invalid)
    out = _masked(stable, mask)
    if detail:
        return out, [Verdict._from(d) for d in details]
    return out


def query_many(problem: _native.Problem, loads: ArrayLike, *, on_invalid: str = "raise"):
    """The fast yes/no of every row (F_R, M_O) of `loads`, (m, 6).

    The library's BatchQuery (face matrix, an f32 screen with a proven error
    bound, the f64 face test near a face), with no evidence built, so many
    times faster per load than check_many. Unknown counts as not stable;
    use check_many (or potential) for the verdict with its evidence.

    Parameters
    ----------
    problem : Problem
    loads : array_like, (m, 6)
        Rows (F_R in N, M_O in N·m about the problem's O); at most
        MAX_LOADS rows per call.
    on_invalid : {"raise", "unknown"}, default "raise"
        As for check_many: "unknown" answers an invalid row not stable and
        returns a masked array marking it.

    Returns
    -------
    numpy.ndarray of bool, (m,), or numpy.ma.MaskedArray with on_invalid="unknown"
    """
    stable, mask = _native.query_many(problem, _f64(loads, "loads", 2), on_invalid)
    return _masked(stable, mask)


def margin_many(problem: _native.Problem, loads: ArrayLike, *, on_invalid: str = "raise") -> np.ndarray:
    """The robustness margin of every row of `loads`, as `check` reports it.

    Parameters
    ----------
    problem : Problem
    loads : array_like, (m, 6)
        Rows (F_R in N, M_O in N·m about the problem's O).
    on_invalid : {"raise", "unknown"}, default "raise"
        As for check_many ("unknown": NaN and a masked array).

    Returns
    -------
    numpy.ndarray of float, (m,)
        The signed margin ε (≥ 0: a box of that radius around the load is
        stable; < 0: minus the distance to the stable set) per unit
        ‖F_R‖ (``Report.data["margin_norm"]`` says the norm); NaN where the
        verdict is unknown. Rows run in parallel with the GIL released.
    """
    values, mask = _native.margin_many(problem, _f64(loads, "loads", 2), on_invalid)
    return values if mask is None else np.ma.MaskedArray(values, mask=mask)


def mu_min_many(problem: _native.Problem, loads: ArrayLike, *, on_invalid: str = "raise") -> np.ndarray:
    """μ_min (thesis Fig. 4.11) of every row of `loads`, as `check` reports it.

    Parameters
    ----------
    problem : Problem
        Its per-contact μ are replaced by the common μ sought.
    loads : array_like, (m, 6)
        Rows (F_R in N, M_O in N·m about the problem's O).
    on_invalid : {"raise", "unknown"}, default "raise"
        As for check_many.

    Returns
    -------
    numpy.ndarray of float, (m,)
        The smallest common friction coefficient that holds the load
        (dimensionless); +inf where no μ suffices, NaN where the solver
        could not decide. Rows run in parallel with the GIL released.
    """
    values, mask = _native.mu_min_many(problem, _f64(loads, "loads", 2), on_invalid)
    return values if mask is None else np.ma.MaskedArray(values, mask=mask)


def percentage_many(
    problem: _native.Problem,
    loads: ArrayLike,
    *,
    method: str = "auto",
    hs: Optional[float] = None,
    samples: int = 100_000,
    seed: int = 0,
    sampler: str = "auto",
    cone_width: float = 1e-6,
    independent: Optional[Sequence[int]] = None,
    on_invalid: str = "raise",
) -> np.ndarray:
    """Percentage stability PS (thesis eq. 4.23) of every row of `loads`.

    Parameters
    ----------
    problem : Problem
        Contacts on one plane, n_c >= 4 (else InvalidInput naming
        ``contacts``).
    loads : array_like, (m, 6)
        Rows (F_R in N, M_O in N·m about the problem's O).
    method, hs, samples, seed, sampler, cone_width, independent
        As for `check` (every row uses the same seed).
    on_invalid : {"raise", "unknown"}, default "raise"
        As for check_many.

    Returns
    -------
    numpy.ndarray of float, (m,)
        PS in % (the value `check` reports with the same options); NaN
        where it is unknown or the default method cannot compute it. Rows
        run in parallel with the GIL released.
    """
    values, mask = _native.percentage_many(
        problem, _f64(loads, "loads", 2), method, hs, int(samples), int(seed), sampler, float(cone_width),
        None if independent is None else [int(i) for i in independent], on_invalid,
    )
    return values if mask is None else np.ma.MaskedArray(values, mask=mask)


def load_scenario(path: str) -> _native.Scenario:
    """Reads a scenario file as the CLI reads it.

    Parameters
    ----------
    path : str or os.PathLike
        TOML, or JSON by its .json extension: static (contacts and loads,
        use `check`) or a motion (a ``[robot]`` table, use `analyze`), of
        the I-Cubes or of a URDF robot; CSV joint samples (``csv = ...``)
        and the URDF file (``robot.urdf``) are read relative to the file. A
        planning problem is refused.

    Returns
    -------
    Scenario

    Raises
    ------
    InvalidInput
        Naming the field, with ``.line`` and ``.column`` for text errors.
    """
    return _native.load_scenario(str(path))


def _json_value(x: Any, field: str) -> Any:
    """`x` as JSON values (numpy arrays and scalars as lists and floats),
    recursively; a non-finite number or an object JSON has no value for is
    InvalidInput naming its field (JSON has no NaN, and the library's
    reader would only see a syntax error)."""
    if isinstance(x, dict):
        return {str(k): _json_value(v, f"{field}.{k}" if field else str(k)) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        x = x.tolist()
    if isinstance(x, (list, tuple)):
        return [_json_value(v, f"{field}[{i}]") for i, v in enumerate(x)]
    if isinstance(x, np.generic):
        x = x.item()
    if x is None or isinstance(x, (str, bool, int)):
        return x
    if isinstance(x, float):
        if x != x or x in (float("inf"), float("-inf")):
            raise _invalid(field, f"must be finite, got {x}")
        return x
    raise _invalid(field, f"not a JSON value: {type(x).__name__}")


def _samples(t: ArrayLike, q: ArrayLike, field: str) -> dict:
    """Cubic samples (t_k, q_k) of one joint, as a scenario file writes them."""
    ta, qa = _f64(t, f"{field}.t", 1), _f64(q, f"{field}.q", 1)
    if ta.shape != qa.shape:
        raise _invalid(field, f"t and q must have the same length, got {ta.shape[0]} and {qa.shape[0]}")
    return {"kind": "samples", "samples": np.stack([ta, qa], axis=1), "interpolation": "cubic"}


def _motion_document(motion: Any, joints: Optional[Sequence[str]]) -> dict:
    """The `motion` table of a URDF scenario: joint name -> trajectory."""
    if joints is not None:
        # One array, laid out as the scenario's CSV motion: t, then a column per joint.
        names = [str(j) for j in joints]
        a = _f64(motion, "motion", 2)
        if a.shape[1] != 1 + len(names):
            raise _invalid(
                "motion",
                f"with joints= ({len(names)} names) must have shape (k, {1 + len(names)}): "
                f"t, then one column per joint; got {a.shape}",
            )
        if len(set(names)) != len(names):
            raise _invalid("joints", "a joint is named twice")
        return {n: _samples(a[:, 0], a[:, 1 + i], f"motion.{n}") for i, n in enumerate(names)}
    if not isinstance(motion, dict):
        raise _invalid(
            "motion",
            "must map joint names to trajectories, or be one 2-d array (t, one column per joint) "
            f"with joints=; got {type(motion).__name__}",
        )
    out: dict = {}
    for name, m in motion.items():
        field = f"motion.{name}"
        if isinstance(m, dict):
            # {"q0", "qf", "t_f"}: the quintic of eq. (5.32), unless it says its kind.
            out[str(name)] = {"kind": "quintic", **m}
        elif isinstance(m, (tuple, list)) and len(m) == 2:
            out[str(name)] = _samples(m[0], m[1], field)
        else:
            raise _invalid(
                field,
                "must be a dict {q0, qf, t_f} (a quintic) or a pair (t, q) of 1-d arrays (cubic samples); "
                f"got {type(m).__name__}",
            )
    return out


def _contacts_document(contacts: Any) -> Any:
    """"geometry", a table (passed through), or the points (n, 3) / contact
    tables of a listed contact set."""
    if isinstance(contacts, (str, dict)):
        return contacts
    if isinstance(contacts, (list, tuple)) and contacts and all(isinstance(c, dict) for c in contacts):
        return list(contacts)
    points = _f64(contacts, "contacts", 2)
    if points.shape[1] != 3:
        raise _invalid("contacts", f"points must have shape (n, 3), got {points.shape}")
    return [{"position": p} for p in points]


def _merge(doc: dict, more: dict) -> dict:
    """`doc` with `more`'s fields, tables merged key by key (so `robot={"base": ...}`
    adds to the robot table instead of replacing it)."""
    for k, v in more.items():
        if isinstance(v, dict) and isinstance(doc.get(k), dict):
            _merge(doc[k], v)
        else:
            doc[k] = v
    return doc


def urdf_scenario(
    urdf: str,
    *,
    motion: Any,
    mu: float,
    h: Optional[float] = None,
    n_d: Optional[int] = None,
    t_f: Optional[float] = None,
    posture: Optional[dict] = None,
    contacts: Any = "geometry",
    friction: Optional[str] = None,
    base_xyz: Optional[ArrayLike] = None,
    base_rpy: Optional[ArrayLike] = None,
    gravity: Optional[float] = None,
    contact_tolerance: Optional[float] = None,
    name: Optional[str] = None,
    joints: Optional[Sequence[str]] = None,
    **more: Any,
) -> _native.Scenario:
    """A URDF robot's motion scenario from its URDF text and arrays: the
    scenario file of docs/urdf.md without the files.

    The arguments become the document such a file holds (as JSON), which the
    library's one scenario reader checks: every field is named, defaulted
    and refused exactly as in a file. The model is built once, so a bad
    joint name or a joint without a trajectory is refused here.

    Parameters
    ----------
    urdf : str
        The URDF *text* (not a path: ``open(path).read()``).
    motion : dict or 2-d array
        Joint name -> a dict ``{"q0", "qf", "t_f"}`` (rad or m, s: the
        quintic of eq. 5.32; a dict with ``"kind"`` is passed as written),
        or a pair ``(t, q)`` of 1-d arrays (s; rad or m: cubic samples).
        Or one (k, 1 + J) array, t then one column per joint of
        ``joints``, as a CSV motion file.
    mu : float
        The common coefficient of static friction.
    h, n_d : optional
        The grid: step h (s) or N_d intervals (one of them).
    t_f : float, optional
        The end of the analysis, s (default: the longest motion's end).
    posture : dict, optional
        Joint name -> value (rad, or m) of the joints held still.
    contacts : "geometry", (n, 3) points, a list of contact dicts or a table
        ``"geometry"``: the base link's collision shapes on the ground.
    friction : str, optional
        ``pyramid:N`` (default ``pyramid:4``), ``outer:N`` or ``cone``.
    base_xyz, base_rpy : (3,), optional
        The base link frame's pose in F_0 (m; rad, URDF roll-pitch-yaw).
    gravity : float, optional
        g, m/s², along -z (default 9.81).
    contact_tolerance : float, optional
        m, for ``contacts="geometry"`` (default 1e-6).
    name : str, optional
        The scenario's title.
    joints : list of str, optional
        The column names of a 2-d ``motion`` array.
    **more
        Any other field of the scenario document, passed through as written
        (``description``, ``h_s``, ...); a table (dict) is merged into the
        one the arguments above make, so ``robot={...}`` adds fields to the
        robot table. The library names a field it does not know.

    Returns
    -------
    Scenario
        ``is_urdf`` is True; `analyze`, ``problem()`` and the regions with
        ``at=`` take it, and it pickles with its URDF text.

    Raises
    ------
    InvalidInput
        Naming the field: ``motion.<joint>`` (not a joint of the URDF, a
        fixed joint, missing, a bad trajectory or shape), ``joints``,
        ``robot.posture.<joint>``, ``robot.urdf`` (the URDF text), ``mu``,
        ``discretisation.h``, ``contacts``, ...
    """
    if not isinstance(urdf, str):
        raise _invalid("urdf", f"must be the URDF text (a str), got {type(urdf).__name__}")
    robot: dict = {"urdf": "<urdf_scenario>"}
    for key, value in (("base_xyz", base_xyz), ("base_rpy", base_rpy), ("gravity", gravity), ("posture", posture)):
        if value is not None:
            robot[key] = value
    doc: dict = {
        "robot": robot,
        "motion": _motion_document(motion, joints),
        "discretisation": {k: v for k, v in (("h", h), ("n_d", n_d), ("t_f", t_f)) if v is not None},
        "mu": mu,
        "contacts": _contacts_document(contacts),
    }
    for key, value in (("friction", friction), ("contact_tolerance", contact_tolerance), ("name", name)):
        if value is not None:
            doc[key] = value
    text = json.dumps(_json_value(_merge(doc, more), ""), allow_nan=False)
    return _native.urdf_scenario_json(text, urdf, "<urdf_scenario>")


def equilibrium_region(
    scenario: _native.Scenario, friction: Optional[str] = None, at: Optional[float] = None
) -> dict:
    """Where the centre of mass may go: the equilibrium region of a static
    scenario, or of a motion at time ``at`` (the CoM moved across gravity,
    everything else held), as ``steadfast region --format json`` prints it
    under ``equilibrium``.

    Parameters
    ----------
    scenario : Scenario
        A static scenario with ``loads`` (mass and centre of mass), or a
        motion scenario with ``at``.
    friction : str, optional
        A pyramid model overriding the scenario's (``pyramid:N`` or
        ``outer:N``; the cone's region is not a polygon and is refused).
    at : float, optional
        For a motion scenario: the instant T, s (0 <= T <= t_f). The load is
        the robot's at T: its mass, its CoM and the Newton-Euler inertial
        force (at the CoM) and moment, held while the CoM moves.

    Returns
    -------
    dict
        ``kind`` (``"polygon"``, ``"empty"``, ``"unbounded"`` or
        ``"unknown"`` with ``reason``); for a polygon ``axes`` (the plane's
        u, v, unit vectors perpendicular to g), ``vertices`` (each ``com``,
        m, counter-clockwise seen against g, and the re-checked contact
        ``forces``, N), ``edges`` (outward ``normal`` in (u, v), the CoM
        ``beyond`` the edge and its re-checked ``certificate``) and ``lps``.

    Raises
    ------
    InvalidInput
        Naming the field: ``loads`` (the scenario gives a ``reaction``),
        ``friction`` (the cone), ``loads.mass`` (no weight), ``at`` (given
        for a static scenario, missing for a motion), ``t`` (outside the
        motion).
    """
    return json.loads(scenario.region_json(friction, at))


def guaranteed_region(
    scenario: _native.Scenario,
    friction: Optional[str] = None,
    at: Optional[float] = None,
    rays: int = 32,
) -> Optional[dict]:
    """The guaranteed region (PS = 100 %, thesis section 4.3), as
    ``steadfast region --what guaranteed --format json`` prints it under
    ``guaranteed`` (docs/regions.md).

    Parameters are those of :func:`equilibrium_region`, and ``rays``, the
    number of rays (>= 3) bracketing the region where its exact pieces
    would exceed their work bound.

    Returns
    -------
    dict or None
        ``kind`` ``"equilibrium"`` (no tangential load: the equilibrium
        region itself), ``"exact"`` (a pyramid model and a tangential load,
        level or on a tilted plane: ``pieces``, convex polygons of CoMs,
        none when the region is empty, ``area``, ``cells``), ``"rays"``
        (beyond the exact pieces' work bound: ``seed``, ``rays`` each with
        ``direction``, ``inside``,
        ``outside`` and ``counterexample``, ``gap``, ``tests``) or
        ``"none_found"`` (``tried``); ``None`` when the equilibrium region
        is not a polygon.

    Raises
    ------
    InvalidInput
        As :func:`equilibrium_region`, and ``contacts`` (not on one plane:
        guaranteed stability is not defined), ``rays``.
    """
    return json.loads(scenario.guaranteed_region_json(friction, at, rays))


def robust_region(
    scenario: _native.Scenario,
    margin: float,
    friction: Optional[str] = None,
    at: Optional[float] = None,
) -> dict:
    """The robust region: the CoM positions whose robustness margin (per
    unit |F_R|, as ``check`` reports it) is at least ``margin``, as
    ``steadfast region --margin EPS --format json`` prints it under
    ``robust``: a convex polygon, exact (docs/regions.md).

    Returns
    -------
    dict
        ``kind`` ``"polygon"`` (``margin``, ``vertices``: CoMs, m,
        counter-clockwise, ``lps``), ``"empty"`` (``margin``, ``corner``)
        or ``"unknown"`` (``reason``).

    Raises
    ------
    InvalidInput
        As :func:`equilibrium_region`, and ``margin`` (negative).
    """
    return json.loads(scenario.robust_region_json(margin, friction, at))


@dataclass
class Motion:
    """Stability of a motion (thesis Fig. 6.1), per grid instant and per interval.

    Arrays per step: t (k,), theta (k, joints) (columns named by joints for
    a URDF robot, None for the I-Cubes), F_R (k, 3), M_O (k, 3),
    percentage (k,) (NaN where not computed), and lists potential, klass
    ("unstable" | "partial" | "guaranteed" | "unknown"), guaranteed.
    intervals: [{"from", "to", "class", "first_step", "last_step"}];
    stance: for a URDF robot standing on named links (``contacts = {links
    = [...]}``) the CLI's ``stance`` (``links``, ``tolerance``,
    ``relative_tolerance``, ``slips``), else None; executable: never
    unstable nor unknown, and no stance contact moved. `data` holds everything,
    including h, instants, friction, mu, contacts, tolerance, assessor.
    """

    data: dict = _field(repr=False)

    def _key(key: str) -> property:  # type: ignore[misc]  # class-body helper
        return property(lambda self: self.data[key], doc=f'data["{key}"]')

    scenario = _key("scenario")
    friction = _key("friction")
    mu = _key("mu")
    contacts = _key("contacts")
    h = _key("h")
    instants = _key("instants")
    tolerance = _key("tolerance")
    assessor = _key("assessor")
    t = _key("t")
    theta = _key("theta")
    joints = _key("joints")
    F_R = _key("F_R")
    M_O = _key("M_O")
    potential = _key("potential")
    klass = _key("class")
    percentage = _key("percentage")
    guaranteed = _key("guaranteed")
    intervals = _key("intervals")
    stance = _key("stance")
    executable = _key("executable")
    del _key

    def to_dict(self) -> dict:
        """Everything as plain JSON values: arrays as lists, NaN (no PS
        computed) as None; ``json.dumps(motion.to_dict())`` works."""
        return _plain(self.data)

    def __repr__(self) -> str:
        return (
            f"Motion(instants={self.data['instants']}, intervals={len(self.data['intervals'])}, "
            f"executable={self.data['executable']})"
        )


def analyze(
    scenario: Union[str, _native.Scenario],
    *,
    step: Optional[float] = None,
    friction: Optional[str] = None,
    tolerance: float = 1e-6,
    potential_only: bool = False,
    method: str = "auto",
    hs: Optional[float] = None,
    samples: int = 100_000,
    seed: int = 0,
    sampler: str = "auto",
    cone_width: float = 1e-6,
) -> Motion:
    """Stability of a motion scenario (thesis Fig. 6.1, ``steadfast analyze``).

    Parameters
    ----------
    scenario : str or Scenario
        A motion scenario's path, or one loaded (`load_scenario`,
        `urdf_scenario`).
    step : float, optional
        The grid step h, s (overrides the scenario's).
    friction : str, optional
        Overrides the friction model.
    tolerance : float, default 1e-6
        Interval boundaries are refined to this, s.
    potential_only : bool, default False
        Potential stability only (no PS).
    method, hs, samples, seed, sampler, cone_width : optional
        PS settings, as for `check`.

    Returns
    -------
    Motion
        The ground reaction, potential, percentage and guaranteed stability
        at every instant of the grid, and the intervals of each class.
    """
    if not isinstance(scenario, _native.Scenario):
        scenario = load_scenario(scenario)
    return Motion(
        scenario.analyze(
            step=step,
            friction=friction,
            tolerance=float(tolerance),
            potential_only=potential_only,
            method=method,
            hs=hs,
            samples=int(samples),
            seed=int(seed),
            sampler=sampler,
            cone_width=float(cone_width),
        )
    )
