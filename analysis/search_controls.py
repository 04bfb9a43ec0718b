#!/usr/bin/env python3
"""Controls of a search: what the active-vision task adds at every evaluated point. For each evaluation of the
named searches (search.csv), the same controller without the active-vision task has the same position weight;
this script writes a campaign with one such control per distinct position.weight, and after `vsing validate`
has run it, compares every evaluation's rates with its control's.

usage: search_controls.py make SCENARIO SEARCH_CSV OUT_YAML SEARCH...   (the scenario's validate settings, the
                                                                        controls as its controllers)
       search_controls.py compare SEARCH_CSV CONTROL_DIR SEARCH...       (CONTROL_DIR: vsing validate's output)
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # vsing_files beside this script
from vsing_files import open_input, write_atomic  # noqa: E402


def evaluations(path, names):
    with open_input(path, newline="") as f:
        return [r for r in csv.DictReader(f) if r["search"] in names]


def make(scenario, search_csv, out, names):
    ws = sorted(set(r["position.weight"] for r in evaluations(search_csv, names)), key=float)
    with open_input(scenario) as f:
        text = f.read()
    head = text[:text.index("  controllers:")]
    lines = [head, "  controllers:\n"]
    for i, w in enumerate(ws):
        lines.append("    - name: control%d  # position.weight %s, no active-vision task\n      controller:\n"
                     "        visual: {weight: 1.0, gain: 1.0}\n        position: {weight: %s, gain: 1.0, goal: desired}\n"
                     "        regularization: 1.0e-4\n" % (i, w, w))
    write_atomic(out, "".join(lines))
    write_atomic(out + ".weights.json", json.dumps(ws))
    print("%s: %d controls" % (out, len(ws)))


def compare(search_csv, control_dir, names):
    with open_input(os.path.join(control_dir, "aggregate.json")) as f:
        agg = json.load(f)
    with open_input(os.path.join(control_dir, "campaign.json")) as f:
        camp_yaml = json.load(f)
    ws = {}
    for c in camp_yaml["controllers"]:
        ws[c["name"]] = c["config"]["position"]["weight"]
    ctl = {}
    for c in agg["controllers"]:
        ctl[float(ws[c["name"]])] = (c["success_rate"]["value"], c["avoidance_rate"]["value"])
    for name in names:
        rows = [r for r in evaluations(search_csv, [name])]
        gains = []
        for r in rows:
            s0, a0 = ctl[float(r["position.weight"])]
            gains.append((float(r["avoidance"]) - a0, float(r["success"]), float(r["avoidance"]), a0, r))
        better = [g for g in gains if g[0] > 0]
        converging = [g for g in better if g[1] >= 0.95]
        top = max(converging, key=lambda g: g[0]) if converging else None
        print("%s: %d evaluations; the task raises avoidance over its control at %d, of which %d converge in >= 95 %%%s"
              % (name, len(rows), len(better), len(converging),
                 "" if top is None else "; the largest such gain: %+.0f starts (avoidance %.2f vs %.2f, success %.2f)"
                 % (100 * top[0], top[2], top[3], top[1])))


def main(argv):
    if len(argv) >= 5 and argv[0] == "make":
        make(argv[1], argv[2], argv[3], argv[4:])
        return 0
    if len(argv) >= 4 and argv[0] == "compare":
        compare(argv[1], argv[2], argv[3:])
        return 0
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
