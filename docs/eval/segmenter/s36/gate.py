"""Session 36: what a per-product silhouette bar would turn away, from c2f_evaluate's case (c) CSVs.

Published estimates (not flagged at the running bar) whose fit silhouette IoU is below each candidate bar,
counted as right (within 10 deg and 10 mm) or wrong (over 15 deg or 25 mm), and the published mean depth error
that would be left, per set.

    python docs/eval/segmenter/s36/gate.py DIR [PRODUCTS...]      (DIR holds c_seed{S}_{P}/P_segmenter_ours.csv)
"""

from __future__ import annotations

import csv
import statistics
import sys
from pathlib import Path

SEEDS = (2024, 7, 99, 11, 13)
BARS = (0.80, 0.84, 0.86, 0.88, 0.90, 0.92)


def rows(path: Path) -> list[dict]:
    return list(csv.DictReader(open(path)))


def main() -> None:
    root = Path(sys.argv[1])
    products = sys.argv[2:] or ["riceball", "sandwich", "cupsoup", "lunchbox"]
    for p in products:
        print(f"{p}: turned away right / wrong (of published); mean tz mm left per seed {SEEDS}")
        sets = {s: rows(root / f"c_seed{s}_{p}" / f"{p}_segmenter_ours.csv") for s in SEEDS if (root / f"c_seed{s}_{p}").is_dir()}
        for bar in BARS:
            cells, tz = [], []
            for s, rs in sets.items():
                pub = [r for r in rs if r["failed"] != "True"]
                low = [r for r in pub if float(r["iou"]) < bar]
                t = lambda r: (float(r["tx_mm"]) ** 2 + float(r["ty_mm"]) ** 2 + float(r["tz_mm"]) ** 2) ** 0.5
                right = sum(float(r["rot_deg"]) <= 10 and t(r) <= 10 for r in low)
                wrong = sum(float(r["rot_deg"]) > 15 or t(r) > 25 for r in low)
                left = [r for r in pub if float(r["iou"]) >= bar]
                cells.append(f"{right}r/{wrong}w of {len(pub)}")
                tz.append(f"{statistics.mean(float(r['tz_mm']) for r in left):.2f}" if left else "-")
            print(f"  {bar:.2f}: " + "  ".join(cells) + "   tz " + " / ".join(tz))


if __name__ == "__main__":
    main()
