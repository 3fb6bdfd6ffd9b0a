"""segmentation_node as a real process: encodings, headers, sizes, bad input, recovery."""

import numpy as np
import pytest
import rclpy
import torch
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from ros_harness import ros_test_node, spin_until, start_node, stop_node
from sensor_msgs.msg import Image
from std_msgs.msg import Header

from c2f_pose_ros.models.checkpoint import save_checkpoint
from c2f_pose_ros.models.segnet import SegNet, SegNetConfig
from c2f_pose_ros.products import load_product
from c2f_pose_ros.ros.conversions import image_from_array


@pytest.fixture(scope="module")
def ros():
    with ros_test_node("segmentation_tester", 37) as r:
        yield r


@pytest.fixture
def weights_dir(tmp_path):
    """Small (untrained) SegNets for the sandwich and cup soup: this test checks the node's I/O, not accuracy."""
    torch.manual_seed(0)
    for name in ("sandwich", "cupsoup"):
        p = load_product(name)
        cfg = SegNetConfig(product=name, num_classes=p.num_classes, input_px=64, architecture="segnet", channels=(8, 16))
        save_checkpoint(tmp_path / f"{name}_segnet.pt", SegNet(cfg).state_dict(), {"segnet": cfg.to_dict()}, half=True)
    return tmp_path


def _img(encoding, h=48, w=64, channels=3, sec=1):
    hdr = Header(stamp=rclpy.time.Time(seconds=sec).to_msg(), frame_id="cam")
    data = np.random.default_rng(sec).integers(0, 255, (h, w, channels), dtype=np.uint8)
    return image_from_array(data if channels > 1 else data[..., 0], encoding, hdr)


def test_masks_keep_the_header_and_size_and_bad_images_are_dropped(ros, weights_dir):
    node, domain = ros
    pub = node.create_publisher(Image, "camera/image", 10)
    masks, colors = [], []
    s1 = node.create_subscription(Image, "surface_mask", masks.append, 10)
    s2 = node.create_subscription(Image, "surface_mask/color", colors.append, 10)
    proc = start_node("segmentation_node", domain, {"product": "sandwich", "weights_dir": str(weights_dir), "image_reliability": "reliable"},
                      remaps={"image": "camera/image"})
    try:
        assert spin_until(node, lambda: pub.get_subscription_count() > 0 and s1.get_publisher_count() > 0, 60, proc), stop_node(proc)
        good = [_img("rgb8", sec=1), _img("bgra8", channels=4, sec=2), _img("bgr8", h=72, w=64, sec=3)]
        bad = [_img("mono16", channels=2, sec=10), _img("rgb8", sec=11), _img("yuv422", channels=2, sec=12)]
        bad[1].step = 10  # wrong step
        # The node works on the newest frame and drops a backlog, so each good frame is sent once the previous
        # one's mask is back (a first inference can take a second while oneDNN builds its kernels).
        for msg, masks_after in ((good[0], 1), (bad[0], 0), (good[1], 2), (bad[1], 0), (bad[2], 0), (good[2], 3)):
            pub.publish(msg)
            if masks_after:
                assert spin_until(node, lambda k=masks_after: len(masks) >= k, 30, proc), stop_node(proc)
            else:
                spin_until(node, lambda: False, 0.4)
        spin_until(node, lambda: False, 0.5)
        assert [m.header.stamp.sec for m in masks] == [1, 2, 3]  # the bad ones published nothing
        for m, g in zip(masks, good):
            assert m.encoding == "mono8" and (m.width, m.height) == (g.width, g.height) and m.header.frame_id == "cam"
            assert max(m.data) < 7
        assert colors and colors[0].encoding == "rgb8"
        # roi_passes is a run-time parameter within 1..10: 3 is taken and the next frame is segmented with it, 0 is refused.
        params = AsyncParameterClient(node, "/segmentation_node")
        assert params.wait_for_services(timeout_sec=30)
        for value, ok in ((3, True), (0, False)):
            done = params.set_parameters([Parameter("roi_passes", value=value)])
            assert spin_until(node, done.done, 30, proc) and done.result().results[0].successful is ok
        got = params.get_parameters(["roi_passes"])
        assert spin_until(node, got.done, 30, proc) and got.result().values[0].integer_value == 3
        # So is background_weight, within 0.1..20.
        for value, ok in ((1.0, True), (0.0, False)):
            done = params.set_parameters([Parameter("background_weight", value=value)])
            assert spin_until(node, done.done, 30, proc) and done.result().results[0].successful is ok
        # And first_pass_squares, within 1..8 (1: the centred square only).
        for value, ok in ((1, True), (0, False)):
            done = params.set_parameters([Parameter("first_pass_squares", value=value)])
            assert spin_until(node, done.done, 30, proc) and done.result().results[0].successful is ok
        # And roi_margin_offsets, the views of a pass: one view is taken, a negative margin (0.2 - 0.5) refused.
        for value, ok in (([0.0], True), ([0.0, -0.5], False)):
            done = params.set_parameters([Parameter("roi_margin_offsets", value=value)])
            assert spin_until(node, done.done, 30, proc) and done.result().results[0].successful is ok
        got = params.get_parameters(["roi_margin_offsets"])
        assert spin_until(node, got.done, 30, proc) and list(got.result().values[0].double_array_value) == [0.0]
        pub.publish(_img("rgb8", sec=4))
        assert spin_until(node, lambda: len(masks) >= 4, 30, proc), stop_node(proc)
        assert masks[-1].header.stamp.sec == 4
        # The sandwich's views so far were averaged with their quarter turns (turns, on by default, and its
        # product.yaml's segmenter_turns); then without. The cup soup, its own mirror image, is segmented with each
        # view and its mirror (mirror, on by default), then without; product, turns and mirror change at run time.
        changes = ([Parameter("turns", value=False)], [Parameter("product", value="cupsoup")], [Parameter("mirror", value=False)])
        for k, change in enumerate(changes, 5):
            done = params.set_parameters(change)
            assert spin_until(node, done.done, 30, proc) and done.result().results[0].successful
            pub.publish(_img("rgb8", sec=k))
            assert spin_until(node, lambda k=k: len(masks) >= k, 30, proc), stop_node(proc)
            assert masks[-1].header.stamp.sec == k and max(masks[-1].data) < 7
        assert proc.poll() is None
    finally:
        node.destroy_publisher(pub)
        node.destroy_subscription(s1)
        node.destroy_subscription(s2)
        out = stop_node(proc)
    assert "Traceback" not in out, out
    assert "image rejected" in out
    assert "score held-out mean surface IoU None" in out  # never evaluated: the node says so


def test_missing_weights_is_a_clear_error(ros, tmp_path):
    node, domain = ros
    proc = start_node("segmentation_node", domain, {"product": "riceball", "weights_dir": str(tmp_path)})
    proc.wait(timeout=60)
    out = stop_node(proc)
    assert proc.returncode != 0 and "c2f_train_segmenter" in out and "Traceback" not in out
