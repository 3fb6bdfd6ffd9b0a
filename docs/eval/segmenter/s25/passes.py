"""Mean surface IoU of the shipped segmenters with 1, 2 and 3 passes around the product at most
(``Segmenter(roi_passes=k)``), and with one pass around the true box (a perfect detector).

    PYTHONPATH=. python docs/eval/segmenter/s25/passes.py [FRAMES] [SEED ...]   # default 48 frames, seeds 2024 and 7
"""

import sys

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.models.segnet import Segmenter, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter, surface_iou
from c2f_pose_ros.products import SHIPPED, load_product

torch.set_num_threads(1)
frames = int(sys.argv[1]) if len(sys.argv) > 1 else 48
seeds = [int(s) for s in sys.argv[2:]] or [2024, 7]
print(f"{frames} held-out frames per product and seed; mean surface IoU")
print(f"{'seed':>5} {'product':<10} {'1 pass':>7} {'2':>7} {'3':>7} {'true box':>9}")
for seed in seeds:
    for name in SHIPPED:
        p = load_product(name)
        net = load_segmenter(weights_path(name, "segnet"))
        rgb, gt = heldout_set(p, frames, seed)
        row = []
        for k in (1, 2, 3):
            seg = Segmenter(net, roi_passes=k)
            row.append(surface_iou(np.stack([seg.segment(x) for x in rgb]), gt, p.num_classes))
        one = Segmenter(net, roi_passes=1)
        boxed = np.stack([one.segment(x, roi=product_box(g > 0)) if (g > 0).any() else np.zeros_like(g) for x, g in zip(rgb, gt)])
        row.append(surface_iou(boxed, gt, p.num_classes))
        print(f"{seed:>5} {name:<10} " + " ".join(f"{v:>7.3f}" for v in row[:3]) + f" {row[3]:>9.3f}", flush=True)
