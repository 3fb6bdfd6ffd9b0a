"""python gate_margin.py A.csv,B.csv,... [C.csv,...]: per comma-separated group of c2f_evaluate per-frame CSVs,
the silhouette IoU of the estimates that pass the confidence gate, split into right ones (< 10 deg and
< 10 mm on every axis) and wrong ones (> 15 deg or > 25 mm in depth): how many of each a silhouette gate
at 0.75 and at 0.80 keeps."""
import csv
import sys

import numpy as np

for group in sys.argv[1:]:
    rows = [r for p in group.split(",") for r in csv.DictReader(open(p))
            if r["failed"] != "True" or r["reason"].startswith("silhouette IoU")]
    right = np.array([float(r["iou"]) for r in rows
                      if float(r["rot_deg"]) < 10 and max(float(r[a]) for a in ("tx_mm", "ty_mm", "tz_mm")) < 10])
    wrong = np.array([float(r["iou"]) for r in rows if float(r["rot_deg"]) > 15 or float(r["tz_mm"]) > 25])
    print(f"{len(group.split(','))} sets: right {len(right)} (below 0.75: {(right < 0.75).sum()}, in 0.75-0.80: "
          f"{((right >= 0.75) & (right < 0.8)).sum()}), wrong {len(wrong)} (below 0.75: {(wrong < 0.75).sum()}, "
          f"in 0.75-0.80: {((wrong >= 0.75) & (wrong < 0.8)).sum()}, 0.80 and up: {(wrong >= 0.8).sum()})")
