"""python published.py CSV: a c2f_evaluate per-frame CSV's mean per-axis errors over all estimates and over those not
flagged failed (what a pose node publishes), with the flagged frames listed."""
import csv
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
axes = ["rx_deg", "ry_deg", "rz_deg", "tx_mm", "ty_mm", "tz_mm"]
for name, sel in (("all", rows), ("published", [r for r in rows if r["failed"] != "True"])):
    off = sum(float(r["rot_deg"]) > 30 for r in sel)
    print(f"{name}: {len(sel)} estimates, {off} > 30 deg; " + " / ".join(f"{sum(float(r[a]) for r in sel) / len(sel):.2f}" for a in axes))
print("flagged:", ", ".join(f"frame {r['frame']} ({float(r['rot_deg']):.1f} deg)" for r in rows if r["failed"] == "True"))
