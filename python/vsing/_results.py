"""Result classes of the vsing package: plain containers of numpy arrays and dicts, with the names of the
columns and keys the command line writes."""
from __future__ import annotations

import numbers
from typing import Any, Dict

import numpy as np

from . import _vsing

EVAL_SCALARS = ("rank", "cond", "det_L", "trace_F", "det_F", "logdet_F", "lambda_min_F", "lambda_max_F")


class Evaluation:
    """Metrics of L and F at N poses (the columns of ``vsing eval``), one row per pose, in input order.

    Attributes (numpy arrays, N rows): ``x`` (N, 2n) image points (x1, y1, x2, y2, ...) in normalized units;
    ``Z`` (N, n) depths in the camera frame (metres); ``sigma`` (N, 6) singular values of L, descending;
    ``rank`` (N,) float64: the number of σ_i above rank_rtol·σ_1, a whole number where valid and NaN where
    invalid (as the eval table writes it; ``ev.rank[ev.valid].astype(int)`` for integers); ``cond``, ``det_L``,
    ``trace_F``, ``det_F``, ``logdet_F``, ``lambda_min_F``, ``lambda_max_F`` (float64); ``cyl_distance`` signed
    distance of the camera centre to the analytic cylinder (metres, NaN unless n = 3); ``valid`` (bool): False
    when a point is behind the camera or the numbers overflow, then every number but cyl_distance is NaN
    (``rank`` included); ``reason`` (str): why a pose is invalid, ``behind_camera`` or ``non_finite`` ('' when
    valid), as the eval table's column (made on first access from ``reason_code``, uint8: 0 valid,
    1 behind_camera, 2 non_finite).
    """

    _REASONS = np.array(["", "behind_camera", "non_finite"])
    ARRAYS = ("x", "Z", "sigma") + EVAL_SCALARS + ("cyl_distance", "valid", "reason_code")

    def __init__(self, d: Dict[str, Any]):
        self._fill(d)

    def _fill(self, d: Dict[str, Any]) -> None:
        for k in self.ARRAYS:
            setattr(self, k, d[k])
        self._reason = None

    def _arrays(self) -> Dict[str, np.ndarray]:
        """The arrays an ``out=`` call writes into."""
        return {k: getattr(self, k) for k in self.ARRAYS}

    @property
    def reason(self) -> np.ndarray:
        """(N,) str: '' where valid, else ``behind_camera`` or ``non_finite``."""
        if self._reason is None:
            self._reason = self._REASONS[self.reason_code]
        return self._reason

    def __len__(self) -> int:
        return len(self.valid)

    @property
    def sigma_min(self) -> np.ndarray:
        """σ_6 (N,), the smallest singular value of L."""
        return self.sigma[:, 5]

    def to_dict(self) -> Dict[str, np.ndarray]:
        """The 1-D columns of ``vsing eval`` (x1, y1, ..., Z1, ..., sigma_1..sigma_6, rank, ..., cyl_distance,
        valid, reason), so that ``pandas.DataFrame(ev.to_dict())`` is the eval table (views, no copies)."""
        out: Dict[str, np.ndarray] = {}
        n = self.Z.shape[1]
        for i in range(n):
            out[f"x{i + 1}"] = self.x[:, 2 * i]
            out[f"y{i + 1}"] = self.x[:, 2 * i + 1]
        for i in range(n):
            out[f"Z{i + 1}"] = self.Z[:, i]
        for i in range(6):
            out[f"sigma_{i + 1}"] = self.sigma[:, i]
        for k in EVAL_SCALARS:
            out[k] = getattr(self, k)
        if n == 3:
            out["cyl_distance"] = self.cyl_distance
        out["valid"] = self.valid
        out["reason"] = self.reason
        return out

    def __repr__(self) -> str:
        return f"Evaluation({len(self)} poses, {int(self.valid.sum())} valid)"


class MetricGradient:
    """m(F) and its derivatives at one pose (arrays gain a leading N for N poses).

    ``value``: m(F); ``image`` (2n,): ∂m/∂(x1, y1, ...) with depths held, the paper's L_F (eq. 11, 14);
    ``depth`` (n,): ∂m/∂(Z1, ...); ``depth_held`` (6,): L_F L, the paper's eq. (15) row (ṁ = L_F L v, the depth
    change ignored); ``full`` (6,): the full derivative ∂m/∂v including the depth change.
    """

    def __init__(self, d: Dict[str, Any]):
        self.value = d["value"]
        self.image = d["image"]
        self.depth = d["depth"]
        self.depth_held = d["depth_held"]
        self.full = d["full"]

    @property
    def L_F(self) -> np.ndarray:
        """Alias of ``image`` (the paper's name)."""
        return self.image

    def __repr__(self) -> str:
        return f"MetricGradient(value={self.value!r})"


