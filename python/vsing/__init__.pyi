# Type stubs of the vsing package (kept in sync with __init__.py by tests/python/test_stubs.py).
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str
__all__: List[str]

class InputError(ValueError):
    message: str
    field: Optional[str]
    line: Optional[int]
    file: Optional[str]
    def __init__(self, text: str, message: Optional[str] = ..., field: Optional[str] = ..., line: Optional[int] = ...,
                 file: Optional[str] = ...) -> None: ...

class Evaluation:
    x: NDArray[np.float64]
    Z: NDArray[np.float64]
    sigma: NDArray[np.float64]
    rank: NDArray[np.float64]  # whole numbers where valid, NaN where invalid
    cond: NDArray[np.float64]
    det_L: NDArray[np.float64]
    trace_F: NDArray[np.float64]
    det_F: NDArray[np.float64]
    logdet_F: NDArray[np.float64]
    lambda_min_F: NDArray[np.float64]
    lambda_max_F: NDArray[np.float64]
    cyl_distance: NDArray[np.float64]
    valid: NDArray[np.bool_]
    reason_code: NDArray[np.uint8]
    ARRAYS: Tuple[str, ...]
    @property
    def reason(self) -> NDArray[np.str_]: ...
    @property
    def sigma_min(self) -> NDArray[np.float64]: ...
    def to_dict(self) -> Dict[str, NDArray[Any]]: ...
    def __len__(self) -> int: ...

class MetricGradient:
    value: Union[float, NDArray[np.float64]]
    image: NDArray[np.float64]
    depth: NDArray[np.float64]
    depth_held: NDArray[np.float64]
    full: NDArray[np.float64]
    @property
    def L_F(self) -> NDArray[np.float64]: ...

class Cylinder:
    centre: NDArray[np.float64]
    axis: NDArray[np.float64]
    radius: float
    def __init__(self, centre: ArrayLike, axis: ArrayLike, radius: float) -> None: ...
    def distance(self, centres: ArrayLike) -> Union[float, NDArray[np.float64]]: ...

class Map:
    name: str
    centres: NDArray[np.float64]
    shape: Tuple[int, ...]
    fields: Dict[str, NDArray[np.float64]]
    summary: Dict[str, Any]
    spec: Dict[str, Any]
    def grid(self, field: str) -> NDArray[np.float64]: ...

class Trajectory:
    ARRAYS: Tuple[str, ...]
    t: NDArray[np.float64]
    pose: NDArray[np.float64]
    v: NDArray[np.float64]
    v_classical: NDArray[np.float64]
    x: NDArray[np.float64]
    e: NDArray[np.float64]
    e_norm: NDArray[np.float64]
    e_max: NDArray[np.float64]
    sigma_min: NDArray[np.float64]
    det_L: NDArray[np.float64]
    trace_F: NDArray[np.float64]
    det_F: NDArray[np.float64]
    lambda_min_F: NDArray[np.float64]
    cyl_distance: NDArray[np.float64]
    av_metric: NDArray[np.float64]
    av_weight: NDArray[np.float64]
    solve_status: NDArray[np.int32]
    singular_distance: NDArray[np.float64]
    summary: Dict[str, Any]
    events: List[Dict[str, Any]]
    controller: Dict[str, Any]
    experiment: Optional[str]
    def __len__(self) -> int: ...

class Validation:
    records: Dict[str, NDArray[Any]]
    aggregate: Dict[str, Any]
    pose_check: Optional[Dict[str, NDArray[Any]]]
    pose_check_summary: Optional[Dict[str, Any]]
    grid: Optional[Dict[str, NDArray[Any]]]
    frontier: Optional[Dict[str, Any]]
    search: Optional[List[Dict[str, Any]]]
    search_trace: Optional[Dict[str, NDArray[Any]]]
    runs: int
    total_steps: int

class Temporal:
    columns: Dict[str, NDArray[Any]]
    crossings: List[int]
    summary: Dict[str, Any]
    options: Dict[str, Any]
    t: NDArray[np.float64]
    single_trace: NDArray[np.float64]
    batch_trace: NDArray[np.float64]
    filter_trace: NDArray[np.float64]
    window_trace: NDArray[np.float64]
    def to_dict(self) -> Dict[str, NDArray[Any]]: ...
    def __getattr__(self, name: str) -> NDArray[Any]: ...

class Reconstruction:
    report: Dict[str, Any]
    def __getattr__(self, name: str) -> Any: ...

class SingularSet:
    report: Dict[str, Any]
    kind: str
    certified: bool
    certificate: str
    degeneracy: str
    warnings: List[str]
    cylinder: Optional[Dict[str, Any]]
    sphere_centre: Optional[NDArray[np.float64]]
    positions: NDArray[np.float64]
    sigma_min: NDArray[np.float64]
    sigma_ratio: NDArray[np.float64]
    admissible: NDArray[np.bool_]
    mirror: NDArray[np.float64]
    pair: NDArray[np.int_]
    residual: NDArray[np.float64]
    error_bound: NDArray[np.float64]
    centre_certified: NDArray[np.bool_]
    cone_half_angle_deg: NDArray[np.float64]
    visibility: Optional[Dict[str, Any]]
    near: Optional[Dict[str, Any]]
    near_positions: NDArray[np.float64]
    near_ratio: NDArray[np.float64]
    def __len__(self) -> int: ...

