#!/usr/bin/env python3
"""The top view of a scene, shared by the servo, validation and report figures: the view down the
singularity cylinder's axis, where the cylinder is a circle (for a horizontal plane of points: world x-y), so
that a camera path meets the drawn circle exactly where its signed distance to the cylinder changes sign.
Drawing the points' circumcircle in world x-y instead is wrong as soon as their plane is tilted: the
cylinder's section at the camera's height is elsewhere (issue 35).

Usage: top_view.py FILE.json   (a servo scene.json or a validation campaign.json: prints the view's frame)
"""
import json
import os
import sys

import numpy as np


def top_view_frame(cylinder, singular_centres=False):
    """The frame of the top view: the world origin o and unit vectors e1, e2 normal to the view direction (the
    plotted horizontal and vertical axes: a point p is drawn at ((p − o)·e1, (p − o)·e2)) and the labels.
    With a cylinder the view is down its axis a (a pointing up; e1 world x projected normal to a, else world y;
    e2 = a × e1), where the cylinder is the circle of its radius around its centre's projection: a horizontal
    plane gives world x–y exactly, a tilted one the view down the axis. Without (cylinder None: n != 3): world
    x–y. cylinder: the scene's {"center", "axis", "radius"} (scene.json, campaign.json)."""
    o = np.zeros(3)
    if cylinder:
        a = np.asarray(cylinder["axis"], float)
        a = a / np.linalg.norm(a)
        if a[2] < 0:
            a = -a
        if abs(a[0]) < 1e-12 and abs(a[1]) < 1e-12:  # vertical: world x-y, without rounding
            return {"origin": o, "e1": np.eye(3)[0], "e2": np.eye(3)[1], "xlabel": "x (m)", "ylabel": "y (m)",
                    "title": "top view (world x–y; the cylinder's axis is vertical)"}
        ref = np.eye(3)[0] if abs(a[0]) < 0.9 else np.eye(3)[1]
        e1 = ref - a * (a @ ref)
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(a, e1)
        tilt = np.degrees(np.arccos(min(1.0, abs(a[2]))))
        return {"origin": o, "e1": e1, "e2": e2,
                "xlabel": "u (m): world x normal to the axis", "ylabel": "w (m) = axis × u",
                "title": "view down the cylinder's axis (%.1f° from vertical: a circle)" % tilt}
    return {"origin": o, "e1": np.eye(3)[0], "e2": np.eye(3)[1], "xlabel": "x (m)", "ylabel": "y (m)",
            "title": "top view (world x–y)" + (", isolated singular centres" if singular_centres else "")}


def project(frame, p):
    """Plotted coordinates (u, w) of world points p ((3,) or (M, 3)) in a top_view_frame: two arrays (M,)."""
    q = np.atleast_2d(np.asarray(p, float)) - frame["origin"]
    return q @ frame["e1"], q @ frame["e2"]


def cylinder_circle(frame, cylinder, n=721):
    """The cylinder as drawn in the frame: (u, w) of n points of the circle of its radius around its centre's
    projection (closed: the last point is the first)."""
    cu, cw = project(frame, cylinder["center"])
    a = np.linspace(0, 2 * np.pi, n)
    return cu + cylinder["radius"] * np.cos(a), cw + cylinder["radius"] * np.sin(a)


def main(argv):
    if len(argv) != 1:
        sys.stderr.write(__doc__)
        return 2
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
    from vsing_files import InputError, open_input
    try:
        with open_input(argv[0]) as f:
            sc = json.load(f)
    except (InputError, OSError, ValueError) as e:
        sys.stderr.write("top_view.py: %s\n" % e)
        return 1
    fr = top_view_frame(sc.get("cylinder"), bool(sc.get("singular_centres")))
    print("%s\n  horizontal axis: %s, e1 = %s\n  vertical axis: %s, e2 = %s" %
          (fr["title"], fr["xlabel"], np.round(fr["e1"], 12).tolist(), fr["ylabel"], np.round(fr["e2"], 12).tolist()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