def _vector(v, name: str) -> np.ndarray:
    """v as a finite (3,) float64 vector; ValueError naming the argument otherwise."""
    try:
        a = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != (3,) or not np.isfinite(a).all():
        raise ValueError(f"{name}: expected a vector (x, y, z) of three finite numbers, got {v!r}")
    return a


class Cylinder:
    """A cylinder in the world frame: ``centre`` (3,) a point of the axis (metres), ``axis`` (3,) unit
    direction, ``radius`` (metres)."""

    def __init__(self, centre, axis, radius: float):
        self.centre = _vector(centre, "centre")
        self.axis = _vector(axis, "axis")
        if not np.linalg.norm(self.axis) > 0:
            raise ValueError(f"axis: expected a non-zero direction, got {axis!r}")
        if isinstance(radius, (str, bytes)) or not isinstance(radius, numbers.Real):
            raise TypeError(f"radius: expected a number, got {type(radius).__name__} {radius!r}")
        if not (np.isfinite(radius) and radius >= 0):
            raise ValueError(f"radius: expected a finite number >= 0 (metres), got {radius!r}")
        self.radius = float(radius)

    def distance(self, centres) -> Any:
        """Signed distance ρ − r (metres, negative inside) of camera centres (M, 3) → (M,), or (3,) → float."""
        return _vsing.cylinder_distance(self.centre, self.axis, self.radius, centres)

    def __repr__(self) -> str:
        return f"Cylinder(centre={self.centre.tolist()}, axis={self.axis.tolist()}, radius={self.radius!r})"


class Fields(dict):
    """A map's fields: a dict of float64 arrays (M,) named as the map's PCD/CSV columns. The aliases the command
    line accepts resolve (``sigma_6`` → ``sigma_min``, ``sigma_1`` → ``sigma_max``, where the map has those); an
    unknown name raises a KeyError whose message lists the fields."""

    ALIASES = {"sigma_6": "sigma_min", "sigma_1": "sigma_max"}

    def __missing__(self, key):
        alias = self.ALIASES.get(key) if isinstance(key, str) else None
        if alias is not None and dict.__contains__(self, alias):
            return dict.__getitem__(self, alias)
        close = [f for f in self if isinstance(key, str) and f.startswith(key + "_")]
        cone = "n_valid" in self
        hint = ""
        if close:
            hint = (f" (this map has it aggregated over orientations: {', '.join(close)})" if cone
                    else f" (did you mean {', '.join(close)}?)")
        raise KeyError(f"{key!r}: no such field of this map{hint}; fields: {', '.join(self)}")

    def __contains__(self, key) -> bool:
        alias = self.ALIASES.get(key) if isinstance(key, str) else None
        return dict.__contains__(self, key) or (alias is not None and dict.__contains__(self, alias))

    def get(self, key, default=None):
        return self[key] if key in self else default


class Map:
    """One singularity map evaluated in memory.

    ``name``; ``centres`` (M, 3) camera centres (world frame, metres), first grid axis fastest; ``shape`` the grid
    as a C-order shape (plane: (n_v, n_u); box: (n_z, n_y, n_x)), so ``m.fields["sigma_min"].reshape(m.shape)`` is
    an image; ``fields`` (vsing._results.Fields, a dict) of float64 arrays (M,) named as the map's PCD/CSV columns
    (the aliases sigma_6 and sigma_1 resolve; an unknown name is a KeyError listing the fields); ``summary`` the
    dict of ``<name>.summary.json`` (without ``outputs``); ``spec`` the resolved map specification.
    """

    def __init__(self, d: Dict[str, Any]):
        self.name = d["name"]
        self.centres = d["centres"]
        self.shape = tuple(d["shape"])
        self.fields = Fields(d["fields"]) if isinstance(d["fields"], dict) else d["fields"]  # checked where used
        self.summary = d["summary"]
        self.spec = d["spec"]

    def grid(self, field: str) -> np.ndarray:
        """``fields[field]`` reshaped to ``shape`` (aliases resolve; KeyError listing the fields otherwise)."""
        return self.fields[field].reshape(self.shape)

    def __repr__(self) -> str:
        return f"Map({self.name!r}, shape={self.shape}, fields={list(self.fields)})"


