"""Session 36: held-out surface IoU (both passes, the shipped first pass of three squares) of two segmenter weights
files of one product on the same sets.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/compare_weights.py PRODUCT A.pt B.pt FRAMES SEED [SEED ...]
"""

import sys

import torch

from c2f_pose_ros.models.segnet_training import evaluate_segmenter, heldout_set, load_segmenter
from c2f_pose_ros.products import load_product

torch.set_num_threads(1)
name, a, b, frames = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
p = load_product(name)
nets = [load_segmenter(a), load_segmenter(b)]
for seed in map(int, sys.argv[5:]):
    rgb, gt = heldout_set(p, frames, seed)
    r = [evaluate_segmenter(n, p, rgb, gt) for n in nets]
    print(f"{name} seed {seed}: A {r[0]['mean_surface_iou']:.3f} (silhouette {r[0]['silhouette_iou']:.3f})   "
          f"B {r[1]['mean_surface_iou']:.3f} (silhouette {r[1]['silhouette_iou']:.3f})   {r[1]['mean_surface_iou'] - r[0]['mean_surface_iou']:+.3f}", flush=True)
