"""vsing: singularity maps, FIM metrics, cylinder reconstruction and active-vision servoing for three-point
visual servoing, numpy in and numpy out.

Conventions (those of the command line): the world frame is the object points' frame, lengths in metres;
camera x right, y down, z forward; image points in normalized units x = X/Z, y = Y/Z; velocities
v = (vx, vy, vz, wx, wy, wz) in the camera frame. Points are (n, 3) arrays. Poses are (N, 7) arrays
[cx, cy, cz, qw, qx, qy, qz] (camera centre and unit quaternion of w_R_c, the pose CSV columns) or (N, 4, 4)
homogeneous matrices w_T_c (spatialmath's ``SE3.A``); a single pose is (7,) or (4, 4).

Bad arguments raise ValueError naming the argument and the row; scenario and section errors raise
vsing.InputError (a ValueError) with ``.field`` and ``.line``.
"""
from __future__ import annotations

import os as _os
import typing as _typing

from . import _vsing
from ._errors import InputError
from ._results import (Cylinder, Evaluation, Map, MetricGradient, Reconstruction, SingularSet, Temporal, Trajectory,
                       Validation)

__all__ = [
    "InputError", "Evaluation", "MetricGradient", "Cylinder", "Map", "Trajectory", "Validation", "Temporal",
    "Reconstruction", "Scenario", "evaluate", "interaction_matrix", "fisher", "metric_gradient",
    "singularity_cylinder", "look_at", "sweep", "reconstruct_cylinder", "servo", "simulate", "validate", "temporal",
    "temporal_trajectories", "data_dir", "scenarios", "SingularSet", "singular_set", "p3p",
]
__version__ = "0.1.0"

if _typing.TYPE_CHECKING:  # the annotations' names, for type checkers only: not in dir(vsing)
    import os
    from typing import Any, Dict, Optional, Sequence, Tuple, Union

    import numpy as np


def evaluate(points, poses, sigma: float = 1.0, rank_rtol: float = 1e-10, threads: int = 0,
             out: Optional[Evaluation] = None) -> Evaluation:
    """Metrics of L and F at every pose: the numbers of ``vsing eval``, bit for bit.

    points: (n, 3) object points (world frame, metres). poses: (N, 7) or (N, 4, 4) (see the module doc).
    sigma: image noise σx = σy in normalized units (S = I / σ²). rank_rtol: σ_i counts in the rank when
    σ_i > rank_rtol·σ_1. threads: worker threads (0: all cores); the result does not depend on it.
    out: an Evaluation of an earlier call with as many poses and points, overwritten in place and returned
    (no new arrays: the fastest way to evaluate batch after batch). Runs without the GIL, through the
    batched 6×6 kernels. Invalid poses (a point behind the camera) get ``valid = False`` and NaN metrics,
    ``rank`` included.

    >>> ev = vsing.evaluate(points, poses); ev.sigma[:, 5]   # σ_min of L at each pose
    >>> vsing.evaluate(points, next_poses, out=ev)          # same N: reuses ev's arrays
    """
    if out is not None and not isinstance(out, Evaluation):
        raise ValueError(f"out: expected a vsing.Evaluation, got {type(out).__name__}")
    if out is not None:
        out._reason = None  # its reason codes are about to change, even if the call raises midway
    d = _vsing.evaluate(points, poses, sigma, rank_rtol, threads, None if out is None else out._arrays())
    if out is None:
        return Evaluation(d)
    out._fill(d)
    return out


def interaction_matrix(points, pose) -> np.ndarray:
    """Stacked interaction matrix L (eq. 3-4 of the paper): (2n, 6) for one pose, (N, 2n, 6) for N poses.
    Rows x1, y1, x2, y2, ...; columns vx, vy, vz, wx, wy, wz. ValueError when a point is behind the camera."""
    return _vsing.interaction_matrix(points, pose)


