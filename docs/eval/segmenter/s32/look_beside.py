"""Session 32: a first pass that also looks beside the centred square view when it finds nothing there (not kept).

When the largest region of the centred view's first pass covers less than 0.2% of it (nothing, or specks: ~18 of
the network's 96 x 96 pixels), the two squares at the ends of the image's long side (x 0..479 and 160..639 of a
640 x 480 frame) are segmented too and their labels fill the background of the centred view's; the second pass
then goes around the largest region as before. Held-out surface IoU on ``c2f_bench_segmenter``'s frames (seed
2024, 64 per product), the shipped weights, without and with it, and the frames whose mask it changed.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s32/look_beside.py [PRODUCTS...]
"""

from __future__ import annotations

import sys

import cv2
import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter, silhouette_iou, surface_iou
from c2f_pose_ros.products import SHIPPED, load_product

MIN_AREA = 0.002


def largest_area(mask: np.ndarray) -> int:
    n, _, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    return int(stats[1:, cv2.CC_STAT_AREA].max()) if n > 1 else 0


class LookBeside(Segmenter):
    def segment(self, rgb, roi=None, refine=True):
        h, w = rgb.shape[:2]
        S = self.cfg.input_px
        centre = SegmenterInput.centred(w, h, S)
        labels = centre.uncrop_labels(self.segment_input(centre.crop(rgb)), w, h)
        if largest_area(labels > 0) < MIN_AREA * centre.side**2:
            for inp in (SegmenterInput(0, 0, h, S), SegmenterInput(w - h, 0, h, S)):
                labels = np.where(labels > 0, labels, inp.uncrop_labels(self.segment_input(inp.crop(rgb)), w, h))
        box = product_box(labels > 0)
        if box is None or not refine:
            return labels
        return super().segment(rgb, roi=box)


def main() -> None:
    torch.set_num_threads(2)
    for name in sys.argv[1:] or SHIPPED:
        product = load_product(name)
        net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
        rgb, gt = heldout_set(product, 64, 2024)
        a = np.stack([Segmenter(net).segment(x) for x in rgb])
        b = np.stack([LookBeside(net).segment(x) for x in rgb])
        changed = [f for f in range(len(rgb)) if (a[f] != b[f]).any()]
        detail = ", ".join(f"{f} (silhouette {silhouette_iou(a[f], gt[f]):.2f} -> {silhouette_iou(b[f], gt[f]):.2f}, "
                           f"visible {int((gt[f] > 0).sum())} px)" for f in changed)
        print(f"{name:<9} centred view only {surface_iou(a, gt, product.num_classes):.3f} (silhouette {silhouette_iou(a, gt):.3f}) | "
              f"looking beside {surface_iou(b, gt, product.num_classes):.3f} ({silhouette_iou(b, gt):.3f}); changed frames: {detail or 'none'}",
              flush=True)


if __name__ == "__main__":
    main()
