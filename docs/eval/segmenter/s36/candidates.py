"""Session 36: where the first pass looks, and which of its regions the second pass should segment.

With the 128 px networks the second pass around the *true* box scores 0.878 (sandwich) and 0.914 (rice ball)
against 0.813 / 0.825 around the first pass's box (``where_lost_*.txt``): most of what is lost is frames whose
first-pass box misses the product. This records, per held-out frame, candidate regions from two first passes
(0: the centred square as shipped; 1: three squares side by side covering the whole 640 px width, their
probabilities averaged; 2: the two end squares), each candidate's second pass (the shipped three views), features a verifier could use,
and the per-class intersections and unions with the truth, so that selection rules are scored offline
(``choose.py``).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/candidates.py sandwich [FRAMES] [SEED] [WEIGHTS] [OUT.npz]
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.models.segnet import Segmenter, SegmenterInput, box_iou
from c2f_pose_ros.models.segnet_training import heldout_set, load_segmenter
from c2f_pose_ros.products import load_product
import cv2

K = 4  # candidates kept per first pass, by area


def first_probs(seg: Segmenter, rgb: np.ndarray, squares: list[SegmenterInput]) -> np.ndarray:
    """(H, W, C) class probabilities of the first pass over ``squares`` (averaged where they overlap; background
    outside every square)."""
    h, w = rgb.shape[:2]
    probs = seg.batch_probs(np.stack([s.crop(rgb) for s in squares]))
    acc = np.zeros((h, w, probs.shape[-1]), np.float32)
    n = np.zeros((h, w, 1), np.float32)
    for s, p in zip(squares, probs):
        (rows, cols), up = s.uncrop_probs(p, w, h)
        acc[rows, cols] += up
        n[rows, cols] += 1
    acc[..., :1][n[..., 0] == 0] = 1.0
    return acc / np.maximum(n, 1)


def second(seg: Segmenter, rgb: np.ndarray, roi) -> tuple[np.ndarray, np.ndarray]:
    """The shipped pass around ``roi``: (H, W) labels and (H, W, C) averaged probabilities (zeros outside)."""
    h, w = rgb.shape[:2]
    base = seg.base_margin(seg.cfg)
    views = [SegmenterInput.around_roi(roi, seg.cfg.input_px, margin=base + d) for d in seg.margin_offsets]
    probs = seg.batch_probs(np.stack([v.crop(rgb) for v in views]))
    acc = np.zeros((h, w, probs.shape[-1]), np.float32)
    acc[..., 0] = len(views)
    for v, p in zip(views, probs):
        (rows, cols), up = v.uncrop_probs(p, w, h)
        acc[rows, cols, 0] -= 1.0
        acc[rows, cols] += up
    acc /= len(views)
    return acc.argmax(-1).astype(np.uint8), acc


def components(labels: np.ndarray, probs: np.ndarray) -> list[dict]:
    n, cc, stats, _ = cv2.connectedComponentsWithStats((labels > 0).astype(np.uint8), connectivity=8)
    out = []
    for i in range(1, n):
        x, y, w, h, a = (int(v) for v in stats[i])
        m = cc == i
        out.append({"box": (x, y, w, h), "area": a, "fg_prob": float(1 - probs[..., 0][m].mean()),
                    "conf": float(probs[m].max(-1).mean())})
    out.sort(key=lambda d: -d["area"])
    return out[:K]


def inter_union(pred: np.ndarray, gt: np.ndarray, C: int) -> np.ndarray:
    """(2, C-1) per-class intersection and union."""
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
    weights = sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] != "-" else WEIGHTS_DIR / f"{name}_segnet.pt"
    out = sys.argv[5] if len(sys.argv) > 5 else f"docs/eval/segmenter/s36/cand_{name}_{seed}.npz"
    product = load_product(name)
    net = load_segmenter(weights)
    seg = Segmenter(net)
    rgb, gt = heldout_set(product, frames, seed)
    C = product.num_classes
    h, w = gt.shape[1:]
    S = net.cfg.input_px
    centre = [SegmenterInput.centred(w, h, S)]
    three = [SegmenterInput(0, 0, h, S), SegmenterInput((w - h) // 2, 0, h, S), SegmenterInput(w - h, 0, h, S)]
    two = [SegmenterInput(0, 0, h, S), SegmenterInput(w - h, 0, h, S)]
    rows = []  # (frame, first pass 0/1, rank, features..., iu)
    for f, (x, g) in enumerate(zip(rgb, gt)):
        tn, tcc, tstats, _ = cv2.connectedComponentsWithStats((g > 0).astype(np.uint8), connectivity=8)
        tbox = tuple(int(v) for v in tstats[1 + int(np.argmax(tstats[1:, 4])), :4]) if tn > 1 else None
        for k, squares in enumerate((centre, three, two)):
            p1 = first_probs(seg, x, squares)
            l1 = p1.argmax(-1)
            for r, cand in enumerate(components(l1, p1)):
                l2, p2 = second(seg, x, cand["box"])
                n2, cc2, st2, _ = cv2.connectedComponentsWithStats((l2 > 0).astype(np.uint8), connectivity=8)
                if n2 > 1:
                    j = 1 + int(np.argmax(st2[1:, 4]))
                    box2 = tuple(int(v) for v in st2[j, :4])
                    m2 = cc2 == j
                    area2, conf2, fg2 = int(st2[j, 4]), float(p2[m2].max(-1).mean()), float(1 - p2[..., 0][m2].mean())
                    mass2 = float((1 - p2[..., 0])[p2[..., 0] < 1].sum())
                else:
                    box2, area2, conf2, fg2, mass2 = None, 0, 0.0, 0.0, 0.0
                rows.append({
                    "frame": f, "first": k, "rank": r, "area1": cand["area"], "fg1": cand["fg_prob"], "conf1": cand["conf"],
                    "area2": area2, "conf2": conf2, "fg2": fg2, "mass2": mass2,
                    "consist": box_iou(box2, cand["box"]) if box2 else 0.0,
                    "true_box_iou": box_iou(cand["box"], tbox) if tbox else 0.0,
                    "cx": cand["box"][0] + cand["box"][2] / 2, "side": max(cand["box"][2:]),
                    "iu": inter_union(l2, g, C),
                })
        rows.append({"frame": f, "first": -1, "rank": 0, "iu": inter_union(np.zeros_like(g), g, C),
                     "true_box": tbox, "visible": int((g > 0).sum())})
        print(f"frame {f} done", flush=True)
    keys = sorted({k for r in rows for k in r if k not in ("iu", "true_box")})
    np.savez(out, **{k: np.array([r.get(k, np.nan) for r in rows], dtype=float) for k in keys},
             iu=np.stack([r["iu"] for r in rows]))
    print("saved", out)


if __name__ == "__main__":
    main()