def fisher(points, pose, sigma: float = 1.0) -> np.ndarray:
    """Fisher information F = Lᵀ S L with S = I/σ² (eq. 8, 12): (6, 6) for one pose, (N, 6, 6) for N poses."""
    return _vsing.fisher(points, pose, sigma)


def metric_gradient(points, pose, metric: str = "lambda_min", sigma: float = 1.0, **options: Any) -> MetricGradient:
    """The FIM metric m(F) ("trace", "det", "logdet", "lambda_min", "softmin") and its derivatives: ``value``,
    ``image`` (the paper's L_F, 2n), ``depth`` (n), ``depth_held`` (L_F L, the eq. 15 row, 6) and ``full``
    (the full derivative ∂m/∂v, 6). For N poses every array gains a leading N. The other keywords are the
    metric's options, listed below from their declaration."""
    return MetricGradient(_vsing.metric_gradient(points, pose, metric, sigma, **options))


def singularity_cylinder(points) -> Cylinder:
    """The analytic singularity cylinder of three points: through them, axis normal to their plane through the
    circumcentre, radius the circumradius. ``.distance(centres)`` gives signed distances (M,)."""
    d = _vsing.singularity_cylinder(points)
    return Cylinder(d["centre"], d["axis"], d["radius"])


def p3p(points, image=None, pose=None, certified: bool = True) -> Dict[str, Any]:
    """Every real P3P solution of three points (3, 3) and their image: ``image`` (3, 2) normalized
    coordinates x = X/Z, y = Y/Z, or the image of ``pose`` (7,) / (4, 4). Solutions of the distance equations
    with depth λ₁ > 0, ascending in v = λ₃/λ₁ (docs/python.md): ``poses`` (K, 7) [cx, cy, cz, qw, qx, qy, qz],
    ``depths`` (K, 3) camera-frame Z, ``positive`` (K,) all depths > 0, ``multiplicity`` (K,) (2 on the danger
    cylinder), ``v`` (K,), ``v_box`` (K, 2) the certified box of v, ``shared_ratio``, ``residual``; ``real``,
    ``positive_count``, ``degenerate`` (infinitely many: nothing listed), ``certified``, ``quartic`` (5,).
    ``certified=False``: the fast floating path. ValueError on collinear or coincident points, coincident image
    points, a non-finite image point."""
    return _vsing.p3p(points, image, pose, certified)


def look_at(centres, target, roll: float = 0.0) -> np.ndarray:
    """(M, 7) poses [cx, cy, cz, qw, qx, qy, qz] whose optical axis points from each centre (M, 3) to
    ``target`` (3,), camera x horizontal (world z up), rolled by ``roll`` radians."""
    return _vsing.look_at(centres, target, roll)


def data_dir() -> str:
    """The bundled data (``scenarios/``, ``points/``): $VSING_DATA_DIR, else the directory this copy of the
    package was built or installed with (the source tree's data/; ``<prefix>/share/vsing/data`` installed, as
    ``vsing run`` finds it). The bundled scenarios are its ``scenarios/*.yaml``: ``vsing.scenarios()`` lists them,
    ``vsing.Scenario.load("paper_servo")`` reads one by name."""
    from . import _layout

    return _os.environ.get("VSING_DATA_DIR") or _layout.data_dir()


def scenarios() -> Dict[str, str]:
    """The bundled scenarios (``vsing scenarios``): {name: description}, sorted by name, from
    ``data_dir()/scenarios``. A name is what ``Scenario.load`` (and ``vsing run NAME``) takes."""
    return dict(_vsing.bundled_scenarios(data_dir()))


