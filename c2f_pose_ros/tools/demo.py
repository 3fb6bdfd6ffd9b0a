"""The demo: recorded bags through the real nodes, a per-frame table and a report (``c2f_demo``).

For each bag, starts frame_replay, segmentation_node and pose_node as real processes on their own
ROS domain (``--masks ground_truth`` feeds pose_node the bag's true surface labels instead of
segmentation_node's), listens to what they publish, and matches every estimate to the bag's ground
truth by stamp. pose_node runs with its own confidence gate: a rejected estimate is not published,
and the table scores it from /diagnostics (which carry every estimate) and says why it was held
back. Then, unless ``--no-grasp``, grasp_node in sim (a real process too) is sent each published
pose with the frame's camera_info and ground truth and asked to ``~/pick_and_place``; the simulated
seal and shelf placement are judged against the truth, not against the estimate.

Prints per frame: product, rotation and translation error, confidence, the segmentation time (image
to mask, through DDS), the estimator's own time (from /diagnostics), the latency from the image (or,
when the node was still busy, from the previous pose) to the pose, pose_node's verdict and the
grasp's. Then medians and p95s: the latency minus the segmentation and estimator times is the
transport and pairing overhead.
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

from c2f_pose_ros.tools.record_bag import GT_MASK_TOPIC, GT_PRODUCT_TOPIC, IMAGE_TOPIC, INFO_TOPIC
from c2f_pose_ros.tools.record_bag import GT_POSE_TOPIC as TRUTH_TOPIC

RATE_HZ = 0.5


def _key(header) -> float:
    """A message's stamp as the key frames are matched by (seconds, rounded to the microsecond)."""
    from c2f_pose_ros.ros.conversions import stamp_seconds

    return round(stamp_seconds(header), 6)


def _listen(node, mask_topic: str):
    """Subscriptions recording arrival times (``time.monotonic()``): poses, diagnostics, images, masks (keyed by
    stamp), and ``answered_t``, when pose_node last answered."""
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import Image

    seen = {"pose": {}, "diag": {}, "image": {}, "mask": {}, "answered_t": 0.0}

    def on_pose(m):
        seen["pose"][_key(m.header)] = (time.monotonic(), m)

    def on_diag(m):
        for st in m.status:
            if st.name.endswith("pose_node"):
                values = {kv.key: kv.value for kv in st.values}
                if "stamp" in values:
                    seen["diag"][round(float(values["stamp"]), 6)] = (st.level, st.message, values)
                    seen["answered_t"] = time.monotonic()

    def on_image(m, kind):
        seen[kind].setdefault(_key(m.header), time.monotonic())

    subs = [node.create_subscription(PoseStamped, "pose", on_pose, 10),
            node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10),
            node.create_subscription(Image, IMAGE_TOPIC, lambda m: on_image(m, "image"), 10),
            node.create_subscription(Image, mask_topic, lambda m: on_image(m, "mask"), 10)]
    return seen, subs


def read_frames(bag: Path):
    """``(product, camera_info message, {stamp: {topic: message}})`` of a bag written by ``c2f_record_bag``."""
    from c2f_pose_ros.products import load_product
    from c2f_pose_ros.ros.bag import read_bag

    frames, product_name, info = {}, None, None
    for topic, _, m in read_bag(bag):
        if topic == GT_PRODUCT_TOPIC:
            product_name = m.data
        elif topic == INFO_TOPIC:
            info = info or m
            frames.setdefault(_key(m.header), {})[topic] = m
        elif topic in (TRUTH_TOPIC, IMAGE_TOPIC):
            frames.setdefault(_key(m.header), {})[topic] = m
    if product_name is None or info is None:
        raise ValueError(f"{bag}: needs {GT_PRODUCT_TOPIC} and {INFO_TOPIC}")
    frames = {k: f for k, f in frames.items() if TRUTH_TOPIC in f}
    return load_product(product_name), info, frames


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


