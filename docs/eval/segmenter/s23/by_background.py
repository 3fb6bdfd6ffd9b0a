"""A segmenter's held-out scores per held-out background style (tray, clutter), old against new weights.

    PYTHONPATH=. python docs/eval/segmenter/s23/by_background.py PRODUCT WEIGHTS.pt [WEIGHTS.pt ...] [--frames N]

For each background style training never uses, N (default 48) held-out 640x480 frames of that
style alone (lights, distractor textures and the product's design as in c2f_bench_segmenter,
seed 2024): mean surface IoU and silhouette IoU of both passes, per weights file.
"""

import argparse
import os

import numpy as np
import torch

from c2f_pose_ros.models.segnet import Segmenter
from c2f_pose_ros.models.segnet_training import default_camera, load_segmenter, render_frames, silhouette_iou, surface_iou
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.rgb import RGBConfig
from c2f_pose_ros.rendering.textures import BACKGROUND_SPLIT

ap = argparse.ArgumentParser()
ap.add_argument("product")
ap.add_argument("weights", nargs="+")
ap.add_argument("--frames", type=int, default=48)
args = ap.parse_args()
torch.set_num_threads(int(os.environ.get("THREADS", "2")))
product = load_product(args.product)
sets = {style: render_frames(product, default_camera(), args.frames, np.random.default_rng(2024),
                             RGBConfig.heldout(look_prob=1.0, background_styles=(style,)))
        for style in BACKGROUND_SPLIT["heldout"]}
for path in args.weights:
    seg = Segmenter(load_segmenter(path))
    row = []
    for style, (rgb, lab) in sets.items():
        pred = np.stack([seg.segment(x) for x in rgb])
        row.append(f"{style} {surface_iou(pred, lab, product.num_classes):.3f} / {silhouette_iou(pred, lab):.3f}")
    print(f"{args.product} {path}: " + "   ".join(row), flush=True)