def sweep(points, slice: str = "z=0.5", extent=(-0.3, 0.3, -0.3, 0.3), resolution: Union[int, Sequence[int]] = 301,
          fields: Optional[Sequence[str]] = None, look_at: Any = "centroid", sigma: float = 1.0, roll_deg: float = 0.0,
          name: str = "slice", threads: int = 0, azimuth_deg: float = 0.0, r: Optional[Sequence[float]] = None,
          theta_deg: Optional[Sequence[float]] = None, z: Optional[Sequence[float]] = None,
          cone: Optional[Sequence[float]] = None, seed: int = 1, fixed: Optional[Sequence[float]] = None,
          singular_threshold: Optional[float] = None, fov: bool = False) -> Map:
    """A quick singularity map, that of ``vsing sweep --points P --slice ... | --vertical | --box | --cylindrical``
    (same samples, same fields, same summary; the map files hold them as float32, here they are float64).

    points: (n, 3) object points, or a vsing.Scenario (its points, noise and camera, as ``vsing sweep
    SCENARIO --box ...``; then ``sigma`` is not used). slice (the grid):
      - "z=H": the horizontal plane at height H; "x=C", "y=C": vertical planes; extent (u_lo, u_hi, v_lo, v_hi)
        in metres (x, y for z=H; y, z for x=C; x, z for y=C);
      - "vertical": the vertical plane through the cylinder's axis at ``azimuth_deg`` from the first point;
        extent (radial lo, hi, height lo, hi);
      - "box": a 3-D box, extent (x_lo, x_hi, y_lo, y_hi, z_lo, z_hi);
      - "cylindrical": (r, θ, z) around the cylinder's axis: ``r`` (lo, hi) metres, ``z`` (lo, hi) height along
        the axis, ``theta_deg`` (lo, hi) (default 0, 360); extent is not used.
    resolution: samples per axis, N or (N_u, N_v[, N_w]); fields: names to record (None: all; sigma_6 and sigma_1
    are aliases of sigma_min and sigma_max; an unknown name is an InputError listing the fields); orientation: look_at ("centroid", "circumcentre" or [x, y, z]) rolled by ``roll_deg`` about the
    optical axis, or ``cone`` = (K, half_angle_deg) K seeded orientations around the look-at (``seed``; fields
    gain min/max/mean), or ``fixed`` = (qw, qx, qy, qz) one w_R_c everywhere. singular_threshold: a sample is
    singular when σ_min/σ_max is below it (default 1e-3); fov: valid also needs the points inside the camera's
    image. Returns a Map; ``m.grid("sigma_min")`` is an array of shape ``m.shape`` (plane (N_v, N_u); box and
    cylindrical (N_w, N_v, N_u), first axis fastest in ``centres``).
    """
    if isinstance(points, Scenario):
        sc = points._sc
    else:
        sc = _vsing.Scenario.from_points(points, sigma)
    # The library's quick map (vsing/map/quick_map.h) checks the request, as for `vsing sweep`'s flags: a bad
    # value is a vsing.InputError whose field is the keyword, with the message the command prints.
    # A map's sampling keys (singular_threshold, fov) go as keywords, read by their declaration (MapSampling).
    sampling = dict(fov=fov) if singular_threshold is None else dict(fov=fov, singular_threshold=singular_threshold)
    return Map(_vsing.quick_sweep(sc, slice=slice, extent=extent, resolution=resolution, fields=fields, look_at=look_at,
                                  roll_deg=roll_deg, name=name, azimuth_deg=azimuth_deg, r=r, theta_deg=theta_deg, z=z,
                                  cone=cone, seed=seed, fixed=fixed, threads=threads, **sampling))


def reconstruct_cylinder(points=None, samples: Optional[Map] = None, seed: int = 1, field: str = "") -> Reconstruction:
    """Reconstructs the singularity cylinder (CGAL and PCL RANSAC, NLopt polish) and compares it with the
    analytic one: what ``vsing cylinder`` writes to report.json, as attributes.

    Give ``points`` (three, (3, 3)): samples of det(L)(Z1Z2Z3)³ are made on an automatic box; or ``samples``, a
    Map (its centres and fields, e.g. from vsing.sweep with a σ_min field), with ``points`` optional.
    """
    if samples is None:
        if points is None:
            raise ValueError("reconstruct_cylinder: give points=(3, 3) array or samples=Map")
        return Reconstruction(_vsing.reconstruct_from_points(points, seed))
    if not isinstance(samples, Map):
        raise ValueError(f"samples: expected a vsing.Map, got {type(samples).__name__}")
    return Reconstruction(_vsing.reconstruct_from_samples(samples.centres, samples.fields, points, seed, field))


