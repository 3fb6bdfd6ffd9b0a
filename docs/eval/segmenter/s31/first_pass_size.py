"""python first_pass_size.py PRODUCT [FRAMES] [SIZES...]: held-out surface IoU (c2f_bench_segmenter's frames, seed 2024)
when the first pass (the centred square view) and the second (the square around the first's box) run the network at
other input sizes than its own 96 px (SIZE or FIRST/SECOND, px), and with the true box instead of the first pass (the
bound a better first pass could reach)."""
import sys
import time

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, normalize, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter, silhouette_iou, surface_iou
from c2f_pose_ros.products import load_product

torch.set_num_threads(2)
name = sys.argv[1]
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 64
sizes = [tuple(int(v) for v in s.split("/")) if "/" in s else (int(s), 96) for s in sys.argv[3:]] or [(96, 96), (128, 96), (160, 96), (192, 96)]
net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
product = load_product(name)
rgb, gt = heldout_set(product, frames, 2024)
seg = Segmenter(net)


class SizedFirstPass(Segmenter):
    """The first pass at ``size`` px (the network is fully convolutional; the background weight as in input_probs)."""

    def __init__(self, net, size, second=None):
        super().__init__(net)
        self.size, self.second = size, second or net.cfg.input_px

    @torch.inference_mode()
    def probs(self, square):
        x = normalize(square)[None].contiguous(memory_format=torch.channels_last)
        logits = self.net(x).float()[0]
        logits[0] += np.log(self.background_weight)
        return np.ascontiguousarray(torch.softmax(logits, 0).permute(1, 2, 0).numpy())

    def first(self, rgb):
        h, w = rgb.shape[:2]
        inp = SegmenterInput.centred(w, h, self.size)
        return inp.uncrop_labels(self.probs(inp.crop(rgb)).argmax(-1).astype(np.uint8), w, h)

    def _around(self, rgb, roi):
        h, w = rgb.shape[:2]
        inp = SegmenterInput.around_roi(roi, self.second, margin=self.cfg.roi_margin)
        labels = np.zeros((h, w), np.uint8)
        region, probs = inp.uncrop_probs(self.probs(inp.crop(rgb)), w, h)
        labels[region] = probs.argmax(-1)
        return labels

    def segment(self, rgb, roi=None, refine=True):
        if roi is None:
            labels = self.first(rgb)
            roi = product_box(labels > 0)
            if roi is None or not refine:
                return labels
        return super().segment(rgb, roi=roi)


def score(fn):
    t0 = time.perf_counter()
    pred = np.stack([fn(x, g) for x, g in zip(rgb, gt)])
    ms = 1000 * (time.perf_counter() - t0) / len(rgb)
    return surface_iou(pred, gt, product.num_classes), silhouette_iou(pred, gt), ms


for S, S2 in sizes:
    s = SizedFirstPass(net, S, S2)
    iou, sil, ms = score(lambda x, g, s=s: s.segment(x))
    iou1, sil1, _ = score(lambda x, g, s=s: s.segment(x, refine=False))
    print(f"{name} first pass {S:3d} px, second {S2:3d} px: surface IoU {iou:.3f} (silhouette {sil:.3f}), first pass alone {iou1:.3f} ({sil1:.3f}), {ms:.1f} ms/frame")
for S2 in sorted({S2 for _, S2 in sizes}):
    s = SizedFirstPass(net, 96, S2)
    iou, sil, ms = score(lambda x, g, s=s: s.segment(x, roi=product_box(g > 0)))
    print(f"{name} the true box, second pass {S2:3d} px: surface IoU {iou:.3f} (silhouette {sil:.3f})")
