"""python table.py GATE LABEL=A.csv [LABEL=B.csv ...]: markdown rows of what pose_node publishes from c2f_evaluate
per-frame CSVs (the confidence gate, then the silhouette gate at GATE): count, > 30 deg among them, mean
Rx / Ry / Rz deg, tx / ty / tz mm, and the median tz."""
import csv
import statistics
import sys

AXES = ["rx_deg", "ry_deg", "rz_deg", "tx_mm", "ty_mm", "tz_mm"]
gate = float(sys.argv[1])
for arg in sys.argv[2:]:
    label, path = arg.split("=", 1)
    rows = list(csv.DictReader(open(path)))
    sel = [r for r in rows if (r["failed"] != "True" or r["reason"].startswith("silhouette IoU")) and float(r["iou"]) >= gate]
    m = [statistics.mean(float(r[a]) for r in sel) for a in AXES]
    off = sum(float(r["rot_deg"]) > 30 for r in sel)
    tz_med = statistics.median(float(r["tz_mm"]) for r in sel)
    print(f"| {label} | {len(sel)} of {len(rows)} | {off} | {m[0]:.2f} / {m[1]:.2f} / {m[2]:.2f}, {m[3]:.2f} / {m[4]:.2f} / {m[5]:.2f} | {tz_med:.2f} |")
