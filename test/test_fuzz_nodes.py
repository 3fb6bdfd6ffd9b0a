"""Fuzzing the nodes' inputs over real DDS: they warn, publish nothing wrong, stay up and recover."""

import numpy as np
import pytest
import rclpy
import torch
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from ros_harness import ros_test_node, spin_until, start_node, stop_node
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, rotation_about
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.models.checkpoint import save_checkpoint
from c2f_pose_ros.models.segnet import SegNet, SegNetConfig
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.ros.conversions import image_from_array, transform_from_pose

CAM = PinholeCamera.realsense_d435_color()


@pytest.fixture(scope="module")
def ros():
    with ros_test_node("fuzzer", 53) as r:
        yield r


def _stamp(sec):
    return rclpy.time.Time(seconds=sec).to_msg()


def _info(sec, width=640, height=480, k=None):
    m = CameraInfo(header=Header(stamp=_stamp(sec), frame_id="cam"), width=width, height=height)
    m.k = k or [CAM.fx, 0.0, CAM.cx, 0.0, CAM.fy, CAM.cy, 0.0, 0.0, 1.0]
    m.d = [0.0] * 5
    return m


def _bad_masks(rng, sec):
    """(mask, camera_info) pairs a broken driver or a bad network could send."""
    def raw(enc, h, w, step, nbytes):
        return Image(header=Header(stamp=_stamp(sec), frame_id="cam"), encoding=enc, height=h, width=w, step=step, data=bytes(rng.integers(0, 255, nbytes, dtype=np.uint8)))

    return [
        (raw("rgb8", 480, 640, 1920, 640 * 480 * 3), _info(sec)),  # wrong encoding for a mask
        (raw("mono8", 480, 640, 100, 640 * 480), _info(sec)),  # step < width
        (raw("mono8", 480, 640, 640, 1000), _info(sec)),  # truncated data
        (raw("mono8", 0, 0, 0, 0), _info(sec)),  # empty
        (raw("mono8", 20000, 20000, 20000, 10), _info(sec)),  # huge
        (raw("mono8", 480, 640, 640, 640 * 480), _info(sec)),  # garbage class ids
        (raw("mono8", 240, 320, 320, 320 * 240), _info(sec)),  # camera_info says 640x480
        (raw("mono8", 480, 640, 640, 640 * 480), _info(sec, k=[0.0] * 9)),  # degenerate intrinsics
        (raw("mono8", 480, 640, 640, 640 * 480), _info(sec, k=[615.0, 0, 100.0, 0, 615.0, 239.5, 0, 0, 1])),  # another camera
    ]


