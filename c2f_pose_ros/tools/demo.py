"""The demo: recorded bags through the real nodes, a per-frame table and a report (``c2f_demo``).

For each bag, starts frame_replay and pose_node as real processes on their own ROS domain (and
segmentation_node with ``--masks segmenter``), listens to what pose_node publishes, and matches every
pose to the bag's ground truth by stamp. Prints per frame: product, rotation and translation error,
confidence, the estimator's own time (from /diagnostics) and the latency from the mask reaching the
network (or from the previous pose, when the node was still busy) to the pose coming back: the
transport and pairing overhead is the difference. Then median and p95.
Writes ``OUT/report.md`` (the table), ``OUT/overlays/*.png`` (each image with the estimated pose's
surface labels blended in and the true outline) and ``OUT/convergence_<product>.png`` (the loss
across levels and the pose transition of an in-process run on the first frame).

``--poses-bag OUT`` also writes what pose_node published, with the ground truth, into a bag
that ``c2f_bench_grasp --poses-bag`` replays in the simulated grasp cell.

Example (the README's demo): ``c2f_demo --bags test/data/bags/* --out demo_report``
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

RATE_HZ = 0.5


def _listen(node, mask_topic: str):
    """Subscriptions recording arrival times: poses, diagnostics, masks (keyed by stamp)."""
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import Image

    from c2f_pose_ros.ros.conversions import stamp_seconds

    seen = {"pose": {}, "diag": {}, "mask": {}}

    def on_pose(m):
        seen["pose"][round(stamp_seconds(m.header), 6)] = (time.monotonic(), m)

    def on_diag(m):
        for st in m.status:
            if st.name.endswith("pose_node"):
                values = {kv.key: kv.value for kv in st.values}
                if "stamp" in values:
                    seen["diag"][round(float(values["stamp"]), 6)] = (st.level, st.message, values)

    def on_mask(m):
        seen["mask"].setdefault(round(stamp_seconds(m.header), 6), time.monotonic())

    subs = [node.create_subscription(PoseStamped, "pose", on_pose, 10),
            node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10),
            node.create_subscription(Image, mask_topic, on_mask, 10)]
    return seen, subs


def _overlay(rgb: np.ndarray, product, renderer, T_est, T_gt, camera) -> np.ndarray:
    """``rgb`` with the estimate's surface labels blended in and the true silhouette outlined (white)."""
    import cv2

    r = renderer
    out = rgb.astype(np.float32)
    if T_est is not None:
        est = r.render_labels(T_est, camera)
        color = product.palette[est].astype(np.float32)
        out = np.where(est[..., None] > 0, 0.45 * out + 0.55 * color, out)
    gt = (r.render_labels(T_gt, camera) > 0).astype(np.uint8)
    contours, _ = cv2.findContours(gt, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    out = np.ascontiguousarray(out.astype(np.uint8))
    cv2.drawContours(out, contours, -1, (255, 255, 255), 1)
    return out


def run_bag(bag: Path, out: Path, masks: str, mode: str, domain: int, timeout_s: float, log=print, rate_hz: float = RATE_HZ) -> list[dict]:
    """Replay one bag through the real nodes; one row per frame."""
    import cv2
    import rclpy
    from rclpy.node import Node

    from c2f_pose_ros.core.metrics import rotation_error_deg
    from c2f_pose_ros.products import load_product
    from c2f_pose_ros.rendering.raycast import LabelRenderer
    from c2f_pose_ros.ros.bag import read_bag
    from c2f_pose_ros.ros.conversions import camera_from_info, image_to_rgb, stamp_seconds, transform_from_pose
    from c2f_pose_ros.ros.processes import spin_until, start_node, stop_node

    frames = {}
    product_name, camera = None, None
    for topic, _, m in read_bag(bag):
        if topic == "/ground_truth/product":
            product_name = m.data
        elif topic == "/camera/color/camera_info":
            camera = camera_from_info(m)
        elif topic in ("/ground_truth/pose", "/camera/color/image_raw"):
            frames.setdefault(round(stamp_seconds(m.header), 6), {})[topic] = m
    if product_name is None or camera is None:
        raise ValueError(f"{bag}: needs /ground_truth/product and /camera/color/camera_info")
    product = load_product(product_name)
    mask_topic = "ground_truth/surface_mask" if masks == "ground_truth" else "segmentation_node/surface_mask"
    rclpy.init(domain_id=domain)
    node = Node("c2f_demo")
    seen, _ = _listen(node, mask_topic)
    procs = []
    try:
        remaps = {"surface_mask": mask_topic, "camera_info": "camera/color/camera_info"}
        procs.append(start_node("pose_node", domain, {"product": product.name, "mode": mode, "min_confidence": 0.0}, remaps))
        if masks == "segmenter":
            procs.append(start_node("segmentation_node", domain, {"product": product.name}, {"image": "camera/color/image_raw"}))
        # The replay starts once pose_node (and segmentation_node) have loaded their models and are discovered.
        ready = lambda: node.count_publishers("pose") > 0 and (masks == "ground_truth" or node.count_publishers(mask_topic) > 0)  # noqa: E731
        if not spin_until(node, ready, 90.0, procs[0]):
            raise RuntimeError("pose_node did not come up")
        procs.append(start_node("frame_replay", domain, {"bag_path": str(bag), "rate_hz": rate_hz, "start_delay_s": 3.0}))
        spin_until(node, lambda: len(seen["pose"]) >= len(frames) and len(seen["diag"]) >= len(frames), timeout_s, procs[0])
    finally:
        outputs = [stop_node(p) for p in procs]
        node.destroy_node()
        rclpy.shutdown()
    if len(seen["pose"]) < len(frames):
        log(f"{bag}: {len(seen['pose'])} of {len(frames)} poses; what the nodes printed:")
        for text in outputs:
            log("\n".join("    " + line for line in text.strip().splitlines()[-8:]))
    rows, prev_pose_t = [], -np.inf
    renderer = LabelRenderer(product)
    (out / "overlays").mkdir(parents=True, exist_ok=True)
    for stamp, f in sorted(frames.items()):
        T_gt = transform_from_pose(f["/ground_truth/pose"].pose)
        got = seen["pose"].get(stamp)
        diag = seen["diag"].get(stamp)
        T_est = transform_from_pose(got[1].pose) if got else None
        row = {"product": product.name, "stamp": stamp, "published": got is not None,
               "_gt_msg": f["/ground_truth/pose"], "_pose_msg": got[1] if got else None}
        if T_est is not None:
            row.update(rot_deg=rotation_error_deg(T_est, T_gt, product.symmetry_transforms()),
                       trans_mm=1000 * float(np.linalg.norm(T_est[:3, 3] - T_gt[:3, 3])))
            if stamp in seen["mask"]:
                # From the mask's arrival, or from the previous pose if the node was still busy with it.
                row["latency_s"] = got[0] - max(seen["mask"][stamp], prev_pose_t)
            prev_pose_t = got[0]
        if diag is not None:
            row.update(confidence=float(diag[2].get("confidence", "nan")), estimator_s=float(diag[2].get("time_s", "nan")),
                       status=diag[1])
        img = f.get("/camera/color/image_raw")
        if img is not None:
            over = _overlay(image_to_rgb(img), product, renderer, T_est, T_gt, camera)
            cv2.imwrite(str(out / "overlays" / f"{product.name}_{stamp:.3f}.png"), cv2.cvtColor(over, cv2.COLOR_RGB2BGR))
        rows.append(row)
        log(_row_text(row))
    return rows


def _row_text(r: dict) -> str:
    def f(k, fmt):
        return format(r[k], fmt) if k in r and np.isfinite(r[k]) else "-"

    return (f"{r['product']:10s} {r['stamp']:8.3f} {f('rot_deg', '8.2f')} {f('trans_mm', '9.2f')} {f('confidence', '6.3f')} "
            f"{f('estimator_s', '8.2f')} {f('latency_s', '8.2f')}  {r.get('status', 'no pose published')}")


HEADER = f"{'product':10s} {'stamp':>8s} {'rot deg':>8s} {'trans mm':>9s} {'conf':>6s} {'est. s':>8s} {'latency':>8s}  status"


def convergence(bag: Path, out: Path) -> None:
    """An in-process estimate of the bag's first ground-truth mask, plotted (loss across levels, pose transition)."""
    from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
    from c2f_pose_ros.models.decoder_training import load_generator
    from c2f_pose_ros.ros.bag import read_bag
    from c2f_pose_ros.ros.conversions import camera_from_info, mask_from_image
    from c2f_pose_ros.tools.evaluate import convergence_plot

    first = {}
    for topic, _, m in read_bag(bag, ["/ground_truth/product", "/camera/color/camera_info", "/ground_truth/surface_mask"]):
        first.setdefault(topic, m)
    name = first["/ground_truth/product"].data
    est = CoarseToFineEstimator(load_generator(name), EstimatorConfig())
    res = est.estimate(mask_from_image(first["/ground_truth/surface_mask"]), camera_from_info(first["/camera/color/camera_info"]))
    convergence_plot(res, out / f"convergence_{name}.png", f"{name}, first frame")


def write_poses_bag(path: Path, rows: list[dict]) -> None:
    """The pose node's output beside the ground truth: ``/pose_node/pose``, ``/ground_truth/pose``, ``/ground_truth/product``.

    Frame ``i`` of all the bags is written at bag time ``i + 1`` seconds (the recordings' own
    stamps repeat from bag to bag), so a pose and its truth share their bag time.
    """
    from std_msgs.msg import String

    from c2f_pose_ros.ros.bag import BagWriter

    with BagWriter(path) as bag:
        for i, r in enumerate(rows):
            t_ns = (i + 1) * 1_000_000_000
            bag.write("/ground_truth/product", String(data=r["product"]), t_ns)
            bag.write("/ground_truth/pose", r["_gt_msg"], t_ns)
            if r["_pose_msg"] is not None:
                bag.write("/pose_node/pose", r["_pose_msg"], t_ns)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bags", type=Path, nargs="+", required=True, help="rosbag2 folders (c2f_record_bag's topics)")
    ap.add_argument("--out", type=Path, default=Path("demo_report"))
    ap.add_argument("--masks", choices=("ground_truth", "segmenter"), default="ground_truth",
                    help="pose_node's input: the bag's ground-truth surface labels, or segmentation_node on the RGB")
    ap.add_argument("--mode", choices=("continuous", "tracking"), default="continuous")
    ap.add_argument("--domain-id", type=int, default=77)
    ap.add_argument("--timeout-s", type=float, default=120.0, help="per bag")
    ap.add_argument("--rate-hz", type=float, default=RATE_HZ,
                    help="replay rate; slower than the estimator (~2-5 s per frame here) so that no frame is dropped")
    ap.add_argument("--poses-bag", type=Path, default=None,
                    help="also write what pose_node published, with the ground truth, into this new bag (for c2f_bench_grasp --poses-bag)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    print(HEADER)
    rows = []
    for bag in args.bags:
        rows += run_bag(bag, args.out, args.masks, args.mode, args.domain_id, args.timeout_s, rate_hz=args.rate_hz)
        convergence(bag, args.out)
    lat = [r["latency_s"] for r in rows if "latency_s" in r]
    est = [r["estimator_s"] for r in rows if "estimator_s" in r]
    summary = [f"frames: {len(rows)}, poses published: {sum(r['published'] for r in rows)}"]
    if lat:
        summary.append(f"mask-to-pose latency through the nodes: median {np.median(lat):.2f} s, p95 {np.percentile(lat, 95):.2f} s; "
                       f"estimator alone: median {np.median(est):.2f} s (transport and pairing: {np.median(lat) - np.median(est):+.3f} s)")
    for s in summary:
        print(s)
    text = ["# c2f_demo report", "", f"masks: {args.masks}, mode: {args.mode}", "", "```", HEADER, *map(_row_text, rows), "```", "", *summary, ""]
    (args.out / "report.md").write_text("\n".join(text))
    if args.poses_bag is not None:
        write_poses_bag(args.poses_bag, rows)
        print(f"poses bag: {args.poses_bag}")
    print(f"report: {args.out / 'report.md'}, overlays: {args.out / 'overlays'}")
    return 0 if rows and all(r["published"] for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
