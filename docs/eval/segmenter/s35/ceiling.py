"""Session 35: the resolution ceiling: the true labels seen through an N px square around the true box (area-averaged
one-hot, as a perfect network's probabilities would be) and resampled back bilinearly -> surface IoU.

    PYTHONPATH=. python docs/eval/segmenter/s35/ceiling.py PRODUCT [FRAMES]
"""

import sys

import numpy as np

from c2f_pose_ros.models.segnet import SegmenterInput, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, surface_iou
from c2f_pose_ros.products import load_product

prod = load_product(sys.argv[1])
n = int(sys.argv[2]) if len(sys.argv) > 2 else 32
rgb, lab = heldout_set(prod, n, seed=2024)
C = prod.num_classes
for px in (64, 96, 128, 160):
    out = []
    for y in lab:
        box = product_box(y > 0)
        pred = np.zeros_like(y)
        if box is not None:
            inp = SegmenterInput.around_roi(box, px, margin=0.2)
            onehot = np.eye(C, dtype=np.float32)[y]
            sq = np.stack([inp.crop(np.ascontiguousarray(onehot[..., c])) for c in range(C)], -1)
            (rows, cols), p = inp.uncrop_probs(sq, y.shape[1], y.shape[0])
            pred[rows, cols] = p.argmax(-1)
        out.append(pred)
    print(prod.name, px, round(surface_iou(np.stack(out), lab, C), 4), flush=True)
