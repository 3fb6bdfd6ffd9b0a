"""pose_node: surface labels -> the product's 6D pose, by coarse-to-fine back-propagation through G.

Subscribes ``surface_mask`` (sensor_msgs/Image, mono8 class ids) and ``camera_info``, paired
by stamp; publishes ``pose`` (geometry_msgs/PoseStamped of the product in the camera optical
frame, stamp and frame_id of the mask's image), ``pose/marker`` (the product mesh at the
estimate) and ``/diagnostics``; serves ``~/estimate`` (std_srvs/Trigger). Modes:

* ``continuous``: estimate on every mask (the newest; a backlog is dropped, never queued);
* ``on_demand``: estimate only on the next mask after a ``~/estimate`` call, answered with the result;
* ``tracking``: like continuous, warm-started from the last pose while confidence holds.

Inference runs on a worker thread, so the executor keeps taking messages and service calls.
"""

from __future__ import annotations

import dataclasses
import threading
from collections import deque
from dataclasses import dataclass

import numpy as np
import torch
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import SetParametersResult
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.node import Node
from sensor_msgs.msg import CameraInfo, Image
from std_srvs.srv import Trigger
from visualization_msgs.msg import Marker

from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.estimation.estimator import (
    SILHOUETTE_MIN,
    CoarseToFineEstimator,
    EstimateResult,
    EstimatorConfig,
    silhouette_bar,
    silhouette_rejection,
)
from c2f_pose_ros.models.decoder_training import GENERATORS, load_generator
from c2f_pose_ros.products import load_product
from c2f_pose_ros.ros.conversions import camera_from_info, mask_from_image, pose_stamped, product_marker, stamp_seconds
from c2f_pose_ros.ros.mailbox import FrameWorker
from c2f_pose_ros.ros.params import ParamSpec, declare_from_config
from c2f_pose_ros.ros.runtime import run_node, stream_qos

MODES = ("continuous", "on_demand", "tracking")
RUNTIME_PARAMS = ("product", "mode", "min_confidence", "min_silhouette_iou", "stamp_tolerance_s", "estimate_timeout_s")


@dataclass(frozen=True)
class PoseNodeConfig:
    """pose_node's own settings (the estimator's are :class:`EstimatorConfig`)."""

    product: str = "sandwich"
    generator: str = "auto"
    weights_dir: str = ""
    mode: str = "continuous"
    stamp_tolerance_s: float = 0.02
    min_confidence: float = 0.6
    min_silhouette_iou: float = -1.0
    estimate_timeout_s: float = 30.0
    mask_reliability: str = "best_effort"
    qos_depth: int = 1
    torch_threads: int = 0


