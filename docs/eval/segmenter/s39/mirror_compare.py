"""Session 39: the segmenter with and without ``mirror`` (each view averaged with its mirror image) on the
benchmark's frames, through the shipped code (``evaluate_segmenter(..., mirror=...)``).

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s39/mirror_compare.py PRODUCT [WEIGHTS_DIR] [SEEDS...]

Prints one line per seed (64 frames; default seeds 2024 7 11 13 99) and the per-class IoUs of each.
"""

from __future__ import annotations

import sys

import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR, weights_path
from c2f_pose_ros.models.segnet_training import evaluate_segmenter, heldout_set, load_segmenter
from c2f_pose_ros.products import load_product


def main() -> None:
    torch.set_num_threads(1)
    name = sys.argv[1]
    wdir = sys.argv[2] if len(sys.argv) > 2 else WEIGHTS_DIR
    seeds = [int(s) for s in sys.argv[3:]] or [2024, 7, 11, 13, 99]
    product = load_product(name)
    net = load_segmenter(weights_path(name, "segnet", wdir))
    print(f"{name} ({weights_path(name, 'segnet', wdir)}), 64 frames a set; mirror_keeps_classes={product.mirror_keeps_classes}")
    gains = []
    for seed in seeds:
        rgb, gt = heldout_set(product, 64, seed)
        a = evaluate_segmenter(net, product, rgb, gt, mirror=False)
        b = evaluate_segmenter(net, product, rgb, gt, mirror=True)
        gains.append(b["mean_surface_iou"] - a["mean_surface_iou"])
        print(f"seed {seed:5d}: surface IoU {a['mean_surface_iou']:.3f} -> {b['mean_surface_iou']:.3f} with the mirror; "
              f"silhouette {a['silhouette_iou']:.3f} -> {b['silhouette_iou']:.3f}", flush=True)
        print("   " + "  ".join(f"{k} {a['per_class'][k]:.3f}->{b['per_class'][k]:.3f}" for k in a["per_class"] if a["per_class"][k] is not None))
    print(f"mean change {sum(gains) / len(gains):+.3f} over {len(gains)} sets")


if __name__ == "__main__":
    main()