class Scenario:
    name: str
    description: str
    file: Optional[str]
    points: NDArray[np.float64]
    eval_poses: NDArray[np.float64]
    eval_pose_names: List[str]
    sections: List[str]
    @classmethod
    def load(cls, path: Union[str, os.PathLike]) -> Scenario: ...
    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> Scenario: ...
    @classmethod
    def from_points(cls, points: ArrayLike, sigma: float = ...) -> Scenario: ...
    @property
    def maps(self) -> List[str]: ...
    @property
    def experiments(self) -> List[str]: ...
    def evaluate(self, poses: Optional[ArrayLike] = ..., threads: int = ..., out: Optional[Evaluation] = ...) -> Evaluation: ...
    def sweep(self, name: Optional[str] = ..., section: Optional[Dict[str, Any]] = ..., threads: int = ...) -> Map: ...
    def servo(self, experiment: str = ...) -> Trajectory: ...
    def validate(self, threads: int = ..., pose_check: bool = ...) -> Validation: ...
    def temporal(self, trajectory: Any = ..., **overrides: Any) -> Temporal: ...
    def resolved_yaml(self) -> str: ...

def evaluate(points: ArrayLike, poses: ArrayLike, sigma: float = 1.0, rank_rtol: float = 1e-10, threads: int = 0,
             out: Optional[Evaluation] = None) -> Evaluation: ...
def interaction_matrix(points: ArrayLike, pose: ArrayLike) -> NDArray[np.float64]: ...
def fisher(points: ArrayLike, pose: ArrayLike, sigma: float = 1.0) -> NDArray[np.float64]: ...
def metric_gradient(points: ArrayLike, pose: ArrayLike, metric: str = "lambda_min", sigma: float = 1.0,
                    **options: Any) -> MetricGradient:
    """The keywords `options` are the metric's options (softmin_tau); `help(vsing.metric_gradient)` lists them."""
def singularity_cylinder(points: ArrayLike) -> Cylinder: ...
def p3p(points: ArrayLike, image: Optional[ArrayLike] = None, pose: Optional[ArrayLike] = None,
        certified: bool = True) -> Dict[str, Any]: ...
def look_at(centres: ArrayLike, target: ArrayLike, roll: float = 0.0) -> NDArray[np.float64]: ...
def data_dir() -> str: ...
def scenarios() -> Dict[str, str]: ...
def sweep(points: Union[ArrayLike, Scenario], slice: str = "z=0.5", extent: Sequence[float] = (-0.3, 0.3, -0.3, 0.3),
          resolution: Union[int, Sequence[int]] = 301, fields: Optional[Sequence[str]] = None, look_at: Any = "centroid",
          sigma: float = 1.0, roll_deg: float = 0.0, name: str = "slice", threads: int = 0, azimuth_deg: float = 0.0,
          r: Optional[Sequence[float]] = None, theta_deg: Optional[Sequence[float]] = None,
          z: Optional[Sequence[float]] = None, cone: Optional[Sequence[float]] = None, seed: int = 1,
          fixed: Optional[Sequence[float]] = None, singular_threshold: Optional[float] = None,
          fov: bool = False) -> Map: ...
def reconstruct_cylinder(points: Optional[ArrayLike] = None, samples: Optional[Map] = None, seed: int = 1,
                         field: str = "") -> Reconstruction: ...
def singular_set(points: ArrayLike, near_tau: float = 1e-05) -> SingularSet: ...
def servo(scenario: Union[Scenario, str, os.PathLike], experiment: str = "eq19") -> Trajectory: ...
def simulate(points: ArrayLike, start: ArrayLike, desired: ArrayLike, controller: Optional[Dict[str, Any]] = None,
             sigma: float = 1.0, **sim: Any) -> Trajectory:
    """The keywords `sim` are the scenario's simulation keys; `help(vsing.simulate)` lists them with their defaults."""
def validate(scenario: Union[Scenario, str, os.PathLike], threads: int = 0, pose_check: bool = True) -> Validation: ...
def temporal(trajectory: Union[Trajectory, Tuple[ArrayLike, ArrayLike], str], points: Union[ArrayLike, Scenario],
             prior: Optional[str] = None, process_noise: Optional[float] = None,
             process_noise_rot: Optional[float] = None, sigma: Optional[float] = None, window: Optional[int] = None,
             monte_carlo: Optional[int] = None, seed: Optional[int] = None, exclusion: Optional[float] = None,
             options: Optional[Dict[str, Any]] = None) -> Temporal: ...
def temporal_trajectories(points: Union[ArrayLike, Scenario],
                          options: Optional[Dict[str, Any]] = None) -> Dict[str, Tuple[NDArray[np.float64], NDArray[np.float64]]]: ...
