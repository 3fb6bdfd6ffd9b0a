"""Benchmark the grasp planner and executor in the simulated cell (``c2f_bench_grasp``).

Places each product at random in the picking area (resting on each of its resting faces in
turn, including front face down, at a random yaw and position), plans from the ground-truth
pose (or from a pose with added estimation error), runs the plan on the simulated UR5e, and
prints per product: plans found, first-grasp success, re-grasps, and correct shelf placements.
With ``--estimate`` the planning pose comes from the pose node's estimator (the shipped decoder
weights) run on the product's rendered surface labels in the cell camera's view, as pose_node
would publish it; the simulator still holds the true pose. With ``--poses-bag`` the planning
poses are what the real pose_node published on a cell recording (``c2f_record_bag --cell``
replayed by ``c2f_demo --poses-bag``), matched to the recording's ground truth. The paper's
Table V: 5 of 8 first grasps, 1 re-grasp, 6 of 8 placements (sandwich).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform, make_transform, rotation_about
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.faces import lowest_resting_face
from c2f_pose_ros.grasping.sim import EpisodeResult, cell_placements, simulate_pick_and_place
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.tools.record_bag import GT_POSE_TOPIC, GT_PRODUCT_TOPIC

POSE_TOPIC = "/pose_node/pose"


def perturb(T: np.ndarray, rng: np.random.Generator, rot_deg: float, trans_m: float) -> np.ndarray:
    """``T`` with a random rotation of ``rot_deg`` and a random translation of ``trans_m`` (an estimate's error)."""
    axis = rng.normal(size=3)
    R = rotation_about(axis / np.linalg.norm(axis), np.radians(rot_deg)) @ T[:3, :3]
    d = rng.normal(size=3)
    return make_transform(R, T[:3, 3] + d / np.linalg.norm(d) * trans_m)


def bag_episodes(path: Path, cell: CellConfig):
    """``(product, T_base_obj_true, T_base_obj_est or None)`` per frame of a poses bag.

    The bag holds the pose node's output beside the ground truth (``c2f_demo --poses-bag``, from
    a ``c2f_record_bag --cell`` recording): ``/pose_node/pose``, ``/ground_truth/pose`` and
    ``/ground_truth/product`` of one frame share their bag time. A frame without a pose is an
    episode with no estimate (the cell must not move).
    """
    from c2f_pose_ros.ros.bag import read_bag
    from c2f_pose_ros.ros.conversions import transform_from_pose

    truth, est, names = {}, {}, {}
    for topic, t_ns, m in read_bag(path):
        if topic == GT_PRODUCT_TOPIC:
            names[t_ns] = m.data
        elif topic == GT_POSE_TOPIC:
            truth[t_ns] = transform_from_pose(m.pose)
        elif topic == POSE_TOPIC:
            est[t_ns] = transform_from_pose(m.pose)
    for k in sorted(truth):
        T_est = est.get(k)
        yield names[k], cell.T_base_cam @ truth[k], None if T_est is None else cell.T_base_cam @ T_est


def resting_class(product, T_base_obj: np.ndarray) -> int:
    """The resting class whose face points most nearly down."""
    return lowest_resting_face(product, T_base_obj[:3, :3]).class_id


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--placements", type=int, default=60, help="random placements per product (all four: 4x)")
    ap.add_argument("--products", nargs="*", default=list(SHIPPED))
    ap.add_argument("--policy", default="fewest_regrasps", choices=("fewest_regrasps", "widest"))
    ap.add_argument("--rot-error-deg", type=float, default=0.0, help="rotation error added to the planning pose")
    ap.add_argument("--trans-error-m", type=float, default=0.0, help="translation error added to the planning pose")
    ap.add_argument("--estimate", action="store_true", help="plan from the estimator's pose (ground-truth labels in)")
    ap.add_argument("--poses-bag", type=Path, default=None,
                    help="plan from the pose node's poses in this bag (c2f_demo --poses-bag), truth from its ground truth")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--verbose", action="store_true", help="print every failure")
    args = ap.parse_args(argv)
    cell, cam = CellConfig(), PinholeCamera.realsense_d435_color()
    rng = np.random.default_rng(args.seed)
    source = f"poses from {args.poses_bag}" if args.poses_bag else f"{args.placements} placements per product"
    print(f"policy={args.policy} error={args.rot_error_deg} deg / {args.trans_error_m * 1000:.0f} mm, {source}")
    print(f"{'product':10s} {'rest':>10s} {'n':>4s} {'planned':>8s} {'1st grasp':>10s} {'re-grasps':>10s} {'placed':>8s} {'ms/plan':>8s}")
    total = np.zeros(4)
    errors: list[tuple[float, float]] = []
    from_bag: dict[str, list] = {}
    if args.poses_bag is not None:
        for name, T_true, T_est in bag_episodes(args.poses_bag, cell):
            from_bag.setdefault(name, []).append((T_true, T_est))
    for name in (from_bag if args.poses_bag is not None else args.products):
        p = load_product(name)
        estimator = renderer = None
        if args.estimate:
            estimator = CoarseToFineEstimator(load_generator(p), EstimatorConfig())
            renderer = LabelRenderer(p)
        if args.poses_bag is not None:
            episodes = [(resting_class(p, T_true), T_true, T_est, T_est is not None) for T_true, T_est in from_bag[name]]
        else:
            episodes = [(rest, T_true, None, False) for rest, T_true in cell_placements(p, cell, args.placements, rng)]
        rows = {}
        for rest, T_true, T_est, estimated in episodes:
            if args.poses_bag is None and (args.rot_error_deg or args.trans_error_m):
                T_est = perturb(T_true, rng, args.rot_error_deg, args.trans_error_m)
            if estimator is not None:
                T_cam_true = invert_transform(cell.T_base_cam) @ T_true
                res = estimator.estimate(renderer.render_labels(T_cam_true, cam), cam)
                T_est, estimated = (cell.T_base_cam @ res.T_cam_obj, True) if res.has_pose else (None, False)
                if not res.has_pose:
                    rows.setdefault(p.class_names[rest], []).append((EpisodeResult(False, False, 0, False, f"no estimate: {res.reason}"), 0.0))
                    continue
            if args.poses_bag is not None and T_est is None:
                rows.setdefault(p.class_names[rest], []).append((EpisodeResult(False, False, 0, False, "no pose published"), 0.0))
                continue
            if estimated:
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
