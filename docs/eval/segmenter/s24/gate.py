"""python gate.py CSV [CSV ...]: per c2f_evaluate per-frame CSV (with its ``iou`` column), what the pose node
publishes at several silhouette gates (min_silhouette_iou) on top of the confidence gate: count, > 30 deg
among them, mean per-axis errors, and the right estimates (< 10 deg, < 10 mm) each gate turns away."""
import csv
import sys

AXES = ["rx_deg", "ry_deg", "rz_deg", "tx_mm", "ty_mm", "tz_mm"]
GATES = (0.0, 0.7, 0.75, 0.8, 0.85)

for path in sys.argv[1:]:
    rows = list(csv.DictReader(open(path)))
    # Published without a silhouette gate: not flagged, or flagged by the estimator's silhouette gate alone.
    base = [r for r in rows if r["failed"] != "True" or r["reason"].startswith("silhouette IoU")]
    print(path)
    for g in GATES:
        sel = [r for r in base if float(r["iou"]) >= g]
        right_lost = sum(float(r["iou"]) < g and float(r["rot_deg"]) < 10 and max(float(r[a]) for a in AXES[3:]) < 10 for r in base)
        off = sum(float(r["rot_deg"]) > 30 for r in sel)
        means = " / ".join(f"{sum(float(r[a]) for r in sel) / max(len(sel), 1):.2f}" for a in AXES)
        print(f"  gate {g:.2f}: {len(sel):2d} of {len(rows)} published, {off} > 30 deg, right ones turned away {right_lost}; {means}")