def test_pose_node_survives_fuzz_and_bursts_then_recovers(ros):
    node, domain = ros
    mask_pub = node.create_publisher(Image, "surface_mask", 10)
    info_pub = node.create_publisher(CameraInfo, "camera_info", 10)
    poses = []
    sub = node.create_subscription(PoseStamped, "pose", poses.append, 10)
    statuses = []
    dsub = node.create_subscription(DiagnosticArray, "/diagnostics", lambda m: statuses.extend(m.status), 50)
    proc = start_node("pose_node", domain, {"product": "sandwich", "estimator.codebook_size": 200, "mask_reliability": "reliable", "qos_depth": 5})
    rng = np.random.default_rng(0)
    try:
        assert spin_until(node, lambda: mask_pub.get_subscription_count() > 0 and sub.get_publisher_count() > 0, 60, proc), stop_node(proc)
        for i, (mask, info) in enumerate(_bad_masks(rng, 10)):
            info_pub.publish(info)
            mask_pub.publish(mask)
            spin_until(node, lambda: False, 0.3)
            assert proc.poll() is None, f"pose_node died on bad input {i}"
        # A 100 Hz burst of empty masks: dropped or rejected, never queued up, never a pose.
        empty = image_from_array(np.zeros((480, 640), np.uint8), "mono8", Header(frame_id="cam"))
        for j in range(100):
            empty.header.stamp = _stamp(20 + j * 0.01)
            info_pub.publish(_info(20 + j * 0.01))
            mask_pub.publish(empty)
            spin_until(node, lambda: False, 0.01)
        spin_until(node, lambda: False, 2.0)
        assert poses == [], "a pose was published for bad input"
        # Masks whose camera_info never comes: each waits until the next replaces it, which says so on /diagnostics.
        for sec in (30, 31):
            empty.header.stamp = _stamp(sec)
            mask_pub.publish(empty)
        unmatched = lambda: any("no camera_info" in st.message and st.level == DiagnosticStatus.WARN  # noqa: E731
                                and {kv.key: kv.value for kv in st.values}["stamp"] == "30.000000" for st in statuses)
        assert spin_until(node, unmatched, 10, proc), [st.message for st in statuses[-5:]]
        # The next good frame gives a correct pose.
        p = load_product("sandwich")
        T = make_transform(rotation_about([0.3, 1.0, 0.2], 0.9), [0.015, -0.01, 0.45])
        info_pub.publish(_info(50))
        mask_pub.publish(image_from_array(LabelRenderer(p).render_labels(T, CAM), "mono8", Header(stamp=_stamp(50), frame_id="cam")))
        assert spin_until(node, lambda: len(poses) == 1, 90, proc), stop_node(proc)
        assert poses[0].header.stamp.sec == 50
        assert rotation_error_deg(transform_from_pose(poses[0].pose), T) < 15
    finally:
        for e in (mask_pub, info_pub):
            node.destroy_publisher(e)
        node.destroy_subscription(sub)
        node.destroy_subscription(dsub)
        out = stop_node(proc)
    assert "Traceback" not in out, out
    assert "frame dropped" in out


def test_segmentation_node_survives_fuzz(ros, tmp_path):
    node, domain = ros
    torch.manual_seed(0)
    cfg = SegNetConfig(product="sandwich", num_classes=7, input_px=64, architecture="segnet", channels=(8, 16))
    save_checkpoint(tmp_path / "sandwich_segnet.pt", SegNet(cfg).state_dict(), {"segnet": cfg.to_dict()}, half=True)
    pub = node.create_publisher(Image, "image", 10)
    masks = []
    sub = node.create_subscription(Image, "surface_mask", masks.append, 10)
    proc = start_node("segmentation_node", domain, {"weights_dir": str(tmp_path), "image_reliability": "reliable", "qos_depth": 5})
    rng = np.random.default_rng(1)
    try:
        assert spin_until(node, lambda: pub.get_subscription_count() > 0 and sub.get_publisher_count() > 0, 60, proc), stop_node(proc)
        bad = [m for m, _ in _bad_masks(rng, 5)][1:]  # the first is a well-formed rgb8 image
        for enc in ("mono8", "rgb16", "bgra8"):
            bad.append(Image(header=Header(stamp=_stamp(6), frame_id="cam"), encoding=enc, height=10, width=10, step=3, data=bytes(7)))
        for msg in bad:
            pub.publish(msg)
            spin_until(node, lambda: False, 0.2)
            assert proc.poll() is None
        good = image_from_array(rng.integers(0, 255, (480, 640, 3), dtype=np.uint8), "rgb8", Header(frame_id="cam"))
        for j in range(100):  # 100 Hz burst: the newest frame wins, the backlog is dropped
            good.header.stamp = _stamp(30 + j * 0.01)
            pub.publish(good)
            spin_until(node, lambda: False, 0.01)
        last = (good.header.stamp.sec, good.header.stamp.nanosec)  # the burst's final frame
        got = lambda: [(m.header.stamp.sec, m.header.stamp.nanosec) for m in masks]  # noqa: E731
        assert spin_until(node, lambda: last in got(), 60, proc), (got(), stop_node(proc))
        assert all(sec >= 30 for sec, _ in got()), f"a bad image produced a mask: {got()}"
        assert len(masks) < 100
    finally:
        node.destroy_publisher(pub)
        node.destroy_subscription(sub)
        out = stop_node(proc)
    assert "Traceback" not in out, out
