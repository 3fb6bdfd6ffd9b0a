"""segmentation_node: camera RGB -> surface labels (the segmenter network: lite0 or SegNet).

Subscribes ``image`` (sensor_msgs/Image: rgb8, bgr8, rgba8 or bgra8; anything else is rejected
with a throttled warning); publishes ``surface_mask`` (mono8 class ids at the image's size,
0 = background, the same header) and ``surface_mask/color`` (rgb8 overlay for RViz/Foxglove).
The network first sees the image through ``first_pass_squares`` squares of its short side spread
across it, resized to its input size (1: the centred square, the decoder's square view), then
squares around the product it found there, up to ``roi_passes`` of
them, each seen at the margins ``roi_margin_offsets`` (their probabilities averaged:
:class:`~c2f_pose_ros.models.segnet.Segmenter`); outside them the mask is background. With ``mirror``, every
view is averaged with its mirror image where the product is its own mirror image class for class (the cup
soup and lunchbox); with ``turns``, with its quarter turns where the product's segmenter gains from them (the
rice ball, sandwich and cup soup).
Inference runs on a worker thread and always takes the newest frame.
"""

from __future__ import annotations

import dataclasses
import threading
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import Image

from c2f_pose_ros.models.checkpoint import weights_path
from c2f_pose_ros.models.segnet import BACKGROUND_WEIGHT, FIRST_PASS_SQUARES, ROI_MARGIN_OFFSETS, ROI_PASSES, Segmenter, product_views
from c2f_pose_ros.models.segnet_training import TARGET_IOU, load_segmenter, recorded_iou
from c2f_pose_ros.products import load_product
from c2f_pose_ros.ros.conversions import image_from_array, image_to_rgb
from c2f_pose_ros.ros.mailbox import FrameWorker
from c2f_pose_ros.ros.params import ParamSpec, declare_from_config
from c2f_pose_ros.ros.runtime import run_node, stream_qos


@dataclass(frozen=True)
class SegmentationNodeConfig:
    """segmentation_node's settings."""

    product: str = "sandwich"
    weights_dir: str = ""
    image_reliability: str = "best_effort"
    qos_depth: int = 1
    overlay_alpha: float = 0.5
    first_pass_squares: int = FIRST_PASS_SQUARES
    roi_passes: int = ROI_PASSES
    background_weight: float = BACKGROUND_WEIGHT
    roi_margin_offsets: tuple[float, ...] = ROI_MARGIN_OFFSETS
    mirror: bool = True
    turns: bool = True
    torch_threads: int = 0


SPECS = {
    "product": ParamSpec("Product whose surfaces to segment; may change at run time."),
    "weights_dir": ParamSpec("Folder of <product>_segnet.pt weights; empty: the shipped ones.", read_only=True),
    "image_reliability": ParamSpec("QoS reliability of the image subscription (sensor data: best_effort).", read_only=True, choices=("best_effort", "reliable")),
    "qos_depth": ParamSpec("QoS history depth of the image subscription (1: the newest).", (1, 100), read_only=True),
    "overlay_alpha": ParamSpec("Opacity of the class colours in surface_mask/color.", (0.0, 1.0)),
    "first_pass_squares": ParamSpec("Squares of the image's short side the first pass looks through, spread from one end of the long side "
                                    "to the other in one batch (1: the centred square only, blind to the image's sides).", (1, 8)),
    "roi_passes": ParamSpec("Passes around the product at most per frame, each around the last one's labels, until the box stays put (1: one pass around the first pass's box).", (1, 10)),
    "background_weight": ParamSpec("Weight of p(background) against the surface classes' before the argmax (1: the network's softmax; the "
                                   "shipped weights' training favoured the product, 3 undoes it).", (0.1, 20.0)),
    "roi_margin_offsets": ParamSpec("Views of each pass around the product: its square grown by the network's margin plus each of these per "
                                    "side, their class probabilities averaged ([0.0]: one view; none may make the margin negative)."),
    "mirror": ParamSpec("Average every view with its left-right mirror image where the product is its own mirror image class for class "
                        "(the cup soup and lunchbox; twice the network's work; ignored for the sandwich and rice ball)."),
    "turns": ParamSpec("Average every view with its quarter, half and three-quarter turns where the product's segmenter gains from "
                       "them (its product.yaml segmenter_turns: the rice ball, sandwich and cup soup; four times the network's work, five with the mirror)."),
    "torch_threads": ParamSpec("CPU threads for inference (0: torch's default).", (0, 256), read_only=True),
}