def run_bag(bag: Path, out: Path, masks: str = "segmenter", mode: str = "continuous", domain: int = 77, timeout_s: float = 120.0,
            log=print, rate_hz: float = RATE_HZ, grasp: bool = True, pose_params: dict | None = None) -> list[dict]:
    """Replay one bag through the real nodes; one row per frame (see the module docstring).

    Args:
        masks: ``"segmenter"`` (segmentation_node on the bag's RGB) or ``"ground_truth"`` (the bag's labels).
        rate_hz: replay rate (frames per second); slower than the estimator, so that no frame is dropped.
        grasp: send each published pose through grasp_node in sim.
        pose_params: extra pose_node parameters (e.g. ``{"min_confidence": 0.0}``).
    """
    import cv2
    import rclpy
    from rclpy.node import Node

    from c2f_pose_ros.rendering.raycast import LabelRenderer
    from c2f_pose_ros.ros.conversions import camera_from_info, image_to_rgb
    from c2f_pose_ros.ros.processes import spin_until, start_node, stop_node

    product, info, frames = read_frames(bag)
    camera = camera_from_info(info)
    mask_topic = GT_MASK_TOPIC if masks == "ground_truth" else "surface_mask"
    rclpy.init(domain_id=domain)
    node = Node("c2f_demo")
    seen, _ = _listen(node, mask_topic)
    procs, outputs = [], []
    try:
        try:
            remaps = {"surface_mask": mask_topic, "camera_info": INFO_TOPIC}
            procs.append(start_node("pose_node", domain, {"product": product.name, "mode": mode, **(pose_params or {})}, remaps))
            if masks == "segmenter":
                procs.append(start_node("segmentation_node", domain, {"product": product.name}, {"image": IMAGE_TOPIC}))
            # The replay starts once pose_node (and segmentation_node) have loaded their models and are discovered.
            ready = lambda: node.count_publishers("pose") > 0 and (masks == "ground_truth" or node.count_publishers(mask_topic) > 0)  # noqa: E731
            if not spin_until(node, ready, 90.0, procs[0]):
                raise RuntimeError("pose_node did not come up")
            # (5 s: DDS discovery between the new replay and the nodes, under load; the tests wait as long)
            procs.append(start_node("frame_replay", domain, {"bag_path": str(bag), "rate_hz": rate_hz, "start_delay_s": 5.0}))
            # Tracking at camera rate drops frames by design: stop once the answers stop; otherwise wait for every frame.
            quiet_s = 8.0 if mode == "tracking" else np.inf
            spin_until(node, lambda: len(seen["diag"]) >= len(frames) or _quiet(seen, max(frames), quiet_s), timeout_s, procs[0])
        finally:
            outputs = [stop_node(p) for p in procs]
        if len(seen["diag"]) < len(frames):
            log(f"{bag}: an answer for {len(seen['diag'])} of {len(frames)} frames; what the nodes printed:")
            for text in outputs:
                log("\n".join("    " + line for line in text.strip().splitlines()[-8:]))
        rows = _score(product, frames, seen)
        if masks == "ground_truth":  # the replay's own masks: no segmentation time to show
            for row in rows:
                row.pop("seg_s", None)
        if grasp:
            grasp_in_sim(node, domain, product, info, frames, rows, log)
    finally:
        node.destroy_node()
        rclpy.shutdown()
    renderer = LabelRenderer(product)
    (out / "overlays").mkdir(parents=True, exist_ok=True)
    for row in rows:
        img = frames[row["stamp"]].get(IMAGE_TOPIC)
        if img is not None:
            over = _overlay(image_to_rgb(img), product, renderer, row["_T_est"], row["_T_gt"], camera)
            cv2.imwrite(str(out / "overlays" / f"{product.name}_{row['stamp']:.3f}.png"), cv2.cvtColor(over, cv2.COLOR_RGB2BGR))
        log(_row_text(row))
    return rows


def _quiet(seen: dict, last_stamp: float, quiet_s: float) -> bool:
    """The last frame's image came and nothing was answered for ``quiet_s``: the nodes dropped the frames they
    had no time for (tracking at camera rate), so no more answers will come."""
    if last_stamp not in seen["image"]:
        return False
    return time.monotonic() - max(seen["image"][last_stamp], seen["answered_t"]) > quiet_s


def _score(product, frames: dict, seen: dict) -> list[dict]:
    """One row per frame: the estimate (published, or rejected and read from /diagnostics) against the truth, and the times."""
    from c2f_pose_ros.core.geometry import make_transform, quat_to_matrix
    from c2f_pose_ros.core.metrics import rotation_error_deg
    from c2f_pose_ros.ros.conversions import transform_from_pose

    rows, prev_pose_t = [], -np.inf
    for stamp, f in sorted(frames.items()):
        T_gt = transform_from_pose(f[TRUTH_TOPIC].pose)
        got, diag = seen["pose"].get(stamp), seen["diag"].get(stamp)
        values = diag[2] if diag else {}
        T_est = transform_from_pose(got[1].pose) if got else None
        if T_est is None and "t_m" in values:  # rejected: the estimate as /diagnostics gave it
            T_est = make_transform(quat_to_matrix(np.array(values["q_xyzw"].split(), float)), np.array(values["t_m"].split(), float))
        row = {"product": product.name, "stamp": stamp, "published": got is not None, "_T_gt": T_gt, "_T_est": T_est,
               "_gt_msg": f[TRUTH_TOPIC], "_pose_msg": got[1] if got else None,
               "status": diag[1] if diag else "no answer from pose_node"}
        if T_est is not None:
            row.update(rot_deg=rotation_error_deg(T_est, T_gt, product.symmetry_transforms()),
                       trans_mm=1000 * float(np.linalg.norm(T_est[:3, 3] - T_gt[:3, 3])))
        t_image = seen["image"].get(stamp)
        if t_image is not None and stamp in seen["mask"] and seen["mask"][stamp] >= t_image:
            row["seg_s"] = seen["mask"][stamp] - t_image
        if got is not None:
            row["arrival_s"] = got[0]
            if t_image is not None:
                # From the image's arrival, or from the previous pose if the node was still busy with it.
                row["latency_s"] = got[0] - max(t_image, prev_pose_t)
            prev_pose_t = got[0]
        if "confidence" in values:
            row["confidence"] = float(values["confidence"])
        if "time_s" in values:
            row["estimator_s"] = float(values["time_s"])
        rows.append(row)
    return rows