NODE_SPECS = {
    "product": ParamSpec("Product to estimate (a catalogue name or folder); may change at run time."),
    "generator": ParamSpec("G(q, t): learned (trained decoder), exact (soft rasteriser of the mesh, no weights) or auto "
                           "(learned where weights exist, else exact).", read_only=True, choices=GENERATORS),
    "weights_dir": ParamSpec("Folder of <product>_crop.pt decoder weights; empty: the shipped ones.", read_only=True),
    "mode": ParamSpec("When to estimate.", choices=MODES),
    "stamp_tolerance_s": ParamSpec("Most stamp difference between a mask and its camera_info, s.", (0.0, 10.0)),
    "min_confidence": ParamSpec("Estimates below this confidence are not published as poses.", (0.0, 1.0)),
    "min_silhouette_iou": ParamSpec("Estimates whose outline matches the mask's below this IoU (an occluded or mis-segmented mask) "
                                    f"are not published as poses (negative: the product's own bar, its product.yaml min_silhouette_iou, "
                                    f"else {SILHOUETTE_MIN}).", (-1.0, 1.0)),
    "estimate_timeout_s": ParamSpec("How long ~/estimate waits for a mask and its estimate, s.", (0.1, 600.0)),
    "mask_reliability": ParamSpec("QoS reliability of the surface_mask and camera_info subscriptions.", read_only=True, choices=("best_effort", "reliable")),
    "qos_depth": ParamSpec("QoS history depth of the subscriptions (1: always the newest).", (1, 100), read_only=True),
    "torch_threads": ParamSpec("CPU threads for inference (0: torch's default).", (0, 256), read_only=True),
}
ESTIMATOR_SPECS = {
    "preset": ParamSpec("Estimator preset: ours (default) or the paper's.", read_only=True, choices=("ours", "paper")),
    "num_starts": ParamSpec("Initial rotations (codebook picks or random).", (1, 200), read_only=True),
    "codebook_size": ParamSpec("Precomputed allocentric rotations for the starts (viewing directions when codebook_turns > 1; "
                               "0: random starts).", (0, 20000), read_only=True),
    "codebook_turns": ParamSpec("Turns about the viewing ray each codebook entry is scored at against the mask (1: the entries are "
                                "random rotations scored as they are).", (1, 360), read_only=True),
    "max_iters": ParamSpec("Most iterations per level 20/40/80/160/320 px.", read_only=True),
    "beam": ParamSpec("Hypotheses per level 20/40/80/160/320 px.", read_only=True),
    "retries": ParamSpec("Re-runs of a full estimate that comes out flagged, from the codebook's next-best starts.", (0, 5), read_only=True),
    "moment_match": ParamSpec("Before each level, correct each hypothesis's depth and position to the mask's silhouette area and centroid.", read_only=True),
    "flip_retry": ParamSpec("A result still flagged is searched again from itself turned 180/120/90 deg about each object axis.", read_only=True),
    "flip_check_ratio": ParamSpec("A result not doubted is still searched from its 180 deg turns that score below this multiple "
                                  "of its own Eq. 1 at 40 px (flip_check_level; scored through the codebook's linearisations, no network), from that level up (0: off).", (0.0, 100.0), read_only=True),
    "flip_nudge_deg": ParamSpec("Each close turn is also searched from itself turned by +- each of these angles (deg) about the "
                                "two object axes across its own (a face flip about an axis a few degrees off an object axis).", read_only=True),
    "target_blur_px": ParamSpec("Sigma in pixels of the Gaussian blur of the 320 px level's one-hot mask before Eq. 1 "
                                "(a segmenter's outline is a few pixels noisy; 0: hard labels; negative: with a learned decoder "
                                "1-2 px by the mask's outline roughness, 0 with the exact generator).", (-1.0, 10.0), read_only=True),
    "linear_trust_px": ParamSpec("Per level 20/40/80/160/320 px: with a learned decoder, the level's network is linearised around each "
                                 "hypothesis and relinearised once the pose has moved a point at the product's radius this many pixels "
                                 "(0: the network in every iteration there; all 0: 2-3x slower).", read_only=True),
    "lm_levels": ParamSpec("Levels (indices, 0..4 = 20..320 px) whose linearised hypotheses are optimised by Levenberg-Marquardt "
                           "(Gauss-Newton steps on Eq. 1, about half the iterations) instead of Adam.", read_only=True),
    "track_trust_px": ParamSpec("linear_trust_px of a tracking update, whose result is scored on its linearisation (kept tighter "
                                "than a search's; 0: the network in every iteration).", (0.0, 20.0), read_only=True),
    "finer_crop_below_px": ParamSpec("With a learned decoder, levels below this size warp the next finer crop (the decoder's most "
                                     "faithful image: 160), the others their own (cheaper).", (0, 640), read_only=True),
    "coarser_crop_from_px": ParamSpec("With a learned decoder, levels of this size and up warp the next coarser crop, sharing its "
                                      "linearisation (320, the default: the last level from the 160 px crop, 1.1-1.3x faster; 0: their own crops).", (0, 640), read_only=True),
    "exact_fallback_below": ParamSpec("A learned decoder's linearised estimate whose confidence stays below this is searched again with the network in "
                                      "every iteration (0: never); the bar falls to 0 as the mask's outline roughens (a rough "
                                      "mask lowers the confidence of right poses too).", (0.0, 1.0), read_only=True),
    "exact_hop_deg": ParamSpec("With the exact generator, a result is searched again from itself turned this many degrees both ways "
                               "about each object axis, the lower loss kept (0: off; about 1.5-2x the time).", (0.0, 90.0), read_only=True),
    "ambiguity_px_frac": ParamSpec("A full estimate whose 180 deg turn about an object axis (not a product symmetry) has the same "
                                   "labels at 160 px on all but this share of the pixels is flagged ambiguous (0: no check).", (0.0, 1.0), read_only=True),
    "reject_ambiguous": ParamSpec("An ambiguous estimate (a view the labels cannot tell from its 180 deg turn) is not published.", read_only=True),
    "distance_margin_m": ParamSpec("Estimates whose distance from the camera lies more than this outside the decoder's trained range "
                                   "(0.36-0.58 m for the shipped weights) are searched again and not published: the decoder never saw "
                                   "the product there (10: off; the exact generator is not checked).", (0.0, 10.0), read_only=True),
    "min_mask_px": ParamSpec("Fewer mask pixels in the 320 px view: no estimate.", (1, 100000), read_only=True),
    "track_iters": ParamSpec("Iterations of a tracking update.", (1, 200), read_only=True),
    "track_max_span_px": ParamSpec("A tracking update runs at 160 px, or at the finest coarser level where the product spans at most "
                                   "this many pixels (the lunchbox: 80 px, 2.8x faster; 0: always 160 px).", (0.0, 1000.0), read_only=True),
    "track_threads": ParamSpec("The most CPU threads a tracking update runs on (0: torch_threads'); its tensors are small, and on two "
                               "threads the lunchbox's updates took 2.5-3x as long as on one.", (0, 256), read_only=True),
    "track_chords": ParamSpec("A tracking update that leaves its trust region takes the decoder's crop at the new pose and keeps "
                              "its slopes (one network pose instead of three; lunchbox updates 1.5-1.9x faster).", read_only=True),
    "bf16": ParamSpec("Run the decoder under bfloat16 autocast where the CPU has bf16 instructions.", read_only=True),
}