def singular_set(points, near_tau: float = 1e-5) -> SingularSet:
    """Every real singular camera centre of the stacked L of ``points`` ((n, 3), n >= 3), exact and certified:
    what ``vsing singular-set`` writes to singular_set.json. n = 3 gives the cylinder; four non-coplanar points
    2 to 6 centres in pairs C, 2O − C; coplanar points none. Repeated points and collinear triples raise
    ValueError naming them. For n >= 4 also the near-singular centres (``near``): local minima of
    σ_min/σ_max below ``near_tau`` (0: skip), what measured (rounded) points have where the exact set is empty.

    >>> s = vsing.singular_set([[0, 0, 0], [1, 0, 0], [0.6, 0.4, 0], [0.3, 0.9, 0.3]]); s.positions
    """
    return SingularSet(_vsing.singular_set(points, near_tau))


def servo(scenario: "Scenario", experiment: str = "eq19") -> Trajectory:
    """Runs one experiment of the scenario's ``servo:`` section (as ``vsing servo`` does, without files)."""
    return Trajectory(_vsing.servo(_scenario(scenario), experiment))


def simulate(points, start, desired, controller: Optional[Dict[str, Any]] = None, sigma: float = 1.0,
             **sim: Any) -> Trajectory:
    """One closed-loop servo run: the camera starts at ``start`` and servoes to the image of ``desired``
    (poses (7,) or (4, 4)). ``controller`` is the YAML mapping of a servo experiment's ``controller`` (e.g.
    ``{"visual": {"weight": 1, "gain": 1}, "active_vision": {"weight": 0.01, "gain": 0.1, "metric": "lambda_min"}}``),
    validated by the same parser (InputError with ``.field``); ``sigma`` is the image noise of S. The other
    keywords are the scenario's simulation keys (``dt``, ``duration``, ``convergence_threshold``, ``noise``, ...),
    with the scenario's defaults; the list below is made from their declaration."""
    if controller is None:
        controller = {"visual": {"weight": 1.0, "gain": 1.0}}
    return Trajectory(_vsing.simulate(points, start, desired, controller, sigma, **sim))


def _keys_doc(fields) -> str:
    """A docstring's list of keywords from their declaration (key, type, default, allowed, unit, doc)."""
    lines = []
    for f in fields:
        bits = [f["type"], "default " + f["default"]] + ([f["allowed"]] if f["allowed"] else []) + ([f["unit"]] if f["unit"] else [])
        lines.append(f"    {f['key']} ({', '.join(bits)}): {f['doc']}")
    return "\n".join(lines)


simulate.__doc__ += "\n\n    Simulation keywords:\n" + _keys_doc(_vsing.simulation_keys())
metric_gradient.__doc__ += "\n\n    Metric keywords:\n" + _keys_doc(_vsing.metric_keys())


def validate(scenario: "Scenario", threads: int = 0, pose_check: bool = True) -> Validation:
    """Runs the scenario's ``validate:`` campaign in memory (every controller from every start), with what
    ``vsing validate`` writes: the records of runs.csv as a dict of arrays, the aggregate (aggregate.json),
    the Monte Carlo pose-estimation check along the trajectories (pose_check.csv as a dict of arrays and
    pose_check.json; None when the section disables it or ``pose_check=False``, as ``--no-pose-check``)
    and, for campaign grids, grid.csv and frontier.json (None without grids). Deterministic for any thread
    count (0: all cores)."""
    return Validation(_vsing.validate(_scenario(scenario), threads, pose_check))


