"""Benchmark the surface segmenters (``c2f_bench_segmenter``).

For every product with shipped (or given) weights, on whole 640 x 480 camera frames with
held-out backgrounds, lighting and distractor textures, the product in its own design: the
mean IoU over surface classes and per class (both passes of
:class:`~c2f_pose_ros.models.segnet.Segmenter`), the silhouette IoU, the same with the first
pass only (what the second pass adds); the surface IoU when the product's surfaces carry
texture families training never used (an unseen product); and the inference time per frame at
batch 1: the network alone at its input size (frames per second; where the segmenter averages each view
with its mirror image, ``mirror`` yes, that is the view and its mirror in one batch, and with its quarter turns,
``turns`` yes, the view and its three turns), and both passes on a frame.

Example:
    c2f_bench_segmenter --products sandwich lunchbox --frames 64
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch

from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR, weights_path
from c2f_pose_ros.models.segnet import FIRST_PASS_SQUARES, ROI_MARGIN_OFFSETS, Segmenter, product_views
from c2f_pose_ros.models.segnet_training import evaluate_segmenter, heldout_set, load_segmenter
from c2f_pose_ros.products import SHIPPED, load_product


def median_ms(fn, repeats: int) -> float:
    """Median wall time of ``fn()`` in ms after one warm-up call."""
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1000)


def bench_product(path: Path, frames: int, seed: int, repeats: int = 20, margin_offsets: tuple[float, ...] = ROI_MARGIN_OFFSETS,
                  first_pass_squares: int = FIRST_PASS_SQUARES, mirror: bool = True, turns: bool = True) -> dict:
    """Scores and timings of the segmenter at ``path`` on ``frames`` held-out camera frames (its second pass's
    views: ``margin_offsets``; its first pass's squares: ``first_pass_squares``; ``mirror``, ``turns``: each view
    averaged with its mirror image and its quarter turns where the product has them, :func:`product_views`)."""
    net = load_segmenter(path)
    product = load_product(net.cfg.product)
    rgb, gt = heldout_set(product, frames, seed)
    views = product_views(product, mirror, turns)
    seg = Segmenter(net, margin_offsets=margin_offsets, first_pass_squares=first_pass_squares, **views)
    both = evaluate_segmenter(net, product, rgb, gt, margin_offsets=margin_offsets, first_pass_squares=first_pass_squares, **views)
    first = evaluate_segmenter(net, product, rgb, gt, refine=False, first_pass_squares=first_pass_squares, **views)
    unseen = evaluate_segmenter(net, product, *heldout_set(product, frames, seed, look=False), margin_offsets=margin_offsets,
                                first_pass_squares=first_pass_squares, **views)
    S = net.cfg.input_px
    square = np.ascontiguousarray(rgb[0, :S, :S])
    return {
        "product": product.name,
        "surface_iou": both["mean_surface_iou"],
        "silhouette_iou": both["silhouette_iou"],
        "first_pass_surface_iou": first["mean_surface_iou"],
        "unseen_textures_surface_iou": unseen["mean_surface_iou"],
        "per_class": both["per_class"],
        "net_ms": median_ms(lambda: seg.segment_input(square), repeats),
        "frame_ms": median_ms(lambda: seg.segment(rgb[0]), repeats),
        "input_px": S,
        **views,
        "architecture": net.cfg.architecture,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--products", nargs="*", default=list(SHIPPED))
    ap.add_argument("--weights-dir", type=Path, default=WEIGHTS_DIR, help="folder of <product>_segnet.pt")
    ap.add_argument("--frames", type=int, default=64, help="held-out camera frames per product")
    ap.add_argument("--seed", type=int, default=2024, help="seed of the held-out frames (training evaluates on 777)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--roi-margin-offsets", type=float, nargs="+", default=list(ROI_MARGIN_OFFSETS),
                    help="views of the second pass: the network's margin plus each of these per side (0: one view)")
    ap.add_argument("--first-pass-squares", type=int, default=FIRST_PASS_SQUARES,
                    help="squares of the image's short side the first pass looks through (1: the centred one)")
    ap.add_argument("--no-mirror", dest="mirror", action="store_false",
                    help="do not average each view with its mirror image (by default where the product is its own mirror image)")
    ap.add_argument("--no-turns", dest="turns", action="store_false",
                    help="do not average each view with its quarter turns (by default where the product's segmenter_turns says)")
    args = ap.parse_args(argv)
    if args.first_pass_squares < 1:
        ap.error(f"--first-pass-squares must be at least 1, got {args.first_pass_squares}")
    torch.set_num_threads(args.threads)
    offsets = tuple(args.roi_margin_offsets)
    print(f"held-out backgrounds/lights/distractors, {args.frames} frames of 640x480 per product, batch 1, {args.threads} threads, "
          f"first pass through {args.first_pass_squares} square(s), second pass margin offsets {offsets}")
    print(f"{'product':<10} {'surface IoU':>11} {'silhouette':>10} {'1st pass':>8} {'unseen tex':>10} {'net ms':>7} {'fps':>5} {'frame ms':>8} {'network':>12} {'mirror':>6} {'turns':>5}  per class")
    for name in args.products:
        path = weights_path(name, "segnet", args.weights_dir)
        if not path.is_file():
            print(f"{name:<10} no weights at {path}")
            continue
        try:
            r = bench_product(path, args.frames, args.seed, margin_offsets=offsets, first_pass_squares=args.first_pass_squares,
                              mirror=args.mirror, turns=args.turns)
        except ValueError as exc:
            ap.error(str(exc))
        classes = " ".join(f"{k}={v:.2f}" if v is not None else f"{k}=-" for k, v in r["per_class"].items())
        print(f"{name:<10} {r['surface_iou']:>11.3f} {r['silhouette_iou']:>10.3f} {r['first_pass_surface_iou']:>8.3f} {r['unseen_textures_surface_iou']:>10.3f} "
              f"{r['net_ms']:>7.1f} {1000 / r['net_ms']:>5.0f} {r['frame_ms']:>8.1f} {r['architecture'] + ' ' + str(r['input_px']) + ' px':>12} {'yes' if r['mirror'] else 'no':>6} {'yes' if r['turns'] else 'no':>5}  {classes}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