def grasp_in_sim(node, domain: int, product, info, frames: dict, rows: list[dict], log=print) -> None:
    """Each published pose through grasp_node in sim (a real process): ``row["grasp"]`` gets its answer.

    Per frame the node is sent the frame's camera_info and ground truth (the simulated product's true
    pose) and the pose pose_node published, then asked to ``~/pick_and_place``.
    """
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import CameraInfo
    from std_srvs.srv import Trigger

    from c2f_pose_ros.ros.processes import spin_until, start_node, stop_node
    from c2f_pose_ros.ros.runtime import stream_qos

    todo = [r for r in rows if r["_pose_msg"] is not None]
    if not todo:
        return
    proc = start_node("grasp_node", domain, {"product": product.name, "sim": True, "sim_time_scale": 0.0}, {"camera_info": INFO_TOPIC})
    pose_pub = node.create_publisher(PoseStamped, "pose", stream_qos("reliable", 5))
    truth_pub = node.create_publisher(PoseStamped, TRUTH_TOPIC, stream_qos("reliable", 5))
    info_pub = node.create_publisher(CameraInfo, INFO_TOPIC, stream_qos("reliable", 1))
    pick = node.create_client(Trigger, "/grasp_node/pick_and_place")
    try:
        linked = lambda: min(p.get_subscription_count() for p in (pose_pub, truth_pub, info_pub)) > 0  # noqa: E731
        if not (pick.wait_for_service(timeout_sec=60) and spin_until(node, linked, 30, proc)):
            log(f"grasp_node did not come up:\n{stop_node(proc)}")
            return
        for row in todo:
            for _ in range(3):  # the node keeps the latest of each; resent in case discovery lost the first
                info_pub.publish(frames[row["stamp"]][INFO_TOPIC])
                truth_pub.publish(row["_gt_msg"])
                pose_pub.publish(row["_pose_msg"])
                spin_until(node, lambda: False, 0.1)
            fut = pick.call_async(Trigger.Request())
            if spin_until(node, fut.done, 60, proc) and fut.result() is not None:
                res = fut.result()
                row["grasp"] = res.message if res.success else "failed: " + res.message
                row["grasp_ok"] = bool(res.success)
            else:
                row["grasp"], row["grasp_ok"] = "failed: no answer from grasp_node", False
    finally:
        for ent in (pose_pub, truth_pub, info_pub):
            node.destroy_publisher(ent)
        node.destroy_client(pick)
        text = stop_node(proc)
    if "Traceback" in text:
        log(text)


def format_cell(value, fmt: str) -> str:
    """``value`` formatted with ``fmt`` (e.g. ``"+7.3f"``), or "-" at the same width when it is missing or not finite."""
    if value is not None and np.isfinite(value):
        return format(value, fmt)
    return format("-", ">" + fmt.split(".")[0].lstrip("+"))


def _row_text(r: dict) -> str:
    def f(k, fmt):
        return format_cell(r.get(k), fmt)

    text = (f"{r['product']:10s} {r['stamp']:8.3f} {f('rot_deg', '8.2f')} {f('trans_mm', '9.2f')} {f('confidence', '6.3f')} "
            f"{f('seg_s', '6.2f')} {f('estimator_s', '7.2f')} {f('latency_s', '8.2f')}  {r['status']}")
    return text + (f"  | {r['grasp']}" if "grasp" in r else "")


HEADER = (f"{'product':10s} {'stamp':>8s} {'rot deg':>8s} {'trans mm':>9s} {'conf':>6s} {'seg s':>6s} {'est. s':>7s} {'latency':>8s}"
          "  pose_node (rejected: errors of the estimate held back)  | grasp_node in sim")


