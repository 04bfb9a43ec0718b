"""An independent reference implementation of the paper's servo (numpy only; imports nothing of vsing).

Written from D. J. Agravante and F. Chaumette, "Active vision for pose estimation applied to singularity
avoidance in visual servoing" (IROS 2017), eqs. (1)-(19), and from vsing's documented definitions where the
paper leaves a choice open (docs/scenario.md, docs/design.md, docs/paper-map.md, docs/conventions.md). Every
function names the equation or the document it follows. It is deliberately plain: dense numpy, SVD and
`numpy.linalg.solve`, no shared code with vsing's C++ (other algorithms where vsing has its own: the metrics
from the SVD of S^1/2 L, the gradients from eigen/singular vectors, the SE(3) exponential in closed form).

Conventions (docs/conventions.md): camera x right, y down, z forward; a pose is (w_R_c, c), a world point
in the camera is c_p = w_R_c^T (w_p - c); v = (vx, vy, vz, wx, wy, wz) in the camera frame; L rows
x1, y1, x2, y2, ...
"""
import math

import numpy as np

METRICS = ("trace", "det", "logdet", "lambda_min", "softmin")
DERIVATIVES = ("depth_held", "full")          # scenario spelling: `paper` = depth_held (eq. 15)
NORMALIZATIONS = ("proportional", "log_rate")  # scenario spelling: `paper` = proportional (eq. 16)


# ---------------------------------------------------------------------------------------------------------
# Geometry: poses, projection (eqs. 1-2), look-at (docs/conventions.md), the SE(3) exponential
# ---------------------------------------------------------------------------------------------------------

def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def look_at(centre, target, roll_deg=0.0):
    """docs/conventions.md "Look-at orientations": optical axis z towards the target, camera x as horizontal
    as the world up (+z) allows, camera y away from the up; the world x axis replaces the up when the axis is
    parallel to it; then a roll about the optical axis."""
    c = np.asarray(centre, float)
    z = np.asarray(target, float) - c
    z = z / np.linalg.norm(z)
    up = np.array([0.0, 0.0, 1.0])
    if np.linalg.norm(np.cross(z, up)) < 1e-9:
        up = np.array([1.0, 0.0, 0.0])
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)  # y . up = (z . up)^2 - 1 <= 0: away from the up
    R = np.column_stack([x, y, z])
    if roll_deg:
        a = math.radians(roll_deg)
        Rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1.0]])
        R = R @ Rz
    return R, c


def quat_from_R(R):
    """Unit quaternion (qw, qx, qy, qz) of a rotation matrix, qw >= 0 (Shepperd's method)."""
    t = np.trace(R)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k]) * 2
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


def R_from_quat(q):
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def se3_exp(xi):
    """exp of the twist xi = (nu, omega) (docs/notes: ViSP's vpExponentialMap::direct): rotation by
    Rodrigues, translation V nu with V = I + (1 - cos t)/t^2 [w] + (t - sin t)/t^3 [w]^2."""
    nu, om = np.asarray(xi[:3], float), np.asarray(xi[3:], float)
    th = float(np.linalg.norm(om))
    W = skew(om)
    if th < 1e-8:  # Taylor series to well below double precision at this angle
        A = 1.0 - th * th / 6.0
        B = 0.5 - th * th / 24.0
        C = 1.0 / 6.0 - th * th / 120.0
    else:
        A = math.sin(th) / th
        B = (1.0 - math.cos(th)) / (th * th)
        C = (th - math.sin(th)) / (th ** 3)
    R = np.eye(3) + A * W + B * (W @ W)
    V = np.eye(3) + B * W + C * (W @ W)
    return R, V @ nu


def move(R, c, v, dt):
    """docs/conventions.md: w_T_c <- w_T_c . exp(dt [v]) (right multiplication, v in the camera frame)."""
    dR, dt_c = se3_exp(np.asarray(v, float) * dt)
    return R @ dR, c + R @ dt_c


def observe(R, c, points):
    """Eqs. (1)-(2): c_p = w_R_c^T (w_p - c), x = X/Z, y = Y/Z. Returns (xy (2n,), Z (n,))."""
    cp = (np.asarray(points, float) - c) @ R  # rows: (R^T (p - c))^T
    Z = cp[:, 2]
    xy = np.column_stack([cp[:, 0] / Z, cp[:, 1] / Z]).reshape(-1)
    return xy, Z


