"""Type stubs of the steadfast package (see help(steadfast))."""

import inspect
from dataclasses import dataclass
from typing import Any, Literal, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt
from typing_extensions import TypeAlias

from ._native import InvalidInput as InvalidInput
from ._native import Scenario as Scenario
from ._native import Problem as _NativeProblem
from ._native import Checker as _NativeChecker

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

__version__: str
MAX_CONTACTS: int
MAX_LOADS: int
STANDARD_GRAVITY: float

ArrayLike: TypeAlias = Any  # anything numpy.asarray reads as real numbers
# Type-checking names only (not at runtime):
_Friction: TypeAlias = str  # "pyramid:N" | "outer:N" | "cone"
_PercentageMethod: TypeAlias = Literal["auto", "exact", "grid", "monte-carlo"]
_Sampler: TypeAlias = Literal["auto", "rejection", "hit-and-run"]
_OnInvalid: TypeAlias = Literal["raise", "unknown"]

class Problem(_NativeProblem):
    __signature__: inspect.Signature
    def __new__(
        cls,
        points: ArrayLike,
        normals: Optional[ArrayLike] = None,
        mu: Union[float, ArrayLike] = 0.3,
        friction: _Friction = "pyramid:4",
        reference_point: Optional[ArrayLike] = None,
        tangents: Optional[ArrayLike] = None,
    ) -> Problem: ...

class Checker(_NativeChecker):
    def verdict(self, wrench: ArrayLike) -> Verdict: ...
    def many(self, loads: ArrayLike, *, on_invalid: _OnInvalid = "raise") -> npt.NDArray[np.bool_]: ...

def make_problem(
    points: ArrayLike,
    normals: Optional[ArrayLike] = None,
    mu: Union[float, ArrayLike] = 0.3,
    friction: _Friction = "pyramid:4",
    reference_point: Optional[ArrayLike] = None,
    tangents: Optional[ArrayLike] = None,
) -> Problem: ...
def standard_instance(contacts: int, friction: _Friction = "pyramid:4") -> Problem: ...
def standard_load() -> npt.NDArray[np.float64]: ...
def ground_reaction(
    problem: Problem,
    mass: float,
    center_of_mass: ArrayLike,
    forces: Optional[ArrayLike] = None,
    force_points: Optional[ArrayLike] = None,
    moments: Optional[ArrayLike] = None,
    gravity: Optional[ArrayLike] = None,
) -> npt.NDArray[np.float64]: ...

def loads_from_com(
    mass: float,
    com: ArrayLike,
    com_acc: ArrayLike = 0.0,
    dL: ArrayLike = 0.0,
    gravity: Optional[ArrayLike] = None,
    *,
    reference_point: Union[_NativeProblem, ArrayLike],
) -> npt.NDArray[np.float64]: ...

@dataclass
class Verdict:
    verdict: Literal["stable", "unstable", "unknown"]
    forces: Optional[npt.NDArray[np.float64]] = None
    certificate: Optional[dict[str, Any]] = None
    reason: Optional[str] = None
    @property
    def stable(self) -> bool: ...
    def to_dict(self) -> dict[str, Any]: ...

