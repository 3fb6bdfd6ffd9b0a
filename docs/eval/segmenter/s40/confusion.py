"""Session 40 probe: where each class's pixels go (confusion matrix of the shipped segmenter, both passes).

Rows: the true class; columns: the predicted one; each row's share of that class's true pixels (background
included), on the benchmark's held-out frames.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s40/confusion.py PRODUCT [FRAMES] [SEED] [WEIGHTS_DIR] [--no-turns]

(``confusion_*_2024.txt`` ran before the turns existed: what ``--no-turns`` gives.)
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR, weights_path
from c2f_pose_ros.models.segnet import Segmenter, product_views
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter
from c2f_pose_ros.products import load_product


def main() -> None:
    torch.set_num_threads(1)
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    name = args[0]
    frames = int(args[1]) if len(args) > 1 else 64
    seed = int(args[2]) if len(args) > 2 else 2024
    wdir = args[3] if len(args) > 3 else WEIGHTS_DIR
    product = load_product(name)
    net = load_segmenter(weights_path(name, "segnet", wdir))
    rgb, gt = heldout_set(product, frames, seed)
    seg = Segmenter(net, **product_views(product, turns="--no-turns" not in sys.argv))
    pred = np.stack([seg.segment(x) for x in rgb])
    n = product.num_classes
    cm = np.bincount(gt.reshape(-1).astype(np.int64) * n + pred.reshape(-1), minlength=n * n).reshape(n, n)
    names = ["bg"] + list(product.class_names[1:])
    print(f"{name} seed {seed}, {frames} frames: rows true, columns predicted, share of the true class's pixels")
    print(f"{'':<12}" + "".join(f"{c:>10}" for c in names) + f"{'pixels':>10}")
    for i in range(n):
        row = cm[i] / max(cm[i].sum(), 1)
        print(f"{names[i]:<12}" + "".join(f"{v:10.3f}" for v in row) + f"{cm[i].sum():10d}")


if __name__ == "__main__":
    main()
