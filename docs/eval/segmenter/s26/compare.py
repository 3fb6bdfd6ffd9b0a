"""python compare.py OLD.csv NEW.csv: two c2f_evaluate per-frame CSVs of one test set, frame by frame.

Prints the frames either publishes (confidence gate, then pose_node's silhouette gate at GATE = 0.75, or
argv[3]) where either is off by more than 10 deg or 10 mm, then the published count and the mean and
median tz error of each."""
import csv
import statistics
import sys

GATE = float(sys.argv[3]) if len(sys.argv) > 3 else 0.75


def load(path):
    return {int(r["frame"]): r for r in csv.DictReader(open(path))}


def published(r):
    return (r["failed"] != "True" or r["reason"].startswith("silhouette IoU")) and float(r["iou"]) >= GATE


def line(r):
    return (f"{'P' if published(r) else '-'} rot {float(r['rot_deg']):6.1f} tz {float(r['tz_mm']):6.1f} "
            f"conf {float(r['confidence']):.2f} iou {float(r['iou']):.2f}")


old, new = load(sys.argv[1]), load(sys.argv[2])
for i in sorted(old):
    a, b = old[i], new[i]
    off = any(float(r["tz_mm"]) > 10 or float(r["rot_deg"]) > 10 for r in (a, b))
    if (published(a) or published(b)) and off:
        print(i, line(a), "|", line(b))
for name, rows in (("old", old), ("new", new)):
    tz = [float(r["tz_mm"]) for r in rows.values() if published(r)]
    print(f"{name}: {len(tz)} published, tz mean {statistics.mean(tz):.2f} median {statistics.median(tz):.2f} mm")