class Trajectory:
    """A closed-loop servo run, K logged steps.

    Arrays: ``t`` (K,) seconds; ``pose`` (K, 7) [cx, cy, cz, qw, qx, qy, qz] (w_T_c); ``v`` (K, 6) the applied
    camera velocity (vx, vy, vz in m/s, wx, wy, wz in rad/s, camera frame); ``v_classical`` (K, 6) −λ L⁺ e;
    ``x`` (K, 2n) image points; ``e`` (K, 2n) their error to the desired image; ``e_norm``, ``e_max``,
    ``sigma_min``, ``det_L``, ``trace_F``, ``det_F``, ``lambda_min_F``, ``cyl_distance`` (metres), ``av_metric``,
    ``av_weight``, ``solve_status``, ``singular_distance`` (K,; the distance to the singular set: signed for the
    cylinder, to the nearest isolated centre for n >= 4, NaN without one). ``summary``: the numbers of summary.json's ``summary``; ``events``:
    list of dicts (t, kind, detail); ``controller``: the resolved controller.
    """

    ARRAYS = ("t", "pose", "v", "v_classical", "x", "e", "e_norm", "e_max", "sigma_min", "det_L", "trace_F",
              "det_F", "lambda_min_F", "cyl_distance", "av_metric", "av_weight", "solve_status", "singular_distance")

    def __init__(self, d: Dict[str, Any]):
        for k in self.ARRAYS:
            setattr(self, k, d[k])
        self.summary = d["summary"]
        self.events = d["events"]
        self.controller = d["controller"]
        self.experiment = d.get("experiment")

    def __len__(self) -> int:
        return len(self.t)

    def __repr__(self) -> str:
        return f"Trajectory({len(self)} steps, converged={self.summary.get('converged')})"


class Validation:
    """A validation campaign, what ``vsing validate`` writes: ``records`` the columns of runs.csv (dict of arrays,
    one row per run), ``aggregate`` the dict of aggregate.json, ``pose_check`` the columns of pose_check.csv
    (Monte Carlo Gauss–Newton pose estimates against the Cramér–Rao bound along trajectories: controller, run,
    step, t (s), distance (m, signed, to the cylinder), sigma_min, samples, converged, other_solution, crb_trace,
    crb_dims, empirical_trace, trace_ratio, ratio_lo, ratio_hi, verdict, and the same with the non-converged
    runs: empirical_trace_all, trace_ratio_all, ratio_all_lo, ratio_all_hi, verdict_all; a verdict is
    "consistent", "above" or "below" the bound, or "undefined") and ``pose_check_summary`` the dict of
    pose_check.json (verdict counts, their ``sentence``, by distance band; both None when not run), ``grid``
    the columns of grid.csv and ``frontier`` the dict of frontier.json (None without a campaign grid; with
    ``frontier: {search: bisect}`` the bisections with every probe), ``search`` the list of search.json (one
    dict per controller entry with ``search:``: spec, evaluations, best setting with its rates) and
    ``search_trace`` the columns of search.csv (both None without searches), ``runs`` and ``total_steps``."""

    def __init__(self, d: Dict[str, Any]):
        self.records = d["records"]
        self.aggregate = d["aggregate"]
        self.pose_check = d["pose_check"]
        self.pose_check_summary = d["pose_check_summary"]
        self.grid = d["grid"]
        self.frontier = d["frontier"]
        self.search = d["search"]
        self.search_trace = d["search_trace"]
        self.runs = d["runs"]
        self.total_steps = d["total_steps"]

    def __repr__(self) -> str:
        pc = ""
        if self.pose_check_summary is not None:
            v = self.pose_check_summary["verdicts"]
            pc = (f", pose check: consistent with the bound at {v['consistent']} of {self.pose_check_summary['points']}"
                  f" points, above at {v['above']}, below at {v['below']}")
        return f"Validation({self.runs} runs{pc})"


