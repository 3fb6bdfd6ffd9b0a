"""Image-to-pose latency and the tracking pose rate through the real nodes (``c2f_bench_nodes``).

Per product, records a drifting sequence at the camera's full size (``c2f_record_bag``: the
product's own design in held-out scenes) into a temporary bag and replays it through
frame_replay -> segmentation_node -> pose_node, all real processes on one ROS domain (what
``c2f_demo`` runs, without the grasp):

* **continuous**, replayed slower than the estimator (``--rate-hz``), so every frame is estimated:
  the image-to-pose latency (median, p95) next to its parts, the segmentation (image to mask, through
  DDS) and the estimator's own time (from /diagnostics); what is left is transport and pairing.
* **tracking**, replayed at camera rate (``--tracking-rate-hz``): poses published per second after
  the first (a full estimate from nothing), the tracking update's own time, and how many frames
  pose_node answered (published or rejected): the others were dropped to stay on the newest.

Both also print the median rotation (deg) and translation (mm) error of the published poses.

Example: ``c2f_bench_nodes --products sandwich lunchbox --frames 12``
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

from c2f_pose_ros.products import SHIPPED

HEADER = (f"{'product':10s} {'mode':10s} {'frames':>6s} {'answered':>8s} {'poses':>5s} {'latency med':>11s} {'p95':>6s} {'seg med':>7s} "
          f"{'est. med':>8s} {'overhead':>8s} {'poses/s':>7s} {'rot med':>7s} {'mm med':>6s}")


def _median(rows: list[dict], key: str) -> float:
    v = [r[key] for r in rows if key in r and r["published"]]
    return float(np.median(v)) if v else float("nan")


def summary_row(product: str, mode: str, rows: list[dict]) -> dict:
    """The figures of one replay: latency median / p95, segmentation and estimator medians, overhead, pose rate."""
    pub = [r for r in rows if r["published"]]
    lat = [r["latency_s"] for r in pub if "latency_s" in r]
    arrivals = sorted(r["arrival_s"] for r in pub)
    out = {"product": product, "mode": mode, "frames": len(rows), "answered": sum(1 for r in rows if "rot_deg" in r), "poses": len(pub),
           "latency_med": float(np.median(lat)) if lat else float("nan"),
           "latency_p95": float(np.percentile(lat, 95)) if lat else float("nan"),
           "seg_med": _median(rows, "seg_s"), "est_med": _median(rows, "estimator_s"),
           # after the first pose (a full estimate from nothing): the steady rate
           "rate_hz": (len(arrivals) - 2) / (arrivals[-1] - arrivals[1]) if mode == "tracking" and len(arrivals) > 3 else float("nan")}
    # (in tracking a busy node's latency counts from its previous pose, so the parts do not add up)
    out["overhead"] = out["latency_med"] - out["seg_med"] - out["est_med"] if mode == "continuous" else float("nan")
    out["rot_med"], out["trans_med"] = _median(rows, "rot_deg"), _median(rows, "trans_mm")
    return out


def format_row(s: dict) -> str:
    from c2f_pose_ros.tools.demo import format_cell

    def f(k, fmt):
        return format_cell(s[k], fmt)

    return (f"{s['product']:10s} {s['mode']:10s} {s['frames']:6d} {s['answered']:8d} {s['poses']:5d} {f('latency_med', '10.3f')}s {f('latency_p95', '5.2f')}s "
            f"{f('seg_med', '6.3f')}s {f('est_med', '7.3f')}s {f('overhead', '+7.3f')}s {f('rate_hz', '7.1f')} {f('rot_med', '7.2f')} {f('trans_med', '6.1f')}")


def main(argv=None) -> int:
    from c2f_pose_ros.tools.demo import run_bag
    from c2f_pose_ros.tools.record_bag import d435_mode, record

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--products", nargs="+", default=list(SHIPPED))
    ap.add_argument("--frames", type=int, default=12, help="frames per product in continuous mode")
    ap.add_argument("--rate-hz", type=float, default=0.4, help="continuous replay rate (slower than the estimator)")
    ap.add_argument("--tracking-frames", type=int, default=90)
    ap.add_argument("--tracking-rate-hz", type=float, default=15.0, help="tracking replay rate (a camera's)")
    ap.add_argument("--camera", default="640x480", help="WxH of a RealSense D435 colour mode")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--domain-id", type=int, default=78)
    ap.add_argument("--out", type=Path, default=None, help="also write the table here")
    args = ap.parse_args(argv)
    camera = d435_mode(args.camera)
    results = []
    print(HEADER, flush=True)
    with tempfile.TemporaryDirectory(prefix="c2f_bench_nodes_") as tmp:
        for name in args.products:
            for mode, frames, rate in (("continuous", args.frames, args.rate_hz), ("tracking", args.tracking_frames, args.tracking_rate_hz)):
                bag = Path(tmp) / f"{name}_{mode}"
                record(bag, [name], frames, camera, rate_hz=rate, seed=args.seed)
                rows = run_bag(bag, Path(tmp) / "report", masks="segmenter", mode=mode, domain=args.domain_id,
                               timeout_s=frames / rate + 90, log=lambda m: None, rate_hz=rate, grasp=False)
                results.append(summary_row(name, mode, rows))
                print(format_row(results[-1]), flush=True)
    lines = [f"c2f_bench_nodes: {args.camera} frames, continuous at {args.rate_hz} Hz, tracking at {args.tracking_rate_hz} Hz; "
             "latency = image arrival to pose arrival at a listener; overhead = latency - segmentation - estimator (medians)",
             HEADER, *map(format_row, results)]
    if args.out is not None:
        args.out.write_text("\n".join(lines) + "\n")
    return 0 if all(r["poses"] > 0 for r in results) else 1


if __name__ == "__main__":
    raise SystemExit(main())
