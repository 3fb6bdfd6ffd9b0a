"""Session 33: test-time augmentation of the second pass (the square around the first pass's box).

The second pass's class probabilities averaged over variants of its input before the argmax:
``flip`` (the crop mirrored left-right, its probabilities mirrored back with the classes that the product's
mirror symmetry swaps exchanged: the sandwich's and rice ball's left and right sides, x = 0 being their plane of
symmetry; the cup soup's and lunchbox's classes map to themselves), ``shift`` (the crop moved by half a network
pixel in x and y: the four diagonal offsets), ``scale`` (squares of other margins beside the trained 0.2).
Held-out surface IoU on ``c2f_bench_segmenter``'s frames (64, seed SEED), the weights in WEIGHTS_DIR. Results:
``tta_shipped*.txt`` (session 32's weights; the times are of a CPU shared with two training runs). The scales
0.05 / 0.2 / 0.35 are now :data:`~c2f_pose_ros.models.segnet.ROI_MARGIN_OFFSETS`.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s33/tta.py [--weights-dir W] [--seed S] [PRODUCTS...]
"""

from __future__ import annotations

import argparse
import itertools
import time
from pathlib import Path

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter, silhouette_iou, surface_iou
from c2f_pose_ros.products import SHIPPED, load_product

# Classes exchanged by the product's mirror symmetry (x = 0 in the object frame).
MIRROR_SWAPS = {"sandwich": ((4, 5),), "riceball": ((4, 5),), "cupsoup": (), "lunchbox": ()}


class TTA(Segmenter):
    def __init__(self, net, product: str, flip=False, shift=False, margins=None, swap=True):
        super().__init__(net)
        perm = np.arange(net.cfg.num_classes)
        for a, b in MIRROR_SWAPS[product] if swap else ():
            perm[a], perm[b] = b, a
        self.perm = perm
        self.flips = (False, True) if flip else (False,)
        self.shift = shift
        self.margins = margins or (self.cfg.roi_margin,)

    def _around(self, rgb, roi):
        h, w = rgb.shape[:2]
        S = self.cfg.input_px
        acc = np.zeros((h, w, self.cfg.num_classes), np.float32)
        for margin, flip in itertools.product(self.margins, self.flips):
            base = SegmenterInput.around_roi(roi, S, margin=margin)
            d = max(1, round(base.side / S / 2))  # half a network pixel in camera pixels
            offsets = [(dx, dy) for dx in (-d, d) for dy in (-d, d)] if self.shift else [(0, 0)]
            for dx, dy in offsets:
                inp = SegmenterInput(base.x0 + dx, base.y0 + dy, base.side, S)
                x = inp.crop(rgb)
                if flip:
                    x = np.ascontiguousarray(x[:, ::-1])
                p = self.input_probs(x)
                if flip:
                    p = np.ascontiguousarray(p[:, ::-1][..., self.perm])
                region, pr = inp.uncrop_probs(p, w, h)
                full = np.zeros_like(acc)
                full[..., 0] = 1.0
                full[region] = pr
                acc += full
        return acc.argmax(-1).astype(np.uint8)


VARIANTS = {
    "none": {},
    "flip": {"flip": True},
    "shift": {"shift": True},
    "scale": {"margins": (0.15, 0.2, 0.25)},
    "flip+shift": {"flip": True, "shift": True},
    "flip, no swap": {"flip": True, "swap": False},
    "scale 0.1-0.3": {"margins": (0.1, 0.15, 0.2, 0.25, 0.3)},
    "scale 0.1/0.2/0.3": {"margins": (0.1, 0.2, 0.3)},
    "scale+shift": {"margins": (0.15, 0.2, 0.25), "shift": True},
    "scale+flip": {"margins": (0.15, 0.2, 0.25), "flip": True},
    "scale 0.1/0.2/0.3+flip, no swap": {"margins": (0.1, 0.2, 0.3), "flip": True, "swap": False},
    "scale 0.2/0.3/0.4": {"margins": (0.2, 0.3, 0.4)},
    "scale 0.1/0.2/0.3/0.4": {"margins": (0.1, 0.2, 0.3, 0.4)},
    "scale 0.05/0.2/0.35": {"margins": (0.05, 0.2, 0.35)},
    "scale 0.05/0.125/0.2": {"margins": (0.05, 0.125, 0.2)},
    "scale 0/0.1/0.2": {"margins": (0.0, 0.1, 0.2)},
    "scale 0.1/0.2": {"margins": (0.1, 0.2)},
    "scale 0.05/0.2": {"margins": (0.05, 0.2)},
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("products", nargs="*", default=list(SHIPPED))
    ap.add_argument("--weights-dir", type=Path, default=WEIGHTS_DIR)
    ap.add_argument("--seed", type=int, default=2024)
    ap.add_argument("--frames", type=int, default=64)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--variants", nargs="*", default=list(VARIANTS))
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    for name in args.products:
        product = load_product(name)
        net = load_segmenter(args.weights_dir / f"{name}_segnet.pt")
        rgb, gt = heldout_set(product, args.frames, args.seed)
        row = []
        for v in args.variants:
            seg = TTA(net, name, **VARIANTS[v])
            t0 = time.perf_counter()
            pred = np.stack([seg.segment(x) for x in rgb])
            ms = (time.perf_counter() - t0) / len(rgb) * 1000
            row.append(f"{v} {surface_iou(pred, gt, product.num_classes):.3f} (sil {silhouette_iou(pred, gt):.3f}, {ms:.0f} ms)")
        print(f"{name:<9} seed {args.seed}: " + " | ".join(row), flush=True)


if __name__ == "__main__":
    main()
