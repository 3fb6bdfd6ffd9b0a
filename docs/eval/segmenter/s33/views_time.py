"""Session 33: what the second pass's three views cost. Median ms (after a warm-up) of the network on a batch of
one and of three 96 px inputs, and of ``Segmenter.segment`` on a 640 x 480 held-out frame with one view and with
three (``ROI_MARGIN_OFFSETS``), at 2 threads and at 1.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s33/views_time.py [PRODUCTS...]
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import ROI_MARGIN_OFFSETS, Segmenter
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.tools.bench_segmenter import median_ms


def time_product(name: str) -> None:
    net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
    rgb, _ = heldout_set(load_product(name), 8, 2024)
    S = net.cfg.input_px
    one, three = Segmenter(net, margin_offsets=(0.0,)), Segmenter(net, margin_offsets=ROI_MARGIN_OFFSETS)
    x1 = np.ascontiguousarray(rgb[:1, :S, :S])
    x3 = np.ascontiguousarray(rgb[:3, :S, :S])
    for threads in (2, 1):
        torch.set_num_threads(threads)
        t = [median_ms(lambda: one.batch_probs(x1), 30), median_ms(lambda: one.batch_probs(x3), 30),
             np.mean([median_ms(lambda f=f: one.segment(f), 5) for f in rgb]),
             np.mean([median_ms(lambda f=f: three.segment(f), 5) for f in rgb])]
        print(f"{name:<9} {threads} threads: network batch 1 {t[0]:.1f} ms, batch 3 {t[1]:.1f} ms ({t[1] / t[0]:.2f}x); "
              f"frame, one view {t[2]:.1f} ms, three views {t[3]:.1f} ms ({t[3] / t[2]:.2f}x)", flush=True)


def main() -> None:
    for name in sys.argv[1:] or SHIPPED:
        time_product(name)


if __name__ == "__main__":
    main()
