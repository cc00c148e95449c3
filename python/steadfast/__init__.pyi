"""Type stubs of the steadfast package (see help(steadfast))."""

from typing import Any, Literal, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

from ._native import InvalidInput as InvalidInput
from ._native import Scenario as Scenario
from ._native import Problem as _NativeProblem

MAX_CONTACTS: int
MAX_LOADS: int

ArrayLike = npt.ArrayLike
Friction = str  # "pyramid:N" | "outer:N" | "cone"
PercentageMethod = Literal["auto", "exact", "grid", "monte-carlo"]
Sampler = Literal["auto", "rejection", "hit-and-run"]

class Problem(_NativeProblem):
    def __init__(
        self,
        points: ArrayLike,
        normals: Optional[ArrayLike] = None,
        mu: Union[float, ArrayLike] = 0.3,
        friction: Friction = "pyramid:4",
        reference_point: Optional[ArrayLike] = None,
        tangents: Optional[ArrayLike] = None,
    ) -> None: ...

def make_problem(
    points: ArrayLike,
    normals: Optional[ArrayLike] = None,
    mu: Union[float, ArrayLike] = 0.3,
    friction: Friction = "pyramid:4",
    reference_point: Optional[ArrayLike] = None,
    tangents: Optional[ArrayLike] = None,
) -> Problem: ...
def standard_instance(contacts: int, friction: Friction = "pyramid:4") -> Problem: ...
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

class Verdict:
    verdict: Literal["stable", "unstable", "unknown"]
    forces: Optional[npt.NDArray[np.float64]]
    certificate: Optional[dict[str, Any]]
    reason: Optional[str]
    @property
    def stable(self) -> bool: ...

class Report:
    data: dict[str, Any]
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

class Motion:
    data: dict[str, Any]
    t: npt.NDArray[np.float64]
    theta: npt.NDArray[np.float64]
    F_R: npt.NDArray[np.float64]
    M_O: npt.NDArray[np.float64]
    percentage: npt.NDArray[np.float64]
    potential: list[str]
    klass: list[str]
    guaranteed: list[Optional[bool]]
    intervals: list[dict[str, Any]]
    executable: bool
    contacts: npt.NDArray[np.float64]
    instants: int
    h: float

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
    friction: Optional[Friction] = None,
    bounds: bool = False,
    method: PercentageMethod = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: Sampler = "auto",
    cone_width: float = 1e-6,
    independent: Optional[Sequence[int]] = None,
) -> Report: ...
def potential(problem: Problem, reaction: ArrayLike) -> Verdict: ...
@overload
def check_many(problem: Problem, loads: ArrayLike, *, detail: Literal[False] = False) -> npt.NDArray[np.bool_]: ...
@overload
def check_many(
    problem: Problem, loads: ArrayLike, *, detail: Literal[True]
) -> tuple[npt.NDArray[np.bool_], list[Verdict]]: ...
def query_many(problem: Problem, loads: ArrayLike) -> npt.NDArray[np.bool_]: ...
def load_scenario(path: str) -> Scenario: ...
def analyze(
    scenario: Union[str, Scenario],
    *,
    step: Optional[float] = None,
    friction: Optional[Friction] = None,
    tolerance: float = 1e-6,
    potential_only: bool = False,
    method: PercentageMethod = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: Sampler = "auto",
    cone_width: float = 1e-6,
) -> Motion: ...