# ---------------------------------------------------------------------------------------------------------
# Interaction matrix (eqs. 3-4), Fisher information (eqs. 8, 12), metrics (Sec. III)
# ---------------------------------------------------------------------------------------------------------

def interaction(xy, Z):
    """Eq. (4) for every point, stacked (eq. 3): rows x1, y1, x2, y2, ..."""
    x, y, iz = xy[0::2], xy[1::2], 1.0 / np.asarray(Z, float)
    L = np.zeros((2 * len(iz), 6))
    L[0::2, 0], L[0::2, 2], L[0::2, 3], L[0::2, 4], L[0::2, 5] = -iz, x * iz, x * y, -(1.0 + x * x), y
    L[1::2, 1], L[1::2, 2], L[1::2, 3], L[1::2, 4], L[1::2, 5] = -iz, y * iz, 1.0 + y * y, -x * y, -x
    return L


def fisher(L, s):
    """Eq. (8) with S = diag(s) (eq. 12: s = 1/sigma^2 per row)."""
    return L.T @ (s[:, None] * L)


def metric_and_G(L, s, metric, tau=0.05):
    """m(F) (eq. 9) and G = dm/dF for F = L^T S L, from the SVD of S^1/2 L (so det F = det(S^1/2 L)^2 and
    lambda_min = sigma_min^2 stay accurate next to the cylinder). Metrics (Sec. III and docs/paper-map.md):
    trace (T-optimality), det (D), logdet, lambda_min (E), softmin = -tau log sum exp(-lambda_i / tau)."""
    if metric == "trace":
        return float(np.sum(s[:, None] * L * L)), np.eye(6)
    A = np.sqrt(s)[:, None] * L
    _, sv, Vt = np.linalg.svd(A)
    lam = sv ** 2                      # eigenvalues of F, descending
    U = Vt.T                           # eigenvectors of F (columns)
    if metric == "det":
        if A.shape[0] == 6:
            m = float(np.linalg.det(A)) ** 2
        else:
            m = float(np.prod(lam))
        # adj F = sum_i (prod_{j != i} lambda_j) u_i u_i^T: finite on the cylinder too
        cof = np.array([np.prod(np.delete(lam, i)) for i in range(6)])
        return m, (U * cof) @ U.T
    if metric == "logdet":
        if A.shape[0] == 6:
            d = abs(float(np.linalg.det(A)))
            m = 2.0 * math.log(d) if d > 0 else -math.inf
        else:
            m = float(np.sum(np.log(lam)))
        with np.errstate(divide="ignore"):
            return m, (U / lam) @ U.T
    if metric == "lambda_min":
        u = U[:, -1]
        return float(lam[-1]), np.outer(u, u)
    if metric == "softmin":
        lmin = lam[-1]
        ex = np.exp(-(lam - lmin) / tau)
        m = float(lmin - tau * math.log(np.sum(ex)))
        wts = ex / np.sum(ex)          # dm/dlambda_i: the softmax weights
        return m, (U * wts) @ U.T
    raise ValueError(metric)


def metric_derivatives(xy, Z, s, metric, tau=0.05):
    """Returns (m, L_F (eq. 11, 1 x 2n, depths held), dm/dZ (n,), d_paper (eq. 15: L_F L), d_full).

    dm = <G, dF>, dF = dL^T S L + L^T S dL, so dm/dq = 2 sum_r s_r (L_r G) . dL_r/dq (domain notes).
    The full derivative of m along the motion adds the depth change: d_full = L_F L + sum_i dm/dZ_i L_Zi,
    L_Zi = [0, 0, -1, -y_i Z_i, x_i Z_i, 0] (docs/paper-map.md, eq. 15 row)."""
    L = interaction(xy, Z)
    m, G = metric_and_G(L, s, metric, tau)
    n = len(Z)
    W = s[:, None] * (L @ G)            # rows s_r L_r G
    wx, wy = W[0::2], W[1::2]           # per point: the x row and the y row
    x, y = xy[0::2], xy[1::2]
    # The derivatives of the two rows of eq. (4) in x, y, Z (dL_dpoint), contracted with w_x, w_y:
    LF = np.zeros(2 * n)
    LF[0::2] = 2.0 * (wx[:, 2] / Z + y * wx[:, 3] - 2.0 * x * wx[:, 4] - y * wy[:, 4] - wy[:, 5])
    LF[1::2] = 2.0 * (x * wx[:, 3] + wx[:, 5] + wy[:, 2] / Z + 2.0 * y * wy[:, 3] - x * wy[:, 4])
    dZ = 2.0 * (wx[:, 0] - x * wx[:, 2] + wy[:, 1] - y * wy[:, 2]) / (Z * Z)
    d_paper = LF @ L
    LZ = np.zeros((n, 6))               # L_Zi = [0, 0, -1, -y_i Z_i, x_i Z_i, 0]
    LZ[:, 2] = -1.0
    LZ[:, 3] = -y * Z
    LZ[:, 4] = x * Z
    d_full = d_paper + dZ @ LZ
    return m, LF, dZ, d_paper, d_full


