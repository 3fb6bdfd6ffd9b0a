"""Where a segmenter's error is: both passes, the second pass given the true box, and the training appearance.

    PYTHONPATH=. python docs/eval/segmenter/s20/diagnose.py WEIGHTS.pt [FRAMES]

Prints mean surface IoU / silhouette IoU over FRAMES (default 64) held-out 640x480 frames
(c2f_bench_segmenter's set: backgrounds, lights, distractor textures training never uses) for
(1) both passes, (2) the second pass around the product's true box (a perfect first pass), and
the same two on frames of the training appearance (does the network fit what it trains on?).
"""

import os
import sys

import numpy as np
import torch

from c2f_pose_ros.models.segnet import Segmenter, product_box
from c2f_pose_ros.models.segnet_training import default_camera, heldout_set, load_segmenter, render_frames, silhouette_iou, surface_iou
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig

torch.set_num_threads(int(os.environ.get("THREADS", "1")))
net = load_segmenter(sys.argv[1])
n = int(sys.argv[2]) if len(sys.argv) > 2 else 64
product = load_product(net.cfg.product)
seg = Segmenter(net)
sets = {"held-out": heldout_set(product, n),
        "training": render_frames(product, default_camera(), n, np.random.default_rng(778), RGBConfig.training(look_prob=1.0))}
for name, (rgb, lab) in sets.items():
    both = np.stack([seg.segment(x) for x in rgb])
    boxed = np.stack([seg.segment(x, roi=product_box(y > 0)) if (y > 0).any() else np.zeros_like(y) for x, y in zip(rgb, lab)])
    first = np.stack([seg.segment(x, refine=False) for x in rgb])
    print(f"{net.cfg.product} {name:8s} both passes {surface_iou(both, lab, product.num_classes):.3f} / {silhouette_iou(both, lab):.3f}   "
          f"true box {surface_iou(boxed, lab, product.num_classes):.3f} / {silhouette_iou(boxed, lab):.3f}   "
          f"first pass {surface_iou(first, lab, product.num_classes):.3f} / {silhouette_iou(first, lab):.3f}", flush=True)
