"""Session 32: the first pass over the whole camera image instead of its centred square.

The centred square of a 640 x 480 frame leaves out 80 px on either side, and the held-out frames put
the product there (or cut by the border) in 8 of the benchmark's 64 sandwich frames: the first pass
cannot find it and the frame's mask is empty (``where_lost.py``). Here the first pass sees the square
that holds the whole image, centred, black above and below, at the network's scale (the centred square's
480 px -> 96 px, so 640 px -> 128 px). Scored on ``c2f_bench_segmenter``'s frames (seed 2024) and seed 7.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s32/whole_first_pass.py [PRODUCTS...]
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, normalize, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter, silhouette_iou, surface_iou
from c2f_pose_ros.products import SHIPPED, load_product


class WholeFirstPass(Segmenter):
    @torch.inference_mode()
    def probs(self, square: np.ndarray) -> np.ndarray:
        x = normalize(square)[None].contiguous(memory_format=torch.channels_last)
        logits = self.net(x).float()[0]
        logits[0] += np.log(self.background_weight)
        return np.ascontiguousarray(torch.softmax(logits, 0).permute(1, 2, 0).numpy())

    def segment(self, rgb, roi=None, refine=True):
        h, w = rgb.shape[:2]
        S = self.cfg.input_px
        n = int(np.ceil(S * max(w, h) / min(w, h) / 32) * 32)
        side = int(round(n * min(w, h) / S))
        inp = SegmenterInput((w - side) // 2, (h - side) // 2, side, n)
        labels = inp.uncrop_labels(self.probs(inp.crop(rgb)).argmax(-1).astype(np.uint8), w, h)
        box = product_box(labels > 0)
        if box is None or not refine:
            return labels
        return super().segment(rgb, roi=box)


def main() -> None:
    torch.set_num_threads(2)
    for name in sys.argv[1:] or SHIPPED:
        product = load_product(name)
        net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
        for seed in (2024, 7):
            rgb, gt = heldout_set(product, 64, seed)
            line = []
            for label, seg in (("centred square", Segmenter(net)), ("whole image", WholeFirstPass(net))):
                pred = np.stack([seg.segment(x) for x in rgb])
                first = np.stack([seg.segment(x, refine=False) for x in rgb])
                line.append(f"{label} {surface_iou(pred, gt, product.num_classes):.3f} (silhouette {silhouette_iou(pred, gt):.3f}, "
                            f"first pass alone {surface_iou(first, gt, product.num_classes):.3f})")
            print(f"{name:<9} seed {seed:4d}: " + "  |  ".join(line), flush=True)


if __name__ == "__main__":
    main()
