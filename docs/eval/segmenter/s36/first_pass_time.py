"""Session 36: what the first pass through three squares costs against the centred one, in one process.

The two settings alternate frame by frame on the same held-out 640 x 480 frames (so load on the machine falls on
both alike); median of each over the frames and repeats, the first pass alone and the whole frame (both passes).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/first_pass_time.py [PRODUCT] [THREADS] [REPEATS]
"""

from __future__ import annotations

import sys
import time

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter
from c2f_pose_ros.products import load_product


def main() -> None:
    name = sys.argv[1] if len(sys.argv) > 1 else "sandwich"
    threads = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    torch.set_num_threads(threads)
    net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
    rgb, _ = heldout_set(load_product(name), 16, 2024)
    segs = {n: Segmenter(net, first_pass_squares=n) for n in (1, 3)}
    times = {(n, part): [] for n in segs for part in ("first", "frame")}
    for s in segs.values():  # warm up
        s.segment(rgb[0])
    for _ in range(repeats):
        for x in rgb:
            for n, s in segs.items():
                t0 = time.perf_counter()
                s.first_pass(x)
                t1 = time.perf_counter()
                s.segment(x)
                t2 = time.perf_counter()
                times[n, "first"].append(t1 - t0)
                times[n, "frame"].append(t2 - t1)
    med = {k: 1000 * float(np.median(v)) for k, v in times.items()}
    print(f"{name}, {threads} thread(s), {len(rgb)} frames x {repeats}, median ms")
    for part in ("first", "frame"):
        print(f"  {part:<6} 1 square {med[1, part]:6.1f}   3 squares {med[3, part]:6.1f}   ratio {med[3, part] / med[1, part]:.2f}")


if __name__ == "__main__":
    main()