class PoseNode(Node):
    """Thin ROS layer over :class:`CoarseToFineEstimator`."""

    def __init__(self, **kwargs) -> None:
        super().__init__("pose_node", **kwargs)
        self.cfg = declare_from_config(self, PoseNodeConfig(), NODE_SPECS)
        self.est_cfg = declare_from_config(self, EstimatorConfig(), ESTIMATOR_SPECS, prefix="estimator.")
        if self.cfg.torch_threads:
            torch.set_num_threads(self.cfg.torch_threads)
        self._lock = threading.Lock()
        self._load(self.cfg.product)
        self._infos: deque[CameraInfo] = deque(maxlen=50)
        self._pending_mask: Image | None = None
        self._request: dict | None = None

        qos = stream_qos(self.cfg.mask_reliability, self.cfg.qos_depth)
        inputs = MutuallyExclusiveCallbackGroup()
        self.create_subscription(Image, "surface_mask", self._on_mask, qos, callback_group=inputs)
        self.create_subscription(CameraInfo, "camera_info", self._on_info, qos, callback_group=inputs)
        self.pose_pub = self.create_publisher(PoseStamped, "pose", 10)
        self.marker_pub = self.create_publisher(Marker, "pose/marker", 10)
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_service(Trigger, "~/estimate", self._on_estimate, callback_group=ReentrantCallbackGroup())
        self.add_on_set_parameters_callback(self._on_params)
        self._worker = FrameWorker(self, self._handle, "pose_estimation")
        self.get_logger().info(f"pose_node ready: product={self.cfg.product}, mode={self.cfg.mode}, preset={self.est_cfg.preset}, "
                               f"generator={self.estimator.G.cfg.architecture}")

    # ------------------------------------------------------------------ model
    def _load(self, product: str) -> None:
        """Load product, decoder and estimator (raises on a missing product or weights)."""
        p = load_product(product)
        decoder = load_generator(p, self.cfg.generator, self.cfg.weights_dir)
        est = CoarseToFineEstimator(decoder, self.est_cfg)
        tris = p.mesh.triangles
        colors = p.palette[p.face_labels]
        with self._lock:
            self.product, self.estimator, self._mesh = p, est, (tris, colors)

    def _on_params(self, params) -> SetParametersResult:
        updates = {}
        for prm in params:
            if prm.name == "product" and prm.value != self.product.name:
                try:
                    self._load(prm.value)
                except (KeyError, FileNotFoundError, ValueError) as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
                self.get_logger().info(f"product changed to {prm.value}")
            elif prm.name == "mode":
                if prm.value not in MODES:
                    return SetParametersResult(successful=False, reason=f"mode must be one of {MODES}")
                self.estimator.reset_tracking()
            if prm.name in RUNTIME_PARAMS:
                updates[prm.name] = prm.value
        self.cfg = dataclasses.replace(self.cfg, **updates)
        return SetParametersResult(successful=True)

    # ------------------------------------------------------------------ inputs
    def _match_info(self, stamp: float) -> CameraInfo | None:
        best, best_dt = None, None
        for info in self._infos:
            dt = abs(stamp_seconds(info.header) - stamp)
            if best_dt is None or dt < best_dt:
                best, best_dt = info, dt
        if best is not None and best_dt <= self.cfg.stamp_tolerance_s:
            return best
        return None

    def _on_info(self, msg: CameraInfo) -> None:
        self._infos.append(msg)
        if self._pending_mask is not None:
            info = self._match_info(stamp_seconds(self._pending_mask.header))
            if info is not None:
                self._worker.put((self._pending_mask, info))
                self._pending_mask = None

    def _on_mask(self, msg: Image) -> None:
        if self.cfg.mode == "on_demand" and self._request is None:
            return
        info = self._match_info(stamp_seconds(msg.header))
        if info is None:
            old, self._pending_mask = self._pending_mask, msg  # wait for its camera_info (only the newest mask waits)
            if old is not None:
                reason = f"no camera_info within stamp_tolerance_s ({self.cfg.stamp_tolerance_s} s) of this mask before the next one"
                self.get_logger().warning(f"mask dropped: {reason}", throttle_duration_sec=2.0)
                self._diagnose(None, old.header, DiagnosticStatus.WARN, f"rejected: {reason}")
            return
        self._worker.put((msg, info))

    def _on_estimate(self, request, response):
        """Estimate on the next mask (in every mode) and answer with the result."""
        done = threading.Event()
        req = {"event": done, "result": None}
        self._request = req
        if not done.wait(self.cfg.estimate_timeout_s):
            self._request = None
            response.success = False
            response.message = f"no surface_mask with a matching camera_info within {self.cfg.estimate_timeout_s:.1f} s"
            return response
        res, msg = req["result"]
        response.success = res is not None and not self._rejection(res)
        response.message = self._describe(res, msg)
        return response

    # ------------------------------------------------------------------ work
    def _handle(self, item: tuple[Image, CameraInfo]) -> None:
        msg, info = item
        result = None
        try:
            result = self._process(msg, info)
        except Exception as exc:  # a bad frame must never stop the node
            if not self.context.ok():
                raise  # shutting down: the worker ends quietly
            self.get_logger().warning(f"frame dropped: {exc}", throttle_duration_sec=2.0)
            self._diagnose(None, msg.header, DiagnosticStatus.ERROR, f"rejected input: {exc}")
        finally:
            req = self._request
            if req is not None:
                self._request = None
                req["result"] = (result, str(msg.header.frame_id))
                req["event"].set()

    def _process(self, msg: Image, info: CameraInfo) -> EstimateResult | None:
        mask = mask_from_image(msg)
        camera = camera_from_info(info)
        if not (info.header.frame_id == msg.header.frame_id or not info.header.frame_id or not msg.header.frame_id):
            raise ValueError(f"mask frame {msg.header.frame_id!r} differs from camera_info frame {info.header.frame_id!r}")
        with self._lock:
            est, product, (tris, colors) = self.estimator, self.product, self._mesh
        res = est.estimate(mask, camera, track=self.cfg.mode == "tracking")
        reason = self._rejection(res)
        if not reason:
            self.pose_pub.publish(pose_stamped(res.T_cam_obj, msg.header))
            self.marker_pub.publish(product_marker(tris, colors, res.T_cam_obj, msg.header, ns=product.name))
            self._diagnose(res, msg.header, DiagnosticStatus.OK, "pose published")
        else:
            if self.cfg.mode == "tracking":
                est.reset_tracking()
            self.get_logger().warning(f"estimate rejected: {reason}", throttle_duration_sec=2.0)
            self._diagnose(res, msg.header, DiagnosticStatus.WARN, f"rejected: {reason}")
        return res

    def _rejection(self, res: EstimateResult) -> str:
        """Why ``res`` is not published as a pose ("" when it is): no pose, a distance outside the decoder's
        (``estimator.distance_margin_m``), the node's own ``min_confidence`` and ``min_silhouette_iou`` gates (the
        estimator's failure flag uses its own thresholds), or a view the labels cannot tell from its turn."""
        if not res.has_pose:
            return res.reason
        if not np.all(np.isfinite(res.T_cam_obj)):
            return "the pose is not finite"
        if not res.in_range:  # the estimator's verdict (its reason names the distance first)
            return res.reason
        if res.confidence < self.cfg.min_confidence:
            return f"confidence {res.confidence:.2f} < {self.cfg.min_confidence}"
        bar = self.cfg.min_silhouette_iou if self.cfg.min_silhouette_iou >= 0 else silhouette_bar(self.product)
        if reason := silhouette_rejection(res.iou, bar):
            return reason
        if res.ambiguous and self.estimator.cfg.reject_ambiguous:
            return res.reason
        return ""

    def _describe(self, res: EstimateResult | None, frame: str) -> str:
        if res is None:
            return "the mask could not be used (see /diagnostics)"
        t = res.T_cam_obj[:3, 3]
        q = matrix_to_quat(res.T_cam_obj[:3, :3])
        reason = self._rejection(res)
        state = f"rejected: {reason}" if reason else "ok"
        return (f"{state}; frame={frame} t=[{t[0]:.4f}, {t[1]:.4f}, {t[2]:.4f}] m q_xyzw=[{q[0]:.4f}, {q[1]:.4f}, {q[2]:.4f}, {q[3]:.4f}] "
                f"confidence={res.confidence:.3f} loss={res.loss:.4f} time={res.time_s:.2f}s")

    def _diagnose(self, res: EstimateResult | None, header, level, message: str) -> None:
        st = DiagnosticStatus(level=level, name=f"c2f_pose_ros: {self.get_name()}", message=message, hardware_id=self.product.name)
        values = {"frame_id": header.frame_id, "stamp": f"{stamp_seconds(header):.6f}", "dropped_frames": str(self._worker.slot.dropped),
                  "generator": self.estimator.G.cfg.architecture}
        if res is not None:
            values.update({"loss": f"{res.loss:.5f}", "iou": f"{res.iou:.4f}", "face_iou": f"{res.face_iou:.4f}",
                           "confidence": f"{res.confidence:.4f}", "ambiguous": str(res.ambiguous).lower(),
                           "iterations": str(sum(res.iterations.values())),
                           "time_s": f"{res.time_s:.4f}"})
            if res.has_pose and np.all(np.isfinite(res.T_cam_obj)):
                # The estimate itself, published or not (a rejected one can be inspected: c2f_demo scores it).
                t, q = res.T_cam_obj[:3, 3], matrix_to_quat(res.T_cam_obj[:3, :3])
                values.update({"t_m": " ".join(f"{v:.5f}" for v in t), "q_xyzw": " ".join(f"{v:.6f}" for v in q)})
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        arr = DiagnosticArray(status=[st])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(arr)

    def destroy_node(self):
        self._worker.stop()
        return super().destroy_node()


def main(args=None) -> None:
    run_node(PoseNode, args, threads=3)


if __name__ == "__main__":
    main()
