"""Session 32: which held-out frames carry the lost surface IoU, and is it the first pass's box or the faces?

The benchmark's IoU sums intersections and unions over the set, so 1 - IoU_c = sum_f (U_cf - I_cf) / U_c:
each frame's share of the lost mean surface IoU is exact. Per frame: that share with the first pass's box
and with the true box, the box IoU of the first pass's box against the truth, and the product's visible
pixels. ``c2f_bench_segmenter --frames 64``'s frames (seed 2024), the shipped weights.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s32/where_lost.py sandwich [FRAMES] [SEED] [WEIGHTS]
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from c2f_pose_ros.core.metrics import class_ious
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, box_iou, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter
from c2f_pose_ros.products import load_product


def shares(pred: np.ndarray, gt: np.ndarray, C: int) -> tuple[float, np.ndarray]:
    """(mean surface IoU, (F,) each frame's share of the lost IoU) of a set."""
    F = len(gt)
    I = np.zeros((F, C - 1))
    U = np.zeros((F, C - 1))
    for f in range(F):
        for c in range(1, C):
            p, g = pred[f] == c, gt[f] == c
            I[f, c - 1] = np.logical_and(p, g).sum()
            U[f, c - 1] = np.logical_or(p, g).sum()
    Ut = U.sum(0)
    ok = Ut > 0
    iou = (I.sum(0)[ok] / Ut[ok]).mean()
    return float(iou), ((U - I)[:, ok] / Ut[ok]).mean(1)


def main() -> None:
    torch.set_num_threads(1)
    name = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 2024
    weights = sys.argv[4] if len(sys.argv) > 4 else WEIGHTS_DIR / f"{name}_segnet.pt"
    product = load_product(name)
    net = load_segmenter(weights)
    seg = Segmenter(net)
    rgb, gt = heldout_set(product, frames, seed)
    C = product.num_classes
    h, w = gt.shape[1:]
    inp = SegmenterInput.centred(w, h, net.cfg.input_px)
    rows, pred, pred_true = [], [], []
    for x, g in zip(rgb, gt):
        first = inp.uncrop_labels(seg.segment_input(inp.crop(x)), w, h)
        fbox, tbox = product_box(first > 0), product_box(g > 0)
        pred.append(seg.segment(x))
        pred_true.append(seg.segment(x, roi=tbox) if tbox else np.zeros_like(g))
        rows.append((box_iou(fbox, tbox) if fbox and tbox else 0.0, int((g > 0).sum()), (int(np.sum(first > 0)))))
    iou, share = shares(np.stack(pred), gt, C)
    iou_t, share_t = shares(np.stack(pred_true), gt, C)
    print(f"{name}: {frames} frames, seed {seed}: surface IoU {iou:.3f}, with the true box {iou_t:.3f}")
    order = np.argsort(-share)
    print("frame  lost share  (true box)  first-pass box IoU  visible px")
    for f in order[:15]:
        print(f"{f:5d}  {share[f]:10.4f}  {share_t[f]:10.4f}  {rows[f][0]:18.2f}  {rows[f][1]:10d}")
    bious = np.array([r[0] for r in rows])
    for lo, hi in ((0, 0.3), (0.3, 0.6), (0.6, 0.8), (0.8, 1.01)):
        m = (bious >= lo) & (bious < hi)
        print(f"first-pass box IoU {lo:.1f}-{min(hi, 1):.1f}: {m.sum():3d} frames, lost {share[m].sum():.3f} (true box {share_t[m].sum():.3f})")
    print(f"the 10 worst frames carry {share[order[:10]].sum():.3f} of the {1 - iou:.3f} lost")


if __name__ == "__main__":
    main()
