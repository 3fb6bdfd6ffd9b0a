"""Session 37: does a zoomed first pass find the products the shipped first pass misses?

The shipped first pass (three squares of the image's height) misses the product in ~10-13 of 64 held-out frames
(``../s36/where_lost_*.txt``): around the true box the second pass would score 0.878 (sandwich) / 0.914 (rice
ball). This records, per held-out frame, the first-pass box of

- ``ship``: the shipped first pass (:meth:`Segmenter.first_pass`);
- ``zoomN``: tiles of side ``h / N`` (N = 1.5, 2) covering the image, probabilities averaged where they overlap;
- ``both``: the shipped squares and the 2x tiles averaged;

with the box's IoU with the truth, the second pass's per-class intersections and unions around it, and the second
pass's mean max-probability over its product pixels (a confidence a fallback rule could use).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s37/zoom_probe.py riceball [FRAMES] [SEED] [OUT.npz]
"""

from __future__ import annotations

import math
import sys

import cv2
import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, box_iou, product_box
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter
from c2f_pose_ros.products import load_product


def tiles(w: int, h: int, size: int, zoom: float) -> list[SegmenterInput]:
    """Squares of side ``h / zoom`` covering the ``w`` x ``h`` image, evenly spread, overlapping."""
    side = int(round(h / zoom))
    nx, ny = math.ceil(w / side), math.ceil(h / side)
    xs = [round(k * (w - side) / (nx - 1)) if nx > 1 else (w - side) // 2 for k in range(nx)]
    ys = [round(k * (h - side) / (ny - 1)) if ny > 1 else (h - side) // 2 for k in range(ny)]
    return [SegmenterInput(x, y, side, size) for y in ys for x in xs]


def pass_probs(seg: Segmenter, rgb: np.ndarray, squares: list[SegmenterInput]) -> tuple[np.ndarray, np.ndarray]:
    """(H, W, C) summed probabilities and (H, W) counts of ``squares``."""
    h, w = rgb.shape[:2]
    probs = seg.batch_probs(np.stack([q.crop(rgb) for q in squares]))
    acc = np.zeros((h, w, probs.shape[-1]), np.float32)
    count = np.zeros((h, w), np.float32)
    for q, p in zip(squares, probs):
        (rows, cols), up = q.uncrop_probs(p, w, h)
        acc[rows, cols] += up
        count[rows, cols] += 1.0
    return acc, count


def labels_of(acc: np.ndarray, count: np.ndarray) -> np.ndarray:
    acc = acc.copy()
    acc[..., 0] += count == 0
    return acc.argmax(-1).astype(np.uint8)


def inter_union(pred: np.ndarray, gt: np.ndarray, C: int) -> np.ndarray:
    iu = np.zeros((2, C - 1), np.int64)
    for c in range(1, C):
        p, g = pred == c, gt == c
        iu[0, c - 1] = np.logical_and(p, g).sum()
        iu[1, c - 1] = np.logical_or(p, g).sum()
    return iu


def main() -> None:
    torch.set_num_threads(1)
    name = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 2024
    out = sys.argv[4] if len(sys.argv) > 4 else f"docs/eval/segmenter/s37/zoom_{name}_{seed}.npz"
    product = load_product(name)
    net = load_segmenter(WEIGHTS_DIR / f"{name}_segnet.pt")
    seg = Segmenter(net)
    rgb, gt = heldout_set(product, frames, seed)
    C = product.num_classes
    h, w = gt.shape[1:]
    S = net.cfg.input_px
    ship = SegmenterInput.across(w, h, S, seg.first_pass_squares)
    variants = {"ship": [ship], "zoom1.5": [tiles(w, h, S, 1.5)], "zoom2": [tiles(w, h, S, 2.0)],
                "both": [ship, tiles(w, h, S, 2.0)]}
    rec = {k: {"box_iou": [], "conf": [], "iu": []} for k in variants}
    rec["truth"] = {"iu": [], "visible": []}
    for f, (x, g) in enumerate(zip(rgb, gt)):
        tbox = product_box(g > 0)
        cache = {}
        for k, groups in variants.items():
            acc = np.zeros((h, w, C), np.float32)
            count = np.zeros((h, w), np.float32)
            for grp in groups:
                key = id(grp)
                if key not in cache:
                    cache[key] = pass_probs(seg, x, grp)
                a, c = cache[key]
                acc += a
                count += c
            box = product_box(labels_of(acc, count) > 0)
            if box is None:
                rec[k]["box_iou"].append(0.0)
                rec[k]["conf"].append(0.0)
                rec[k]["iu"].append(inter_union(np.zeros_like(g), g, C))
                continue
            l2 = seg.segment(x, roi=box)
            rec[k]["box_iou"].append(box_iou(box, tbox) if tbox else 0.0)
            probs2 = seg.batch_probs(SegmenterInput.around_roi(box, S, seg.base_margin(seg.cfg)).crop(x)[None])[0]
            fg = probs2.argmax(-1) > 0
            rec[k]["conf"].append(float(probs2[fg].max(-1).mean()) if fg.any() else 0.0)
            rec[k]["iu"].append(inter_union(l2, g, C))
        rec["truth"]["iu"].append(inter_union(seg.segment(x, roi=tbox), g, C) if tbox else inter_union(np.zeros_like(g), g, C))
        rec["truth"]["visible"].append(int((g > 0).sum()))
        print(f"frame {f}: " + "  ".join(f"{k} {rec[k]['box_iou'][-1]:.2f}" for k in variants), flush=True)
    np.savez(out, **{f"{k}_{m}": np.array(v) for k, d in rec.items() for m, v in d.items()})
    for k in rec:
        iu = np.stack(rec[k]["iu"]).sum(0)
        miou = float((iu[0] / np.maximum(iu[1], 1))[iu[1] > 0].mean())
        miss = int((np.array(rec[k]["box_iou"]) < 0.3).sum()) if k != "truth" else 0
        print(f"{name} seed {seed} {k:8s} surface IoU {miou:.3f}  first box IoU < 0.3: {miss}")
    print("saved", out)


if __name__ == "__main__":
    main()
