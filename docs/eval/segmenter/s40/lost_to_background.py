"""Session 40 probe: how much of a product's left and right faces the segmenter gives to the background, frame by frame.

Per class (left, right): the frames it shows in, its true pixels, those labelled background, the mean brightness of
its pixels, and the eight frames that lose most. Both passes, the benchmark's held-out frames.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s40/lost_to_background.py PRODUCT [SEED] [--no-turns]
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
    name, seed = args[0], int(args[1]) if len(args) > 1 else 2024
    product = load_product(name)
    seg = Segmenter(load_segmenter(weights_path(name, "segnet", WEIGHTS_DIR)), **product_views(product, turns="--no-turns" not in sys.argv))
    rgb, gt = heldout_set(product, 64, seed)
    pred = [seg.segment(x) for x in rgb]
    print(f"{name} seed {seed}, 64 frames, turns {seg.turns}, mirror {seg.mirror}")
    for cname in ("left", "right"):
        c = product.class_names.index(cname)
        rows = [(f, int(m.sum()), int((pred[f][m] == 0).sum()), float(rgb[f][m].mean())) for f in range(64) if (m := gt[f] == c).any()]
        print(f"{cname}: {len(rows)} frames, {sum(r[1] for r in rows)} px, {sum(r[2] for r in rows)} labelled background, "
              f"mean brightness {np.mean([r[3] for r in rows]):.0f}")
        for f, px, lost, bright in sorted(rows, key=lambda r: -r[2])[:8]:
            print(f"   frame {f:2d}: {px:6d} px, {lost:6d} to background, brightness {bright:.0f}")


if __name__ == "__main__":
    main()