@dataclass
class Report:
    data: dict[str, Any]
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def verdict(self) -> Literal["stable", "unstable", "unknown"]: ...
    @property
    def stable(self) -> bool: ...
    @property
    def forces(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def certificate(self) -> Optional[dict[str, Any]]: ...
    @property
    def margin(self) -> Optional[float]: ...
    @property
    def mu_min(self) -> Optional[float]: ...
    @property
    def percentage(self) -> Optional[float]: ...
    @property
    def guaranteed(self) -> Optional[bool]: ...
    @property
    def reaction(self) -> npt.NDArray[np.float64]: ...
    @property
    def reference_point(self) -> npt.NDArray[np.float64]: ...
    def __getitem__(self, key: str) -> Any: ...

@dataclass
class Motion:
    data: dict[str, Any]
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def t(self) -> npt.NDArray[np.float64]: ...
    @property
    def theta(self) -> npt.NDArray[np.float64]: ...
    @property
    def joints(self) -> Optional[list[str]]: ...
    @property
    def F_R(self) -> npt.NDArray[np.float64]: ...
    @property
    def M_O(self) -> npt.NDArray[np.float64]: ...
    @property
    def percentage(self) -> npt.NDArray[np.float64]: ...
    @property
    def potential(self) -> list[str]: ...
    @property
    def klass(self) -> list[str]: ...
    @property
    def guaranteed(self) -> list[Optional[bool]]: ...
    @property
    def intervals(self) -> list[dict[str, Any]]: ...
    @property
    def executable(self) -> bool: ...
    @property
    def stance(self) -> Optional[dict[str, Any]]: ...
    @property
    def contacts(self) -> npt.NDArray[np.float64]: ...
    @property
    def instants(self) -> int: ...
    @property
    def h(self) -> float: ...
    @property
    def scenario(self) -> Optional[str]: ...
    @property
    def friction(self) -> str: ...
    @property
    def mu(self) -> float: ...
    @property
    def tolerance(self) -> float: ...
    @property
    def assessor(self) -> str: ...

def check(
    problem: Union[Problem, Scenario],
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
    friction: Optional[_Friction] = None,
    bounds: bool = False,
    method: _PercentageMethod = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: _Sampler = "auto",
    cone_width: float = 1e-6,
    independent: Optional[Sequence[int]] = None,
) -> Report: ...
def potential(problem: Problem, reaction: ArrayLike) -> Verdict: ...
@overload
def check_many(
    problem: Problem, loads: ArrayLike, *, detail: Literal[False] = False, on_invalid: _OnInvalid = "raise"
) -> npt.NDArray[np.bool_]: ...
@overload
def check_many(
    problem: Problem, loads: ArrayLike, *, detail: Literal[True], on_invalid: _OnInvalid = "raise"
) -> tuple[npt.NDArray[np.bool_], list[Verdict]]: ...
def query_many(problem: Problem, loads: ArrayLike, *, on_invalid: _OnInvalid = "raise") -> npt.NDArray[np.bool_]: ...
def margin_many(problem: Problem, loads: ArrayLike, *, on_invalid: _OnInvalid = "raise") -> npt.NDArray[np.float64]: ...
def mu_min_many(problem: Problem, loads: ArrayLike, *, on_invalid: _OnInvalid = "raise") -> npt.NDArray[np.float64]: ...
def percentage_many(
    problem: Problem,
    loads: ArrayLike,
    *,
    method: _PercentageMethod = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: _Sampler = "auto",
    cone_width: float = 1e-6,
    independent: Optional[Sequence[int]] = None,
    on_invalid: _OnInvalid = "raise",
) -> npt.NDArray[np.float64]: ...
def load_scenario(path: str) -> Scenario: ...
def urdf_scenario(
    urdf: str,
    *,
    motion: Any,
    mu: float,
    h: Optional[float] = None,
    n_d: Optional[int] = None,
    t_f: Optional[float] = None,
    posture: Optional[dict[str, float]] = None,
    contacts: Any = "geometry",
    friction: Optional[_Friction] = None,
    base_xyz: Optional[ArrayLike] = None,
    base_rpy: Optional[ArrayLike] = None,
    gravity: Optional[float] = None,
    contact_tolerance: Optional[float] = None,
    name: Optional[str] = None,
    joints: Optional[Sequence[str]] = None,
    **more: Any,
) -> Scenario: ...
def equilibrium_region(
    scenario: Scenario, friction: Optional[str] = None, at: Optional[float] = None
) -> dict[str, Any]: ...
def guaranteed_region(
    scenario: Scenario,
    friction: Optional[str] = None,
    at: Optional[float] = None,
    rays: int = 32,
) -> Optional[dict[str, Any]]: ...
def robust_region(
    scenario: Scenario,
    margin: float,
    friction: Optional[str] = None,
    at: Optional[float] = None,
) -> dict[str, Any]: ...
def analyze(
    scenario: Union[str, Scenario],
    *,
    step: Optional[float] = None,
    friction: Optional[_Friction] = None,
    tolerance: float = 1e-6,
    potential_only: bool = False,
    method: _PercentageMethod = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: _Sampler = "auto",
    cone_width: float = 1e-6,
) -> Motion: ...