def temporal(trajectory, points, prior: Optional[str] = None, process_noise: Optional[float] = None,
             process_noise_rot: Optional[float] = None, sigma: Optional[float] = None, window: Optional[int] = None,
             monte_carlo: Optional[int] = None, seed: Optional[int] = None, exclusion: Optional[float] = None,
             options: Optional[Dict[str, Any]] = None) -> Temporal:
    """Single-image versus temporal (batch smoother, filter, finite window) pose uncertainty along a trajectory,
    as ``vsing temporal`` computes it: the columns of temporal.csv and temporal_summary.json.

    trajectory: a vsing.Trajectory (its ``t`` and ``pose``), a pair (t (N,) seconds, poses (N, 7) | (N, 4, 4)),
    or the name of a generated trajectory of the temporal section (its ``trajectories``; without any, the
    ``crossing`` line and the ``around`` circle of ``vsing run``), see ``temporal_trajectories``.
    points: three object points (3, 3), or a vsing.Scenario: its points and noise, and its ``temporal:``
    section as the defaults (as ``vsing temporal SCENARIO``). options: a dict with the layout of a
    ``temporal:`` section (prior, process_noise, process_noise_rot, sigma, window, monte_carlo, seed,
    trajectories), read by the same parser (InputError with ``.field`` such as ``"temporal.window"``); it
    replaces the scenario's section.
    The other arguments override the section, as the command's flags do (None: the section's value, else the
    default): prior "random_walk" (default) or "constant_velocity"; process_noise: density q of the
    translation (random walk m²/s, constant velocity m²/s³; default 1e-4); process_noise_rot: of the rotation
    (default: = process_noise); sigma: image noise (normalized units; default the section's, else the
    scenario's noise); window: steps of the causal tracker (default 10); monte_carlo: smoother runs for the
    empirical check (default 0); seed (default 1); exclusion: |signed distance| (metres) below which a step
    counts as near the cylinder (default 0.1 r). ``result.options`` holds the values used.
    """
    sc = points._sc if isinstance(points, Scenario) else points
    if isinstance(trajectory, str):
        t, poses = trajectory, None  # generated in the compiled module, from the section's spec
    elif isinstance(trajectory, Trajectory):
        t, poses = trajectory.t, trajectory.pose
    else:
        try:
            t, poses = trajectory
        except (TypeError, ValueError):
            raise ValueError("trajectory: expected a vsing.Trajectory, a pair (t, poses) or the name of a generated "
                             "trajectory") from None
    return Temporal(_vsing.temporal(t, poses, sc, options, prior, process_noise, process_noise_rot, sigma, window,
                                    monte_carlo, seed, exclusion))


def temporal_trajectories(points, options: Optional[Dict[str, Any]] = None) -> Dict[str, Tuple[np.ndarray, np.ndarray]]:
    """The generated trajectories of a temporal section by name, each (t (N,) seconds, poses (N, 7)): the
    section's ``trajectories`` (of ``options`` or of the Scenario ``points``), else the ``crossing`` line
    (crosses the cylinder twice) and the ``around`` circle that ``vsing run`` analyses."""
    sc = points._sc if isinstance(points, Scenario) else points
    return {k: (v["t"], v["pose"]) for k, v in _vsing.temporal_trajectories(sc, options).items()}


def _scenario(s: Any) -> Any:
    if isinstance(s, Scenario):
        return s._sc
    if isinstance(s, (str, _os.PathLike)):
        return Scenario.load(s)._sc
    raise ValueError(f"scenario: expected a vsing.Scenario or a path, got {type(s).__name__}")


