"""Session 39 probe: does averaging each view with its mirror image (test-time flip) raise the held-out IoU?

Every shipped product is mirror-symmetric in its own frame (x -> -x), so the horizontally flipped image of
a product is an image of the same product in another pose, with its left and right faces swapped (sandwich
and rice ball: classes 4 <-> 5; cup soup and lunchbox: every class maps to itself). The probe patches
``Segmenter.batch_probs`` to run each batch and its flip and average the probabilities (the flip's flipped
back, its channels permuted), and scores the benchmark's frames both ways.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s39/mirror_probe.py PRODUCT [FRAMES] [SEED] [WEIGHTS_DIR [noswap]]

``noswap``: keep every class (the prisms' left and right faces carry different designs, so their textures
say which is which, and the mirror keeps the texture).
"""

from __future__ import annotations

import sys
import time

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR, weights_path
from c2f_pose_ros.models.segnet import Segmenter
from c2f_pose_ros.models.segnet_training import evaluate_segmenter, heldout_set, load_segmenter
from c2f_pose_ros.products import load_product

SWAP = {"sandwich": {4: 5, 5: 4}, "riceball": {4: 5, 5: 4}, "cupsoup": {}, "lunchbox": {}}


def main() -> None:
    torch.set_num_threads(1)
    name = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 2024
    wdir = sys.argv[4] if len(sys.argv) > 4 else WEIGHTS_DIR
    swap = SWAP[name] if len(sys.argv) <= 5 or sys.argv[5] != "noswap" else {}
    product = load_product(name)
    net = load_segmenter(weights_path(name, "segnet", wdir))
    rgb, gt = heldout_set(product, frames, seed)
    C = product.num_classes
    perm = np.arange(C)
    for a, b in swap.items():
        perm[a] = b
    plain = Segmenter.batch_probs

    def mirrored(self, squares: np.ndarray) -> np.ndarray:
        both = plain(self, np.concatenate([squares, squares[:, :, ::-1]]))
        B = len(squares)
        return 0.5 * (both[:B] + both[B:, :, ::-1][..., perm])

    t0 = time.perf_counter()
    base = evaluate_segmenter(net, product, rgb, gt, mirror=False)
    t1 = time.perf_counter()
    Segmenter.batch_probs = mirrored
    flip = evaluate_segmenter(net, product, rgb, gt, mirror=False)
    t2 = time.perf_counter()
    Segmenter.batch_probs = plain
    print(f"{name} seed {seed} {frames} frames, classes swapped {swap}: surface IoU {base['mean_surface_iou']:.3f} -> {flip['mean_surface_iou']:.3f} with the mirror"
          f" (silhouette {base['silhouette_iou']:.3f} -> {flip['silhouette_iou']:.3f}); {t1 - t0:.0f} s -> {t2 - t1:.0f} s, 1 thread")
    for k in base["per_class"]:
        b, f = base["per_class"][k], flip["per_class"][k]
        if b is not None:
            print(f"  {k:<12} {b:.3f} -> {f:.3f}")


if __name__ == "__main__":
    main()
