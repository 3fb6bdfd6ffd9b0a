"""Benchmark the grasp planner and executor in the simulated cell (``c2f_bench_grasp``).

Places each product at random in the picking area (resting on each of its resting faces in
turn, including front face down, at a random yaw and position), plans from the ground-truth
pose (or from a pose with added estimation error), runs the plan on the simulated UR5e, and
prints per product: plans found, first-grasp success, re-grasps, and correct shelf placements.
With ``--estimate`` the planning pose comes from the pose node's estimator (the shipped decoder
weights) run on the product's rendered surface labels in the cell camera's view, as pose_node
would publish it; the simulator still holds the true pose. The paper's Table V: 5 of 8 first
grasps, 1 re-grasp, 6 of 8 placements (sandwich).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform, make_transform, rotation_about
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.plan import resting_pose
from c2f_pose_ros.grasping.sim import EpisodeResult, simulate_pick_and_place
from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.models.decoder_training import load_decoder
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer


def perturb(T: np.ndarray, rng: np.random.Generator, rot_deg: float, trans_m: float) -> np.ndarray:
    """``T`` with a random rotation of ``rot_deg`` and a random translation of ``trans_m`` (an estimate's error)."""
    axis = rng.normal(size=3)
    R = rotation_about(axis / np.linalg.norm(axis), np.radians(rot_deg)) @ T[:3, :3]
    d = rng.normal(size=3)
    return make_transform(R, T[:3, 3] + d / np.linalg.norm(d) * trans_m)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--placements", type=int, default=60, help="random placements per product (all four: 4x)")
    ap.add_argument("--products", nargs="*", default=list(SHIPPED))
    ap.add_argument("--policy", default="fewest_regrasps", choices=("fewest_regrasps", "widest"))
    ap.add_argument("--rot-error-deg", type=float, default=0.0, help="rotation error added to the planning pose")
    ap.add_argument("--trans-error-m", type=float, default=0.0, help="translation error added to the planning pose")
    ap.add_argument("--estimate", action="store_true", help="plan from the estimator's pose (ground-truth labels in)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--verbose", action="store_true", help="print every failure")
    args = ap.parse_args(argv)
    cell, cam = CellConfig(), PinholeCamera.realsense_d435_color()
    rng = np.random.default_rng(args.seed)
    print(f"policy={args.policy} error={args.rot_error_deg} deg / {args.trans_error_m * 1000:.0f} mm, {args.placements} placements per product")
    print(f"{'product':10s} {'rest':>10s} {'n':>4s} {'planned':>8s} {'1st grasp':>10s} {'re-grasps':>10s} {'placed':>8s} {'ms/plan':>8s}")
    total = np.zeros(4)
    errors: list[tuple[float, float]] = []
    for name in args.products:
        p = load_product(name)
        estimator = renderer = None
        if args.estimate:
            estimator = CoarseToFineEstimator(load_decoder(weights_path(name, "crop")), EstimatorConfig())
            renderer = LabelRenderer(p)
        rows = {}
        for i in range(args.placements):
            rest = p.resting_classes[i % len(p.resting_classes)]
            xy = np.asarray(cell.picking_area_xy_m) + rng.uniform(-0.05, 0.05, 2)
            T_true = resting_pose(p, rest, xy, rng.uniform(0, 2 * np.pi), cell.limits.table_z_m)
            T_est = perturb(T_true, rng, args.rot_error_deg, args.trans_error_m) if args.rot_error_deg or args.trans_error_m else None
            if estimator is not None:
                T_cam_true = invert_transform(cell.T_base_cam) @ T_true
                res = estimator.estimate(renderer.render_labels(T_cam_true, cam), cam)
                T_est = cell.T_base_cam @ res.T_cam_obj if res.has_pose else None
                if T_est is None:
                    rows.setdefault(p.class_names[rest], []).append((EpisodeResult(False, False, 0, False, f"no estimate: {res.reason}"), 0.0))
                    continue
                errors.append((rotation_error_deg(T_est, T_true, p.symmetry_transforms()), np.linalg.norm(T_est[:3, 3] - T_true[:3, 3])))
            t0 = time.perf_counter()
            r = simulate_pick_and_place(p, T_true, cell, cam, T_est, args.policy)
            dt = time.perf_counter() - t0
            rows.setdefault(p.class_names[rest], []).append((r, dt))
            if args.verbose and not r.placed_ok:
                print(f"  {name} on {p.class_names[rest]}: {r.state[:200]}")
        for rest, rs in [*rows.items(), ("all", [x for v in rows.values() for x in v])]:
            n = len(rs)
            planned = sum(r.planned for r, _ in rs)
            first = sum(r.first_grasp_ok for r, _ in rs)
            regr = sum(r.regrasps for r, _ in rs if r.planned)
            placed = sum(r.placed_ok for r, _ in rs)
            ms = 1000 * np.median([dt for _, dt in rs])
            print(f"{name:10s} {rest:>10s} {n:4d} {planned:8d} {first:10d} {regr:10d} {placed:8d} {ms:8.0f}")
            if rest == "all":
                total += (n, planned, first, placed)
    n, planned, first, placed = total
    if errors:
        e = np.asarray(errors)
        print(f"estimates: median rotation error {np.median(e[:, 0]):.2f} deg, translation {1000 * np.median(e[:, 1]):.1f} mm; "
              f"> 10 deg: {int((e[:, 0] > 10).sum())} of {len(e)}")
    print(f"{'TOTAL':10s} {'':>10s} {int(n):4d} {int(planned):8d} {int(first):10d} {'':>10s} {int(placed):8d}   "
          f"first-grasp {first / n:.1%}, placed {placed / n:.1%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