def summarize(rows: list[dict]) -> list[str]:
    """Counts, errors of the published poses, the times (median, p95) and the grasps, as lines of text."""

    def stat(key, published_only=True):
        v = [r[key] for r in rows if key in r and (r["published"] or not published_only)]
        return f"median {np.median(v):.2f} s, p95 {np.percentile(v, 95):.2f} s" if v else "-"

    pub = [r for r in rows if r["published"]]
    lines = [f"frames: {len(rows)}, poses published: {len(pub)}, rejected by pose_node: "
             f"{sum(1 for r in rows if not r['published'] and 'rot_deg' in r)}, no answer: {sum(1 for r in rows if 'rot_deg' not in r)}"]
    if pub:
        rot, tr = [r["rot_deg"] for r in pub], [r["trans_mm"] for r in pub]
        lines.append(f"published poses: rotation error median {np.median(rot):.2f} deg (max {max(rot):.2f}), "
                     f"translation error median {np.median(tr):.2f} mm (max {max(tr):.2f})")
        lines.append(f"image-to-pose latency through the nodes: {stat('latency_s')}; segmentation (image to mask): {stat('seg_s')}; "
                     f"estimator alone: {stat('estimator_s')}")
    grasped = [r for r in rows if "grasp_ok" in r]
    if grasped:
        lines.append(f"grasp_node in sim: {sum(r['grasp_ok'] for r in grasped)} of {len(grasped)} published poses picked and placed front-face-out")
    return lines


def convergence(bag: Path, out: Path) -> None:
    """An in-process estimate of the bag's first ground-truth mask, plotted (loss across levels, pose transition)."""
    from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
    from c2f_pose_ros.models.decoder_training import load_generator
    from c2f_pose_ros.ros.bag import read_bag
    from c2f_pose_ros.ros.conversions import camera_from_info, mask_from_image
    from c2f_pose_ros.tools.evaluate import convergence_plot

    first = {}
    for topic, _, m in read_bag(bag, [GT_PRODUCT_TOPIC, INFO_TOPIC, GT_MASK_TOPIC]):
        first.setdefault(topic, m)
    name = first[GT_PRODUCT_TOPIC].data
    est = CoarseToFineEstimator(load_generator(name), EstimatorConfig())
    res = est.estimate(mask_from_image(first[GT_MASK_TOPIC]), camera_from_info(first[INFO_TOPIC]))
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
            bag.write(GT_PRODUCT_TOPIC, String(data=r["product"]), t_ns)
            bag.write(TRUTH_TOPIC, r["_gt_msg"], t_ns)
            if r["_pose_msg"] is not None:
                bag.write("/pose_node/pose", r["_pose_msg"], t_ns)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bags", type=Path, nargs="+", required=True, help="rosbag2 folders (c2f_record_bag's topics)")
    ap.add_argument("--out", type=Path, default=Path("demo_report"))
    ap.add_argument("--masks", choices=("segmenter", "ground_truth"), default="segmenter",
                    help="pose_node's input: segmentation_node on the bag's RGB, or the bag's ground-truth surface labels")
    ap.add_argument("--mode", choices=("continuous", "tracking"), default="continuous")
    ap.add_argument("--no-grasp", action="store_true", help="skip grasp_node (sim)")
    ap.add_argument("--min-confidence", type=float, default=None, help="pose_node's min_confidence (default: the node's)")
    ap.add_argument("--domain-id", type=int, default=77)
    ap.add_argument("--timeout-s", type=float, default=120.0, help="per bag")
    ap.add_argument("--rate-hz", type=float, default=RATE_HZ,
                    help="replay rate; slower than the estimator (~1-5 s per frame here) so that no frame is dropped")
    ap.add_argument("--poses-bag", type=Path, default=None,
                    help="also write what pose_node published, with the ground truth, into this new bag (for c2f_bench_grasp --poses-bag)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    pose_params = {} if args.min_confidence is None else {"min_confidence": args.min_confidence}
    print(HEADER)
    rows = []
    for bag in args.bags:
        rows += run_bag(bag, args.out, args.masks, args.mode, args.domain_id, args.timeout_s, rate_hz=args.rate_hz,
                        grasp=not args.no_grasp, pose_params=pose_params)
        convergence(bag, args.out)
    summary = summarize(rows)
    for s in summary:
        print(s)
    text = ["# c2f_demo report", "", f"masks: {args.masks}, mode: {args.mode}", "", "```", HEADER, *map(_row_text, rows), "```", "", *summary, ""]
    (args.out / "report.md").write_text("\n".join(text))
    if args.poses_bag is not None:
        write_poses_bag(args.poses_bag, rows)
        print(f"poses bag: {args.poses_bag}")
    print(f"report: {args.out / 'report.md'}, overlays: {args.out / 'overlays'}")
    # Every frame answered (a pose, or a rejection that says why) and every grasp tried succeeded.
    return 0 if rows and all("rot_deg" in r for r in rows) and all(r.get("grasp_ok", True) for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