def trace_F_eq13(x, y, Z, sx=1.0, sy=1.0):
    """Eq. (13), the trace of F of one point, transcribed term by term (for a check of the general code)."""
    return (y * y / (sy * sy * Z * Z) + x * x / (sx * sx * Z * Z) + 1 / (sy * sy * Z * Z) + 1 / (sx * sx * Z * Z)
            + (y * y + 1) ** 2 / sy ** 2 + x * x * y * y / sy ** 2 + x * x * y * y / sx ** 2 + y * y / sx ** 2
            + (-x * x - 1) ** 2 / sx ** 2 + x * x / sy ** 2)


def LF_eq14(x, y, Z, sx=1.0, sy=1.0):
    """Eq. (14) transcribed."""
    return np.array([2 * x / (sx ** 2 * Z * Z) + 2 * x * y * y / sy ** 2 + 2 * x * y * y / sx ** 2
                     - 4 * x * (-x * x - 1) / sx ** 2 + 2 * x / sy ** 2,
                     2 * y / (sy ** 2 * Z * Z) + 4 * y * (y * y + 1) / sy ** 2 + 2 * x * x * y / sy ** 2
                     + 2 * x * x * y / sx ** 2 + 2 * y / sx ** 2])


# ---------------------------------------------------------------------------------------------------------
# The singularity cylinder (Sec. IV; docs/conventions.md)
# ---------------------------------------------------------------------------------------------------------

def cylinder(points):
    """Axis through the circumcentre along n = (P2 - P1) x (P3 - P1) / |.|, radius the circumradius."""
    P1, P2, P3 = np.asarray(points, float)
    a, b = P2 - P1, P3 - P1
    n = np.cross(a, b)
    n2 = n @ n
    # circumcentre of a triangle: P1 + ((|a|^2 b - |b|^2 a) x n) / (2 |n|^2)
    cc = P1 + np.cross((a @ a) * b - (b @ b) * a, n) / (2.0 * n2)
    return cc, n / math.sqrt(n2), float(np.linalg.norm(P1 - cc))


def signed_distance(cyl, c):
    """rho - r, negative inside (docs/conventions.md)."""
    cc, axis, r = cyl
    d = np.asarray(c, float) - cc
    return float(np.linalg.norm(d - (d @ axis) * axis)) - r


# ---------------------------------------------------------------------------------------------------------
# Tasks (eqs. 6, 16, 18), the regularization of (7), (17), (19), the normal equations, the classical law
# ---------------------------------------------------------------------------------------------------------

def visual_rows(L, e, gain):
    """Eq. (6): f_vs = 1/2 |L v + lambda e|^2 = 1/2 |J v - r|^2 with J = L, r = -lambda e."""
    return L, -gain * e


def active_vision_rows(xy, Z, s, av):
    """Eq. (16): f_F = 1/2 |L_F L v - lambda m|^2 (e_F = 1/m, de_F/dt = -lambda e_F gives dm/dt = lambda m).
    docs/scenario.md and docs/paper-map.md: J is d_paper (eq. 15, `derivative: paper`) or d_full; the
    `paper` normalization asks dm/dt = lambda |m| (|m| so a negative log det still asks for growth);
    `log_rate` asks d log m / dt = lambda, i.e. J / |m| and r = lambda, except for logdet, which already is a
    log: dm/dt = lambda. A row that is not finite is switched off (J = 0, r = 0)."""
    m, _, _, d_paper, d_full = metric_derivatives(xy, Z, s, av["metric"], av.get("softmin_tau", 0.05))
    d = d_paper if av["derivative"] == "depth_held" else d_full
    lam = av["gain"]
    if av["normalization"] == "proportional":
        r = lam * abs(m)
    elif av["metric"] == "logdet":
        r = lam
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            d = d / abs(m)
        r = lam
    J = d.reshape(1, 6)
    if not (np.all(np.isfinite(J)) and math.isfinite(r)):
        return np.zeros((1, 6)), np.zeros(1), m
    return J, np.array([r]), m


