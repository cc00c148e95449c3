"""Type stubs of the native module steadfast._native (PyO3). Use the
documented wrappers in `steadfast`; these take float64 arrays only."""

from typing import Any, Callable, Optional, Sequence, final

import numpy as np
import numpy.typing as npt
from typing_extensions import disjoint_base

__all__ = [
    "InvalidInput",
    "MAX_CONTACTS",
    "MAX_LOADS",
    "STANDARD_GRAVITY",
    "Problem",
    "Scenario",
    "Checker",
    "__version__",
    "_problem_from_state",
    "_scenario_from_state",
    "standard_instance",
    "standard_load",
    "ground_reaction",
    "potential",
    "check_many",
    "query_many",
    "check_json",
    "margin_many",
    "mu_min_many",
    "percentage_many",
    "load_scenario",
    "urdf_scenario_json",
]

__version__: str
MAX_CONTACTS: int
MAX_LOADS: int
STANDARD_GRAVITY: float

class InvalidInput(ValueError):
    field: str
    reason: str
    line: Optional[int]
    column: Optional[int]

@disjoint_base
class Problem:
    def __new__(
        cls,
        points: npt.NDArray[np.float64],
        normals: Optional[npt.NDArray[np.float64]] = None,
        mu: Optional[npt.NDArray[np.float64]] = None,
        mu_common: float = 0.0,
        friction: str = "pyramid:4",
        reference_point: Optional[Sequence[float]] = None,
        tangents: Optional[npt.NDArray[np.float64]] = None,
    ) -> Problem: ...
    def __len__(self) -> int: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __reduce__(self) -> tuple[Callable[[str], Problem], tuple[str]]: ...
    @property
    def points(self) -> npt.NDArray[np.float64]: ...
    @property
    def normals(self) -> npt.NDArray[np.float64]: ...
    @property
    def tangents(self) -> npt.NDArray[np.float64]: ...
    @property
    def mu(self) -> npt.NDArray[np.float64]: ...
    @property
    def friction(self) -> str: ...
    @property
    def reference_point(self) -> list[float]: ...
    def with_friction(self, friction: str) -> Problem: ...

@final
class Scenario:
    @property
    def name(self) -> Optional[str]: ...
    @property
    def is_motion(self) -> bool: ...
    @property
    def is_urdf(self) -> bool: ...
    @property
    def urdf(self) -> Optional[str]: ...
    @property
    def path(self) -> str: ...
    def __reduce__(
        self,
    ) -> tuple[Callable[[str, str, Optional[str]], Scenario], tuple[str, str, Optional[str]]]: ...
    def problem(self, friction: Optional[str] = None) -> Problem: ...
    def reaction(self) -> list[float]: ...
    def region_json(self, friction: Optional[str] = None, at: Optional[float] = None) -> str: ...
    def guaranteed_region_json(
        self, friction: Optional[str] = None, at: Optional[float] = None, rays: int = 32
    ) -> str: ...
    def robust_region_json(
        self, margin: float, friction: Optional[str] = None, at: Optional[float] = None
    ) -> str: ...
    def check_json(
        self,
        friction: Optional[str] = None,
        bounds: bool = False,
        method: str = "auto",
        hs: Optional[float] = None,
        samples: int = 100000,
        seed: int = 0,
        sampler: str = "auto",
        cone_width: float = 1e-6,
        independent: Optional[list[int]] = None,
    ) -> str: ...
    def analyze(
        self,
        step: Optional[float] = None,
        friction: Optional[str] = None,
        tolerance: float = ...,
        potential_only: bool = False,
        method: str = "auto",
        hs: Optional[float] = None,
        samples: int = 100000,
        seed: int = 0,
        sampler: str = "auto",
        cone_width: float = 1e-6,
    ) -> dict[str, Any]: ...

@disjoint_base
class Checker:
    def __new__(cls, problem: Problem) -> Checker: ...
    def __call__(self, wrench: Any) -> bool: ...
    def verdict(self, wrench: Any) -> Any: ...
    def _many(
        self, loads: npt.NDArray[np.float64], on_invalid: str = "raise"
    ) -> tuple[npt.NDArray[np.bool_], Optional[npt.NDArray[np.bool_]]]: ...
    def __reduce__(self) -> tuple[type[Checker], tuple[Problem]]: ...
    @property
    def problem(self) -> Problem: ...
    @property
    def path(self) -> str: ...

def _problem_from_state(state: str) -> Problem: ...
def _scenario_from_state(state: str, path: str, urdf: Optional[str] = None) -> Scenario: ...
def standard_instance(contacts: int, friction: str = "pyramid:4") -> Problem: ...
def standard_load() -> list[float]: ...
def ground_reaction(
    problem: Problem,
    mass: float,
    center_of_mass: Sequence[float],
    forces: Optional[npt.NDArray[np.float64]] = None,
    force_points: Optional[npt.NDArray[np.float64]] = None,
    moments: Optional[npt.NDArray[np.float64]] = None,
    gravity: Optional[Sequence[float]] = None,
) -> list[float]: ...
def potential(problem: Problem, reaction: Sequence[float]) -> dict[str, Any]: ...
def check_many(
    problem: Problem, loads: npt.NDArray[np.float64], detail: bool = False, on_invalid: str = "raise"
) -> tuple[npt.NDArray[np.bool_], Optional[npt.NDArray[np.bool_]], Optional[list[dict[str, Any]]]]: ...
def query_many(
    problem: Problem, loads: npt.NDArray[np.float64], on_invalid: str = "raise"
) -> tuple[npt.NDArray[np.bool_], Optional[npt.NDArray[np.bool_]]]: ...
def check_json(
    problem: Problem,
    reaction: Sequence[float],
    bounds: bool = False,
    method: str = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: str = "auto",
    cone_width: float = 1e-6,
    independent: Optional[list[int]] = None,
) -> str: ...
def margin_many(
    problem: Problem, loads: npt.NDArray[np.float64], on_invalid: str = "raise"
) -> tuple[npt.NDArray[np.float64], Optional[npt.NDArray[np.bool_]]]: ...
def mu_min_many(
    problem: Problem, loads: npt.NDArray[np.float64], on_invalid: str = "raise"
) -> tuple[npt.NDArray[np.float64], Optional[npt.NDArray[np.bool_]]]: ...
def percentage_many(
    problem: Problem,
    loads: npt.NDArray[np.float64],
    method: str = "auto",
    hs: Optional[float] = None,
    samples: int = 100000,
    seed: int = 0,
    sampler: str = "auto",
    cone_width: float = 1e-6,
    independent: Optional[list[int]] = None,
    on_invalid: str = "raise",
) -> tuple[npt.NDArray[np.float64], Optional[npt.NDArray[np.bool_]]]: ...
def load_scenario(path: str) -> Scenario: ...
def urdf_scenario_json(document: str, urdf: str, path: str) -> Scenario: ...
