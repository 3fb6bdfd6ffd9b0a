"""frame_replay and the shipped bags, through real processes over real DDS."""

from pathlib import Path

import pytest
from geometry_msgs.msg import PoseStamped
from ros_harness import ros_test_node, spin_until, start_node, stop_node
from sensor_msgs.msg import Image
from std_srvs.srv import Trigger

from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
from c2f_pose_ros.models.checkpoint import WEIGHTS_DIR
from c2f_pose_ros.products import SHIPPED, load_product
from c2f_pose_ros.ros.bag import read_bag
from c2f_pose_ros.ros.conversions import stamp_seconds, transform_from_pose

BAGS = Path(__file__).resolve().parent / "data" / "bags"


@pytest.fixture(scope="module")
def ros():
    with ros_test_node("replay_tester", 23) as r:
        yield r


def _truth(bag):
    return {stamp_seconds(m.header): m for t, _, m in read_bag(bag, ["/ground_truth/pose"])}


def test_replay_publishes_the_recorded_frames_and_pauses(ros):
    node, domain = ros
    images, poses = [], []
    s1 = node.create_subscription(Image, "camera/color/image_raw", images.append, 10)
    s2 = node.create_subscription(PoseStamped, "ground_truth/pose", poses.append, 10)
    stop = node.create_client(Trigger, "/frame_replay/stop")
    proc = start_node("frame_replay", domain, {"bag_path": str(BAGS / "sandwich"), "rate_hz": 4.0, "loop": True, "start_delay_s": 2.0})
    try:
        assert spin_until(node, lambda: len(images) >= 4, 30, proc), stop_node(proc)
        recorded = {stamp_seconds(m.header): m for _, _, m in read_bag(BAGS / "sandwich", ["/camera/color/image_raw"])}
        # (a loaded machine may lose the very first frame to discovery: each one that came is checked)
        for msg in images:
            rec = recorded[stamp_seconds(msg.header)]
            assert msg.header == rec.header and bytes(msg.data) == bytes(rec.data)
        stamps = [stamp_seconds(m.header) for m in images]
        assert len(recorded) < 4 and len(set(stamps)) < len(stamps)  # looped
        assert poses and transform_from_pose(poses[0].pose).shape == (4, 4)
        assert stop.wait_for_service(timeout_sec=10)
        fut = stop.call_async(Trigger.Request())
        assert spin_until(node, fut.done, 10)
        spin_until(node, lambda: False, 0.6)
        n = len(images)
        spin_until(node, lambda: False, 1.5)
        assert len(images) == n, "frames kept coming after ~/stop"
    finally:
        node.destroy_subscription(s1)
        node.destroy_subscription(s2)
        node.destroy_client(stop)
        out = stop_node(proc)
    assert "Traceback" not in out, out


@pytest.mark.parametrize("name", [n for n in SHIPPED if (WEIGHTS_DIR / f"{n}_crop.pt").is_file()])
def test_bag_through_pose_node_matches_ground_truth(ros, name):
    """Replay a shipped bag's ground-truth masks into pose_node; every published pose is right."""
    node, domain = ros
    truth = _truth(BAGS / name)
    poses = []
    sub = node.create_subscription(PoseStamped, "pose", poses.append, 10)
    # The bags are 320x240 (small to ship): their masks are upsampled 4/3 into the 320 px view; the
    # default confidence gate holds (confidence 0.84-0.95 on these frames, session 8).
    pose_proc = start_node("pose_node", domain, {"product": name, "estimator.codebook_size": 300},
                           remaps={"surface_mask": "ground_truth/surface_mask", "camera_info": "camera/color/camera_info"})
    replay = None
    try:
        assert spin_until(node, lambda: sub.get_publisher_count() > 0, 60, pose_proc), stop_node(pose_proc)
        replay = start_node("frame_replay", domain, {"bag_path": str(BAGS / name), "rate_hz": 0.5, "start_delay_s": 5.0})
        assert spin_until(node, lambda: len(poses) >= len(truth), 180, pose_proc), stop_node(pose_proc)
        S = load_product(name).symmetry_transforms()
        for msg in poses:
            gt = truth[stamp_seconds(msg.header)]
            assert msg.header.frame_id == gt.header.frame_id
            T, T_gt = transform_from_pose(msg.pose), transform_from_pose(gt.pose)
            e = per_axis_errors(T, T_gt, S)
            assert rotation_error_deg(T, T_gt, S) < 15.0, (name, e)
            assert e["tx_mm"] < 10 and e["ty_mm"] < 10 and e["tz_mm"] < 40, (name, e)
    finally:
        node.destroy_subscription(sub)
        out = stop_node(pose_proc) + (stop_node(replay) if replay else "")
    assert "Traceback" not in out, out