class Temporal:
    """Single-image versus temporal pose uncertainty along a trajectory: every column of temporal.csv as an
    attribute (``step``, ``t``, ``cx``, ``cy``, ``cz``, ``cyl_distance``, ``observed``, ``single_trace``, ...,
    ``window_lambda_max``, and ``mc_trace``, ``mc_ratio`` with Monte Carlo), ``crossings`` (steps where the
    signed distance changes sign), ``summary`` (temporal_summary.json), ``options`` (the prior, noise, σ,
    window, Monte Carlo runs, seed and exclusion distance used)."""

    def __init__(self, d: Dict[str, Any]):
        self.columns = d["columns"]
        for k, v in self.columns.items():
            setattr(self, k, v)
        self.crossings = d["crossings"]
        self.summary = d["summary"]
        self.options = d["options"]

    def to_dict(self) -> Dict[str, np.ndarray]:
        """The columns of temporal.csv, in its order."""
        return dict(self.columns)

    def __repr__(self) -> str:
        return f"Temporal({len(self.t)} steps, {len(self.crossings)} crossings)"


class SingularSet:
    """Every real singular camera centre of n points (``vsing singular-set``'s singular_set.json): ``kind``
    ("points", "cylinder" for n = 3, "none"), ``certified``, ``certificate``, ``degeneracy``, ``warnings``;
    per centre (K rows) ``positions`` (K, 3), ``sigma_min``, ``sigma_ratio`` (K,; NaN where a depth is 0),
    ``admissible`` (K,) bool, ``mirror`` (K, 3) = 2O − C, ``pair`` (K,) int (−1: none), ``residual`` (K,),
    ``error_bound`` (K,) (proven distance to the exact centre), ``centre_certified`` (K,) bool,
    ``cone_half_angle_deg`` (K,) the field of view a camera at the centre needs (NaN: inadmissible);
    ``visibility`` (dict: admissible, within_30deg, within_60deg); ``near`` (dict or None: tau, count,
    smallest_ratio, centres with position, sigma_ratio, subset, admissible, cone_half_angle_deg) and
    ``near_positions`` (M, 3), ``near_ratio`` (M,); ``sphere_centre`` (3,) for n >= 4; ``cylinder`` (dict) for
    n = 3; ``report`` is the whole dict."""

    def __init__(self, report: Dict[str, Any]):
        self.report = report
        c = report["centres"]
        self.kind = report["kind"]
        self.certified = bool(report["certified"])
        self.certificate = report["certificate"]
        self.degeneracy = report["degeneracy"]
        self.warnings = list(report["warnings"])
        self.cylinder = report.get("cylinder")
        self.sphere_centre = np.array(report["sphere_centre"], dtype=float) if "sphere_centre" in report else None
        self.positions = np.array([r["position"] for r in c], dtype=float).reshape(-1, 3)
        nan = float("nan")
        self.sigma_min = np.array([nan if r["sigma_min"] is None else r["sigma_min"] for r in c], dtype=float)
        self.sigma_ratio = np.array([nan if r["sigma_ratio"] is None else r["sigma_ratio"] for r in c], dtype=float)
        self.admissible = np.array([r["admissible"] for r in c], dtype=bool)
        self.mirror = np.array([r["mirror"] for r in c], dtype=float).reshape(-1, 3)
        self.pair = np.array([r["pair"] for r in c], dtype=int)
        self.residual = np.array([r["residual"] for r in c], dtype=float)
        self.error_bound = np.array([r["error_bound"] for r in c], dtype=float)
        self.centre_certified = np.array([r["certified"] for r in c], dtype=bool)
        self.cone_half_angle_deg = np.array([nan if r.get("cone_half_angle_deg") is None else r["cone_half_angle_deg"]
                                             for r in c], dtype=float)
        self.visibility = report.get("visibility")
        self.near = report.get("near")
        nc = self.near["centres"] if self.near else []
        self.near_positions = np.array([r["position"] for r in nc], dtype=float).reshape(-1, 3)
        self.near_ratio = np.array([r["sigma_ratio"] for r in nc], dtype=float)

    def __len__(self) -> int:
        return len(self.positions)

    def __repr__(self) -> str:
        return f"SingularSet(kind={self.kind!r}, centres={len(self)}, certified={self.certified})"


class Reconstruction:
    """The cylinder reconstruction, as report.json holds it: every top-level key is an attribute (``fits``
    the CGAL / PCL / polished fits, ``result`` the chosen one, ``analytic`` and ``agreement`` its comparison
    with the analytic cylinder, ``samples``, ``box``, ...); ``report`` is the whole dict."""

    def __init__(self, report: Dict[str, Any]):
        self.report = report
        for k, v in report.items():
            setattr(self, k, v)

    def __repr__(self) -> str:
        return f"Reconstruction(keys={list(self.report)})"