class Scenario:
    """A validated scenario: points, noise, camera, evaluation poses and the sections of the other areas
    (sweep, reconstruct, servo, validate, temporal), read by the parsers the command line uses."""

    def __init__(self, sc: Any):
        self._sc = sc

    @classmethod
    def load(cls, path: Union[str, os.PathLike]) -> "Scenario":
        """Reads a scenario YAML file, or the bundled scenario of that name (``"paper_servo"``: a name without a
        path separator or .yaml that is not an existing file names ``data_dir()/scenarios/<name>.yaml``;
        ``vsing.scenarios()`` lists them). InputError (``.file``, ``.line``, ``.field``) on bad input, and for
        an unknown name (its message lists the bundled names)."""
        if not isinstance(path, (str, _os.PathLike)):
            raise TypeError(f"path: expected a str or os.PathLike, got {type(path).__name__} {path!r}")
        p = _os.fsdecode(path)
        if "\0" in p:
            raise ValueError("path: expected a file name without NUL characters")
        return cls(_vsing.Scenario.load(_vsing.resolve_scenario(p, data_dir())))

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Scenario":
        """A scenario from the dict a YAML file would give: the same validation, InputError with ``.field``."""
        return cls(_vsing.Scenario.from_dict(d))

    @classmethod
    def from_points(cls, points, sigma: float = 1.0) -> "Scenario":
        """A scenario of points alone (uniform σ, no sections)."""
        return cls(_vsing.Scenario.from_points(points, sigma))

    name = property(lambda self: self._sc.name, doc="The scenario's name.")
    description = property(lambda self: self._sc.description)
    file = property(lambda self: self._sc.file or None, doc="The file it was read from (None for a dict).")
    points = property(lambda self: self._sc.points, doc="(n, 3) object points.")
    eval_poses = property(lambda self: self._sc.eval_poses, doc="(K, 7) the eval section's poses.")
    eval_pose_names = property(lambda self: self._sc.eval_pose_names)
    sections = property(lambda self: self._sc.sections, doc="Top-level keys of the scenario.")

    @property
    def maps(self) -> list:
        """Names of the maps of the ``sweep:`` section."""
        return _vsing.map_names(self._sc)

    @property
    def experiments(self) -> list:
        """Names of the experiments of the ``servo:`` section."""
        return _vsing.experiment_names(self._sc)

    def evaluate(self, poses=None, threads: int = 0, out: Optional[Evaluation] = None) -> Evaluation:
        """evaluate() with the scenario's points, S and rank tolerance; poses default to the eval section's;
        ``out`` as in vsing.evaluate."""
        if poses is None:
            poses = self.eval_poses
        if out is not None and not isinstance(out, Evaluation):
            raise ValueError(f"out: expected a vsing.Evaluation, got {type(out).__name__}")
        if out is not None:
            out._reason = None
        d = _vsing.evaluate_scenario(self._sc, poses, threads, None if out is None else out._arrays())
        if out is None:
            return Evaluation(d)
        out._fill(d)
        return out

    def sweep(self, name: Optional[str] = None, section: Optional[Dict[str, Any]] = None, threads: int = 0) -> Map:
        """Map ``name`` of the scenario's ``sweep:`` section (the first one when None), or of ``section`` (a dict
        with the layout of a sweep section), evaluated in memory: the samples of ``vsing sweep``."""
        return Map(_vsing.sweep(self._sc, section, name or "", threads))

    def servo(self, experiment: str = "eq19") -> Trajectory:
        """vsing.servo(self, experiment)."""
        return servo(self, experiment)

    def validate(self, threads: int = 0, pose_check: bool = True) -> Validation:
        """vsing.validate(self, threads, pose_check)."""
        return validate(self, threads, pose_check)

    def temporal(self, trajectory: Any = "crossing", **overrides: Any) -> Temporal:
        """vsing.temporal(trajectory, self, **overrides): the scenario's temporal section as the defaults;
        ``trajectory`` a name of its generated trajectories, a Trajectory or a pair (t, poses)."""
        return temporal(trajectory, self, **overrides)

    def resolved_yaml(self) -> str:
        """The scenario with every default filled and every pose explicit, as YAML."""
        return self._sc.resolved_yaml()

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, {len(self.points)} points, sections={self.sections})"


del annotations  # the __future__ import's name (the flag is the compiler's): not part of the namespace