def position_rows(R, c, goal, gain):
    """Eq. (18): L_pos = [I3 0]; e_pos = c_R_w (c_goal - c) (goal minus current, in the camera frame, so
    that r = lambda e_pos moves towards the goal: docs/paper-map.md eq. 18 row)."""
    J = np.hstack([np.eye(3), np.zeros((3, 3))])
    return J, gain * (R.T @ (np.asarray(goal, float) - c))


def weighted_velocity(rows, w_reg):
    """Eqs. (7), (17), (19): argmin sum_k w_k 1/2 |J_k v - r_k|^2 + w |v|^2. Setting the gradient to zero:
    (sum_k w_k J_k^T J_k + 2 w I) v = sum_k w_k J_k^T r_k (the paper's w; domain notes "The paper's cost")."""
    H = 2.0 * w_reg * np.eye(6)
    g = np.zeros(6)
    for w, J, r in rows:
        H += w * (J.T @ J)
        g += w * (J.T @ r)
    return np.linalg.solve(H, g)


def classical_velocity(L, e, gain, svd=None):
    """The classical law v = -lambda L^+ e (Sec. V, Figs. 4 and 7; the minimum-norm solution of eq. 5), the
    pseudo-inverse from the SVD of L (singular values below 1e-12 sigma_max dropped)."""
    U, sv, Vt = np.linalg.svd(L, full_matrices=False) if svd is None else svd
    keep = sv > 1e-12 * sv[0]
    return -gain * (Vt[keep].T @ ((U[:, keep].T @ e) / sv[keep]))


def adaptive_factor(q, threshold, power, max_factor):
    """docs/scenario.md `active_vision.adaptive`: w_F,eff = w_F clamp((q0/q)^power, 1, max_factor),
    q = sigma_min(L) or lambda_min(F) (q <= 0 gives max_factor)."""
    if not q > 0:
        return max_factor
    return min(max(math.pow(threshold / q, power), 1.0), max_factor)


# ---------------------------------------------------------------------------------------------------------
# The closed loop (docs/design.md "Servo": measure, control, move; docs/scenario.md `servo`)
# ---------------------------------------------------------------------------------------------------------

def sigma_min_of(L, svd=None):
    """sigma_min of L itself (docs/conventions.md: sigma_1..6 are the singular values of L; the adaptive
    weight's q = sigma_min(L), docs/scenario.md)."""
    return float((np.linalg.svd(L, compute_uv=False) if svd is None else svd[1])[-1])


def lambda_min_F(L, s):
    """lambda_min(F) = sigma_min(S^1/2 L)^2 (eq. 8)."""
    return float(np.linalg.svd(np.sqrt(s)[:, None] * L, compute_uv=False)[-1]) ** 2


def controller_velocity(ctl, R, c, xy, Z, desired_xy, s, goal, sigma_min=None):
    """The controller of docs/scenario.md (`kind` weighted or classical). Returns (v, av_metric, av_weight)."""
    L = interaction(xy, Z)
    e = xy - desired_xy
    if sigma_min is None:
        sigma_min = sigma_min_of(L)
    vis = ctl.get("visual", {})
    vis_gain = vis.get("gain", 1.0)
    if ctl.get("kind", "weighted") == "classical":
        return classical_velocity(L, e, vis_gain), math.nan, math.nan
    rows = []
    J, r = visual_rows(L, e, vis_gain)
    rows.append((vis.get("weight", 1.0), J, r))
    av_m, av_w = math.nan, math.nan
    av = ctl.get("active_vision")
    if av is not None and av.get("enabled", True):
        J, r, av_m = active_vision_rows(xy, Z, s, av)
        w = av.get("weight", 1.0)
        ad = av.get("adaptive")
        if ad is not None:
            on = ad.get("on", ad.get(True, "sigma_min"))  # PyYAML reads the key `on` as the boolean True
            q = sigma_min if on == "sigma_min" else lambda_min_F(L, s)
            w *= adaptive_factor(q, ad.get("threshold", 0.1), ad.get("power", 2.0), ad.get("max_factor", 1000.0))
        av_w = w
        rows.append((w, J, r))
    pos = ctl.get("position")
    if pos is not None and pos.get("enabled", True):
        J, r = position_rows(R, c, goal, pos.get("gain", 1.0))
        rows.append((pos.get("weight", 1.0), J, r))
    return weighted_velocity(rows, ctl.get("regularization", 1e-3)), av_m, av_w


