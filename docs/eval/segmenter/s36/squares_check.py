"""Session 36: the first pass through 1 against 3 squares on more held-out sets (the shipped weights, both passes).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/squares_check.py FRAMES SEED [SEED ...]
"""

import sys

import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet_training import evaluate_segmenter, heldout_set, load_segmenter
from c2f_pose_ros.products import SHIPPED, load_product

torch.set_num_threads(1)
frames = int(sys.argv[1])
for seed in map(int, sys.argv[2:]):
    for name in SHIPPED:
        p = load_product(name)
        net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
        rgb, gt = heldout_set(p, frames, seed)
        r = [evaluate_segmenter(net, p, rgb, gt, first_pass_squares=n)["mean_surface_iou"] for n in (1, 3)]
        print(f"seed {seed} {name:<9} 1 square {r[0]:.3f}   3 squares {r[1]:.3f}   {r[1] - r[0]:+.3f}", flush=True)
