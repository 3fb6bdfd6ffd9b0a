"""Session 39 probe: which pass gains from the mirror (each view averaged with its mirror image)?

``Segmenter(mirror=...)`` mirrors both passes. Here the first pass (which only finds the product: its labels
give the box around which the second pass looks) and the second pass are mirrored separately, by patching
``Segmenter.first_pass`` and ``Segmenter._around``, on all four products: for the sandwich and rice ball, whose
mirror swaps their left and right faces, only the box of the first pass could gain.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s39/mirror_passes.py SEED [PRODUCTS...] [--weights-dir DIR]
"""

from __future__ import annotations

import sys

import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR, weights_path
from c2f_pose_ros.models.segnet import Segmenter
from c2f_pose_ros.models.segnet_training import evaluate_segmenter, heldout_set, load_segmenter
from c2f_pose_ros.products import SHIPPED, load_product

FIRST, AROUND = Segmenter.first_pass, Segmenter._around


def mirrored(method, on: bool):
    def run(self, *args):
        before, self.mirror = self.mirror, on
        try:
            return method(self, *args)
        finally:
            self.mirror = before
    return run


def main() -> None:
    torch.set_num_threads(1)
    args = sys.argv[1:]
    wdir = WEIGHTS_DIR
    if "--weights-dir" in args:
        i = args.index("--weights-dir")
        wdir, args = args[i + 1], args[:i] + args[i + 2:]
    seed, names = int(args[0]), args[1:] or list(SHIPPED)
    for name in names:
        product = load_product(name)
        net = load_segmenter(weights_path(name, "segnet", wdir))
        rgb, gt = heldout_set(product, 64, seed)
        row = []
        for first, second in ((False, False), (True, False), (False, True), (True, True)):
            Segmenter.first_pass, Segmenter._around = mirrored(FIRST, first), mirrored(AROUND, second)
            r = evaluate_segmenter(net, product, rgb, gt, mirror=False)
            row.append(f"{r['mean_surface_iou']:.3f} ({r['silhouette_iou']:.3f})")
        Segmenter.first_pass, Segmenter._around = FIRST, AROUND
        print(f"{name:<9} seed {seed}: none {row[0]}  first pass {row[1]}  second pass {row[2]}  both {row[3]}", flush=True)


if __name__ == "__main__":
    main()