def simulate(points, s, R0, c0, Rd, cd, ctl, dt, duration, threshold, goal, stop_at_convergence=True,
             classical_gain=None):
    """docs/design.md "Servo" and docs/scenario.md `servo`: at step k (t = k dt, k = 0 .. N, N = duration / dt
    rounded up; src/vsing/servo/simulate.h's loop, which the docs do not spell out)
    the camera observes, the step is logged (pose, v, v_classical, sigma_min, signed distance), the run has
    converged when max_i |e_i| < threshold (and stops there when `stop_at_convergence`), else the pose moves
    by exp(dt [v]). A point behind the camera (Z <= 0) stops the run."""
    points = np.asarray(points, float)
    desired_xy, _ = observe(Rd, cd, points)
    cyl = cylinder(points) if len(points) == 3 else None
    if classical_gain is None:
        classical_gain = ctl.get("visual", {}).get("gain", 1.0)
    max_steps = int(math.ceil(duration / dt - 1e-9))
    R, c = R0.copy(), np.asarray(c0, float).copy()
    steps = []
    converged = False
    behind = False
    for k in range(max_steps + 1):
        xy, Z = observe(R, c, points)
        if np.any(Z <= 1e-9):
            behind = True
            break
        L = interaction(xy, Z)
        e = xy - desired_xy
        svd = np.linalg.svd(L, full_matrices=False)
        smin = sigma_min_of(L, svd)
        converged = float(np.max(np.abs(e))) < threshold
        v, av_m, av_w = controller_velocity(ctl, R, c, xy, Z, desired_xy, s, goal, smin)
        steps.append({
            "t": k * dt, "R": R.copy(), "c": c.copy(), "v": v,
            "v_classical": classical_velocity(L, e, classical_gain, svd),
            "sigma_min": smin, "distance": signed_distance(cyl, c) if cyl else math.nan,
            "metric": av_m, "av_weight": av_w, "e_max": float(np.max(np.abs(e))),
        })
        if converged and stop_at_convergence:
            break
        if k < max_steps:
            R, c = move(R, c, v, dt)
    return steps, outcome(steps, converged, behind, cyl, points, Rd, cd, desired_xy)


def count_crossings(d):
    """Crossings of the cylinder between consecutive steps: the sign of the signed distance changes (negative
    inside; a step exactly on it counts as outside: docs/conventions.md)."""
    n = 0
    for d0, d1 in zip(d[:-1], d[1:]):
        if (d0 < 0) != (d1 < 0):
            n += 1
    return n


def outcome(steps, converged, behind, cyl, points, Rd, cd, desired_xy):
    d = [st["distance"] for st in steps]
    out = {
        "steps": len(steps),
        "converged": bool(converged),  # the state at the last step (docs/design.md Servo limits)
        "behind_camera": behind,
        "crossings": count_crossings(d) if cyl else 0,
        "min_abs_distance": min(abs(x) for x in d) if steps and cyl else 0.0,
        "min_sigma_min": min(st["sigma_min"] for st in steps) if steps else 0.0,
        "peak_v": max(float(np.linalg.norm(st["v"])) for st in steps) if steps else 0.0,
        "peak_v_classical": max(float(np.linalg.norm(st["v_classical"])) for st in steps) if steps else 0.0,
    }
    if steps:
        out["final_c"] = steps[-1]["c"]
    return out


# ---------------------------------------------------------------------------------------------------------
# P3P (Sec. IV: "there can be four solutions"): Grunert's quartic, as reviewed by Haralick et al. (IJCV 1994)
# ---------------------------------------------------------------------------------------------------------

