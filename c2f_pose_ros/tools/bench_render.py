"""Benchmark the label renderer (``c2f_bench_render``).

Prints, per product, the median time of a 320x320 label image at random picking-area
poses, against a baseline in the same run: casting every pixel of the image (what a
renderer without the projected-box restriction does).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer


def _median_ms(fn, poses) -> float:
    fn(poses[0])
    times = []
    for T in poses:
        t0 = time.perf_counter()
        fn(T)
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1000)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--size", type=int, default=320, help="image side in pixels")
    ap.add_argument("--poses", type=int, default=100, help="random poses per product")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    cam = PinholeCamera.realsense_d435_color().square_view(args.size)
    rng = np.random.default_rng(args.seed)
    print(f"{'product':10s} {'labels ms':>10s} {'full-frame ms':>14s} {'speed-up':>9s}")
    for name in SHIPPED:
        product = load_product(name)
        r = LabelRenderer(product)
        poses = PickingArea().sample(args.poses, rng, product.resting_normals)
        fast = _median_ms(lambda T, r=r: r.render(T, cam), poses)
        box = r.caster.pixel_box
        r.caster.pixel_box = lambda T, c, margin_px=1: (0, 0, c.width, c.height)
        full = _median_ms(lambda T, r=r: r.render(T, cam), poses)
        r.caster.pixel_box = box
        print(f"{name:10s} {fast:10.2f} {full:14.2f} {full / fast:8.1f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
