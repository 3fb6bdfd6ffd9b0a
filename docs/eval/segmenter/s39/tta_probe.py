"""Session 39 probe: averaging each network view with transformed copies of itself (test-time augmentation).

A transform is only sound where the transformed image is still an image of the product with the same
classes: an in-plane rotation of a square view (``r90``, ``r180``, ``r270``) is the camera turned about its
axis, so it is for every product; a mirror (``h``: left-right, ``v``: up-down) is where the product has a
mirror symmetry that keeps every class (cup soup and lunchbox; not the sandwich and rice ball, whose left and
right faces carry different designs, so that neither swapping them, ``hswap``, nor keeping them, ``h``, is
right). The probe patches ``Segmenter.batch_probs`` to run the batch and its copies in one batch
and average the probabilities, each copy's mapped back, and scores the benchmark's frames both ways.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s39/tta_probe.py PRODUCT TRANSFORMS [FRAMES] [SEED] [WEIGHTS_DIR]

TRANSFORMS: comma-separated, e.g. ``h`` or ``r180`` or ``h,v,r180``; ``hswap``: the left-right mirror with the
classes it exchanges swapped back (the sandwich's and rice ball's left and right faces, 4 and 5).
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

# (forward, inverse) on (B, S, S, ...) arrays.
TRANSFORMS = {
    "h": (lambda a: a[:, :, ::-1], lambda a: a[:, :, ::-1]),
    "v": (lambda a: a[:, ::-1], lambda a: a[:, ::-1]),
    "r90": (lambda a: np.rot90(a, 1, (1, 2)), lambda a: np.rot90(a, -1, (1, 2))),
    "r180": (lambda a: a[:, ::-1, ::-1], lambda a: a[:, ::-1, ::-1]),
    "r270": (lambda a: np.rot90(a, -1, (1, 2)), lambda a: np.rot90(a, 1, (1, 2))),
}
# The classes a left-right mirror exchanges (a prism's left and right faces).
MIRROR_SWAPS = {"sandwich": (4, 5), "riceball": (4, 5)}


def main() -> None:
    torch.set_num_threads(1)
    name, names = sys.argv[1], sys.argv[2].split(",")
    frames = int(sys.argv[3]) if len(sys.argv) > 3 else 64
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else 2024
    wdir = sys.argv[5] if len(sys.argv) > 5 else WEIGHTS_DIR
    product = load_product(name)
    net = load_segmenter(weights_path(name, "segnet", wdir))
    rgb, gt = heldout_set(product, frames, seed)
    plain = Segmenter.batch_probs
    if "hswap" in names:
        perm = np.arange(product.num_classes)
        a, b = MIRROR_SWAPS[name]
        perm[[a, b]] = perm[[b, a]]
        TRANSFORMS["hswap"] = (TRANSFORMS["h"][0], lambda p: p[:, :, ::-1][..., perm])
    tf = [TRANSFORMS[n] for n in names]

    def averaged(self, squares: np.ndarray) -> np.ndarray:
        B = len(squares)
        out = plain(self, np.concatenate([squares] + [f(squares) for f, _ in tf]))
        acc = out[:B].copy()
        for i, (_, inv) in enumerate(tf, 1):
            acc += inv(out[i * B:(i + 1) * B])
        return acc / (len(tf) + 1)

    t0 = time.perf_counter()
    base = evaluate_segmenter(net, product, rgb, gt, mirror=False)
    t1 = time.perf_counter()
    Segmenter.batch_probs = averaged
    aug = evaluate_segmenter(net, product, rgb, gt, mirror=False)
    t2 = time.perf_counter()
    Segmenter.batch_probs = plain
    print(f"{name} seed {seed} {frames} frames, + {'+'.join(names)}: surface IoU {base['mean_surface_iou']:.3f} -> {aug['mean_surface_iou']:.3f}"
          f" (silhouette {base['silhouette_iou']:.3f} -> {aug['silhouette_iou']:.3f}); {t1 - t0:.0f} s -> {t2 - t1:.0f} s, 1 thread")
    for k in base["per_class"]:
        b, a = base["per_class"][k], aug["per_class"][k]
        if b is not None:
            print(f"  {k:<12} {b:.3f} -> {a:.3f}")


if __name__ == "__main__":
    main()
