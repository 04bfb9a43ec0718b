"""w_F = 0 against the λ_min active-vision task (the paper's eq. 19) from one start: does the camera cross
the singularity cylinder on its way to the desired pose?"""
import numpy as np
import vsing

points = np.array([[0.10, 0.00, 0.0], [-0.05, 0.08, 0.0], [-0.07, -0.06, 0.0]])
centroid = points.mean(axis=0)
start = vsing.look_at(np.array([[0.30, 0.04, 0.50]]), centroid)[0]      # [cx, cy, cz, qw, qx, qy, qz]
desired = vsing.look_at(np.array([[-0.28, -0.04, 0.50]]), centroid)[0]  # on the other side of the cylinder
base = {"visual": {"weight": 1.0, "gain": 1.0}, "position": {"weight": 1.0, "gain": 1.0, "goal": "desired"},
        "regularization": 1e-4}
tasks = {
    "w_F = 0": dict(base, active_vision={"weight": 0.0, "gain": 0.1, "metric": "lambda_min"}),
    "lambda_min": dict(base, active_vision={"weight": 0.01, "gain": 0.1, "metric": "lambda_min",
                                            "derivative": "full", "normalization": "log_rate"}),
}
for name, controller in tasks.items():
    tr = vsing.simulate(points, start, desired, controller=controller, dt=0.01, duration=15.0)
    s = tr.summary
    print(f"{name:>10}: crossings {s['crossings']}, min |d| {s['min_abs_distance']:.4f} m, "
          f"min sigma_min {tr.sigma_min.min():.3g}, peak |v_classical| {s['peak_v_classical']:.3g}, "
          f"converged {s['converged']}")