def segmenter_weights(product: str, weights_dir: str = "") -> Path:
    """Path of a product's segmenter weights."""
    return weights_path(load_product(product), "segnet", weights_dir)


class SegmentationNode(Node):
    """Thin ROS layer over :class:`Segmenter`."""

    def __init__(self, **kwargs) -> None:
        super().__init__("segmentation_node", **kwargs)
        self.cfg = declare_from_config(self, SegmentationNodeConfig(), SPECS)
        if self.cfg.torch_threads:
            torch.set_num_threads(self.cfg.torch_threads)
        self._lock = threading.Lock()
        self._load(self.cfg.product)
        qos = stream_qos(self.cfg.image_reliability, self.cfg.qos_depth)
        self.create_subscription(Image, "image", self._on_image, qos)
        self.mask_pub = self.create_publisher(Image, "surface_mask", 10)
        self.color_pub = self.create_publisher(Image, "surface_mask/color", 10)
        self.add_on_set_parameters_callback(self._on_params)
        self._worker = FrameWorker(self, self._handle, "segmentation")
        self.get_logger().info(f"segmentation_node ready: product={self.product.name}")

    def _load(self, product: str) -> None:
        path = segmenter_weights(product, self.cfg.weights_dir)
        if not path.is_file():
            raise FileNotFoundError(f"no segmenter weights for {product!r} at {path}; train them with c2f_train_segmenter")
        p = load_product(product)
        net = load_segmenter(path, product=p)
        score = recorded_iou(path)
        if score is None or score < TARGET_IOU:
            self.get_logger().warning(
                f"segmenter weights {path.name} score held-out mean surface IoU {score if score is None else round(score, 3)} "
                f"(target {TARGET_IOU}): expect wrong face labels, and pose_node to reject many frames (see README)")
        with self._lock:
            self.product, self.segmenter = p, Segmenter(net, roi_passes=self.cfg.roi_passes, background_weight=self.cfg.background_weight,
                                                        margin_offsets=self.cfg.roi_margin_offsets,
                                                        first_pass_squares=self.cfg.first_pass_squares,
                                                        **product_views(p, self.cfg.mirror, self.cfg.turns))

    def _on_params(self, params) -> SetParametersResult:
        for prm in params:
            if prm.name == "roi_margin_offsets":
                try:
                    Segmenter.checked_margin_offsets(self.segmenter.cfg, prm.value)
                except ValueError as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
        for prm in params:
            if prm.name == "product" and prm.value != self.product.name:
                try:
                    self._load(prm.value)
                except (KeyError, FileNotFoundError, ValueError) as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
        runtime = ("product", "overlay_alpha", "first_pass_squares", "roi_passes", "background_weight", "roi_margin_offsets", "mirror", "turns")
        self.cfg = dataclasses.replace(self.cfg, **{p.name: tuple(p.value) if p.name == "roi_margin_offsets" else p.value
                                                   for p in params if p.name in runtime})
        with self._lock:
            self.segmenter.first_pass_squares = self.cfg.first_pass_squares
            self.segmenter.roi_passes = self.cfg.roi_passes
            self.segmenter.background_weight = self.cfg.background_weight
            self.segmenter.margin_offsets = self.cfg.roi_margin_offsets
            views = product_views(self.product, self.cfg.mirror, self.cfg.turns)
            self.segmenter.mirror, self.segmenter.turns = views["mirror"], views["turns"]
        return SetParametersResult(successful=True)

    def _on_image(self, msg: Image) -> None:
        self._worker.put(msg)

    def _handle(self, msg: Image) -> None:
        try:
            rgb = image_to_rgb(msg)
        except ValueError as exc:
            self.get_logger().warning(f"image rejected: {exc}", throttle_duration_sec=2.0)
            return
        with self._lock:
            seg, product = self.segmenter, self.product
        labels = seg.segment(rgb)
        self.mask_pub.publish(image_from_array(labels, "mono8", msg.header))
        if self.color_pub.get_subscription_count():
            a = self.cfg.overlay_alpha
            color = product.palette[labels].astype(np.float32)
            over = np.where(labels[..., None] > 0, (1 - a) * rgb + a * color, rgb).astype(np.uint8)
            self.color_pub.publish(image_from_array(over, "rgb8", msg.header))

    def destroy_node(self):
        self._worker.stop()
        return super().destroy_node()


def main(args=None) -> None:
    run_node(SegmentationNode, args, threads=2)


if __name__ == "__main__":
    main()