def p3p(points, xy):
    """Every camera pose (R = w_R_c, c) that sees the three points at the normalized image xy.

    Grunert: the distances s_i along the unit bearings b_i satisfy s_i^2 + s_j^2 - 2 s_i s_j cos = |P_i - P_j|^2;
    with s2 = u s1, s3 = v s1 they reduce to a quartic in v (Haralick et al. 1994, eqs. of Sec. 2.1). Each
    real root with positive distances gives the camera-frame points s_i b_i; the pose is the rigid motion
    taking the world points to them (Horn / Kabsch, exact for three points). Roots are polished by Newton on
    the three distance equations."""
    P = np.asarray(points, float)
    B = np.column_stack([xy[0::2], xy[1::2], np.ones(3)])
    B /= np.linalg.norm(B, axis=1)[:, None]
    a = np.linalg.norm(P[1] - P[2])
    b = np.linalg.norm(P[0] - P[2])
    c = np.linalg.norm(P[0] - P[1])
    ca, cb, cg = B[1] @ B[2], B[0] @ B[2], B[0] @ B[1]   # cos alpha, cos beta, cos gamma
    a2, b2, c2 = a * a, b * b, c * c
    k1 = (a2 - c2) / b2
    A4 = (k1 - 1) ** 2 - 4 * c2 / b2 * ca ** 2
    A3 = 4 * (k1 * (1 - k1) * cb - (1 - (a2 + c2) / b2) * ca * cg + 2 * c2 / b2 * ca ** 2 * cb)
    A2 = 2 * (k1 ** 2 - 1 + 2 * k1 ** 2 * cb ** 2 + 2 * (b2 - c2) / b2 * ca ** 2
              - 4 * (a2 + c2) / b2 * ca * cb * cg + 2 * (b2 - a2) / b2 * cg ** 2)
    A1 = 4 * (-k1 * (1 + k1) * cb + 2 * a2 / b2 * cg ** 2 * cb - (1 - (a2 + c2) / b2) * ca * cg)
    A0 = (1 + k1) ** 2 - 4 * a2 / b2 * cg ** 2
    sols = []
    for v in np.roots([A4, A3, A2, A1, A0]):
        if abs(v.imag) > 1e-6 * max(1.0, abs(v)):
            continue
        v = v.real
        den = 2 * (cg - v * ca)
        if abs(den) < 1e-14:
            continue
        u = ((-1 + k1) * v * v - 2 * k1 * cb * v + 1 + k1) / den
        q = 1 + v * v - 2 * v * cb
        if q <= 0:
            continue
        s1 = math.sqrt(b2 / q)
        s = np.array([s1, u * s1, v * s1])
        if np.any(s <= 0):
            continue
        s = _polish(s, B, P)
        if s is None:
            continue
        sols.append(_absolute_orientation(P, s[:, None] * B))
    # distinct solutions only (a double root gives the same pose twice)
    out = []
    for R, cc in sols:
        if all(np.linalg.norm(cc - c0) > 1e-9 for _, c0 in out):
            out.append((R, cc))
    return out


def _polish(s, B, P):
    pairs = [(0, 1), (0, 2), (1, 2)]
    d2 = np.array([np.sum((P[i] - P[j]) ** 2) for i, j in pairs])
    for _ in range(20):
        X = s[:, None] * B
        f = np.array([np.sum((X[i] - X[j]) ** 2) for i, j in pairs]) - d2
        J = np.zeros((3, 3))
        for r, (i, j) in enumerate(pairs):
            diff = X[i] - X[j]
            J[r, i] = 2 * diff @ B[i]
            J[r, j] = -2 * diff @ B[j]
        try:
            step = np.linalg.solve(J, f)
        except np.linalg.LinAlgError:
            break
        s = s - step
        if np.max(np.abs(step)) < 1e-15 * np.max(s):
            break
    X = s[:, None] * B
    f = np.array([np.sum((X[i] - X[j]) ** 2) for i, j in pairs]) - d2
    return s if np.all(s > 0) and np.max(np.abs(f)) < 1e-10 * np.max(d2) else None


def _absolute_orientation(P, X):
    """R = w_R_c, c such that X_i = R^T (P_i - c) (Kabsch on the centred sets, det R = +1)."""
    pm, xm = P.mean(axis=0), X.mean(axis=0)
    H = (X - xm).T @ (P - pm)            # maps camera-frame vectors to world vectors
    U, _, Vt = np.linalg.svd(H)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T                   # w_R_c: P_i - pm = R (X_i - xm)
    return R, pm - R @ xm


def nearest_solution(solutions, c):
    """Index of the P3P solution whose camera centre is nearest to c (docs/paper-map.md Sec. IV: which of
    the poses with the desired image a run ended at)."""
    d = [np.linalg.norm(cc - c) for _, cc in solutions]
    return int(np.argmin(d)) if d else -1
