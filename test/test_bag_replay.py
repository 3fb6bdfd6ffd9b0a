"""frame_replay and the shipped bags, through real processes over real DDS."""

from pathlib import Path

import pytest
from diagnostic_msgs.msg import DiagnosticArray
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


def _check(name, msg, gt, max_deg=15.0, max_mm=(10.0, 10.0, 40.0)):
    T, T_gt = transform_from_pose(msg.pose), transform_from_pose(gt.pose)
    e = per_axis_errors(T, T_gt, load_product(name).symmetry_transforms())
    assert msg.header.frame_id == gt.header.frame_id
    assert rotation_error_deg(T, T_gt, load_product(name).symmetry_transforms()) < max_deg, (name, e)
    assert e["tx_mm"] < max_mm[0] and e["ty_mm"] < max_mm[1] and e["tz_mm"] < max_mm[2], (name, e)


# The RGB path's bar while the segmenter is short of its 0.90 IoU target (README, segmentation_node):
# no published estimate may be a failure as the evaluation counts them (> 30 deg), nor 30 mm off on an
# axis. (Session 21's sandwich weights publish its second frame 19.5 deg / 17 mm off at confidence 0.75.)
RGB_MAX_DEG, RGB_MAX_MM = 30.0, (30.0, 30.0, 30.0)


# The cup soup's bag runs through segmentation_node, pose_node and grasp_node in test_demo.py, under
# tighter per-frame bars than the RGB path's here; the other three products' bags run here (about 30 s each).
@pytest.mark.parametrize("name", [n for n in SHIPPED if n != "cupsoup" and (WEIGHTS_DIR / f"{n}_crop.pt").is_file()
                                  and (WEIGHTS_DIR / f"{n}_segnet.pt").is_file()])
def test_bag_through_the_nodes_matches_ground_truth(ros, name):
    """Replay a shipped bag into two pipelines at once, each at its default confidence gate: pose_node on
    the bag's ground-truth masks, and segmentation_node -> a second pose_node on its RGB (the deployed
    path, the shipped segmenter weights). The ground-truth path publishes every frame within 15 deg and
    10 / 10 / 40 mm; the RGB path answers every frame (a pose, or a rejection on /diagnostics), publishes
    at least one, and no failure (RGB_MAX_DEG, RGB_MAX_MM)."""
    node, domain = ros
    truth = _truth(BAGS / name)
    poses, rgb_poses, rgb_answers = [], [], {}
    subs = [node.create_subscription(PoseStamped, "pose", poses.append, 10),
            node.create_subscription(PoseStamped, "rgb/pose", rgb_poses.append, 10)]

    def on_diag(msg):
        for st in msg.status:
            if st.name == "c2f_pose_ros: pose_node_rgb":
                rgb_answers[round(float({kv.key: kv.value for kv in st.values}["stamp"]), 6)] = st.message

    subs.append(node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10))
    # The bags are 320x240 (small to ship): their masks are upsampled 4/3 into the 320 px view.
    info = {"camera_info": "camera/color/camera_info"}
    procs = [start_node("pose_node", domain, {"product": name, "estimator.codebook_size": 300},
                        remaps={"surface_mask": "ground_truth/surface_mask", **info}),
             start_node("pose_node", domain, {"product": name, "estimator.codebook_size": 300},
                        remaps={"__node": "pose_node_rgb", "surface_mask": "surface_mask", "pose": "rgb/pose", **info}),
             start_node("segmentation_node", domain, {"product": name}, remaps={"image": "camera/color/image_raw"})]
    try:
        up = lambda: subs[0].get_publisher_count() > 0 and subs[1].get_publisher_count() > 0 and node.count_publishers("surface_mask") > 0  # noqa: E731
        assert spin_until(node, up, 60, procs[0]), [stop_node(p) for p in procs]
        procs.append(start_node("frame_replay", domain, {"bag_path": str(BAGS / name), "rate_hz": 0.5, "start_delay_s": 5.0}))
        done = lambda: len(poses) >= len(truth) and len(rgb_answers) >= len(truth)  # noqa: E731
        assert spin_until(node, done, 180, procs[0]), [stop_node(p) for p in procs]
        for msg in poses:
            _check(name, msg, truth[stamp_seconds(msg.header)])
        for msg in rgb_poses:
            _check(name, msg, truth[stamp_seconds(msg.header)], RGB_MAX_DEG, RGB_MAX_MM)
        assert rgb_poses, rgb_answers
        assert set(rgb_answers) == {round(k, 6) for k in truth}
    finally:
        for sub in subs:
            node.destroy_subscription(sub)
        out = "".join(stop_node(p) for p in procs)
    assert "Traceback" not in out, out


def test_bag_on_demand_answers_with_the_next_frames_pose(ros):
    """pose_node in on_demand mode on a looping bag: nothing is published until ~/estimate, which answers
    with the pose of the next mask; the pose it publishes is that frame's, within the ground-truth bars."""
    node, domain = ros
    name = "lunchbox"
    truth = _truth(BAGS / name)
    poses = []
    sub = node.create_subscription(PoseStamped, "pose", poses.append, 10)
    cli = node.create_client(Trigger, "/pose_node/estimate")
    procs = [start_node("pose_node", domain, {"product": name, "mode": "on_demand", "estimator.codebook_size": 300},
                        remaps={"surface_mask": "ground_truth/surface_mask", "camera_info": "camera/color/camera_info"})]
    try:
        assert cli.wait_for_service(timeout_sec=60), stop_node(procs[0])
        procs.append(start_node("frame_replay", domain, {"bag_path": str(BAGS / name), "rate_hz": 2.0, "loop": True, "start_delay_s": 1.0}))
        spin_until(node, lambda: False, 4.0)
        assert poses == []  # masks arrive, but nobody asked
        for k in range(2):
            fut = cli.call_async(Trigger.Request())
            assert spin_until(node, fut.done, 90, procs[0]), [stop_node(p) for p in procs]
            assert fut.result().success and "q_xyzw" in fut.result().message, fut.result().message
            assert spin_until(node, lambda k=k: len(poses) > k, 10, procs[0])
        assert len(poses) == 2
        for msg in poses:
            _check(name, msg, truth[stamp_seconds(msg.header)])
    finally:
        node.destroy_subscription(sub)
        node.destroy_client(cli)
        out = "".join(stop_node(p) for p in procs)
    assert "Traceback" not in out, out
