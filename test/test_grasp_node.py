"""grasp_node as a real process over real DDS, on the simulated UR5e: pick-and-place, refusals, abort."""

import pytest
from geometry_msgs.msg import PoseStamped
from ros_harness import ros_test_node, spin_until, start_node, stop_node
from sensor_msgs.msg import CameraInfo, JointState
from std_msgs.msg import Header, String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.plan import resting_pose
from c2f_pose_ros.products import load_product
from c2f_pose_ros.ros.conversions import pose_stamped

CAM = PinholeCamera.realsense_d435_color()
CELL = CellConfig()
FRAME = "camera_color_optical_frame"


@pytest.fixture(scope="module")
def ros():
    with ros_test_node("grasp_node_tester", 31) as r:
        yield r


def _info():
    m = CameraInfo(header=Header(frame_id=FRAME), width=CAM.width, height=CAM.height)
    m.k = [CAM.fx, 0.0, CAM.cx, 0.0, CAM.fy, CAM.cy, 0.0, 0.0, 1.0]
    m.d, m.distortion_model = [0.0] * 5, "plumb_bob"
    return m


def _call(node, cli, proc, timeout_s=60.0, attempts=1):
    """Call a Trigger service and wait for its answer. ``attempts`` > 1 only for calls that change nothing:
    the first call after ``wait_for_service`` can lose its response while DDS still matches the
    client's reply reader (seen once in a loaded full run: no answer in 60 s; alone it takes < 1 s)."""
    for _ in range(attempts):
        fut = cli.call_async(Trigger.Request())
        if spin_until(node, fut.done, timeout_s / attempts, proc):
            return fut.result()
    raise AssertionError(f"no answer in {timeout_s:.0f} s ({attempts} calls)")


def test_pick_and_place_in_sim_with_state_and_plan(ros):
    node, domain = ros
    p = load_product("sandwich")
    T_base_obj = resting_pose(p, p.class_id("front"), CELL.picking_area_xy_m, 0.5, 0.0)  # front face down: one re-grasp
    pose_msg = pose_stamped(invert_transform(CELL.T_base_cam) @ T_base_obj, Header(frame_id=FRAME))
    proc = start_node("grasp_node", domain, {"product": "sandwich", "sim": "true", "sim_time_scale": 0.0})
    states, plans = [], []
    pose_pub = node.create_publisher(PoseStamped, "pose", 10)
    info_pub = node.create_publisher(CameraInfo, "camera_info", 10)
    joints = []
    subs = [node.create_subscription(String, "/grasp_node/state", lambda m: states.append(m.data), 50),
            node.create_subscription(MarkerArray, "/grasp_node/plan", plans.append, 10),
            node.create_subscription(JointState, "joint_states", joints.append, 10)]
    pick = node.create_client(Trigger, "/grasp_node/pick_and_place")
    abort = node.create_client(Trigger, "/grasp_node/abort")
    try:
        assert pick.wait_for_service(timeout_sec=60) and abort.wait_for_service(timeout_sec=10)
        # No pose yet: a clear refusal, no motion (so it may be asked again).
        res = _call(node, pick, proc, timeout_s=90.0, attempts=3)
        assert not res.success and "no pose" in res.message
        assert spin_until(node, lambda: pose_pub.get_subscription_count() > 0 and subs[0].get_publisher_count() > 0, 30, proc)
        for _ in range(5):
            pose_pub.publish(pose_msg)
            info_pub.publish(_info())
            spin_until(node, lambda: False, 0.2)
        res = _call(node, pick, proc)
        assert res.success, res.message
        assert "re-grasps: 1" in res.message and "back -> front" in res.message
        assert spin_until(node, lambda: "done" in states and plans, 10, proc)
        assert any("re-grasp 1: wait for vacuum" in s for s in states) and any("shelf: place" in s for s in states)
        assert len(plans[-1].markers) == 5 and plans[-1].markers[0].header.frame_id == "base"
        # The simulated arm ended at home, and says so on joint_states.
        joints.clear()  # those so far include the ones published during the run
        assert spin_until(node, lambda: len(joints) > 2, 5, proc)
        assert list(joints[-1].position) == pytest.approx(list(CELL.home_joints_rad), abs=1e-6)
        assert joints[-1].name[0] == "shoulder_pan_joint"
        res = _call(node, abort, proc)
        assert res.success and "nothing to abort" in res.message
        # A pose the arm cannot reach: refused before any motion.
        far = resting_pose(p, p.class_id("back"), (1.6, 0.0), 0.0, 0.0)
        pose_pub.publish(pose_stamped(invert_transform(CELL.T_base_cam) @ far, Header(frame_id=FRAME)))
        spin_until(node, lambda: False, 0.5)
        res = _call(node, pick, proc)
        assert not res.success and "no plan" in res.message
    finally:
        out = stop_node(proc)
    assert "Traceback" not in out, out


def test_sim_with_a_bag_replays_it_and_judges_against_its_ground_truth(ros, tmp_path):
    """sim:=true bag_path:=...: the node replays the bag (camera_info, ground truth) in-process and
    the simulated seal is judged against the bag's ground-truth pose, not against our estimate."""
    from c2f_pose_ros.ros.bag import BagWriter
    from c2f_pose_ros.tools.record_bag import camera_info_msg

    node, domain = ros
    p = load_product("lunchbox")
    T_true = resting_pose(p, p.class_id("bottom"), CELL.picking_area_xy_m, 0.2, 0.0)
    T_cam_true = invert_transform(CELL.T_base_cam) @ T_true
    bag = tmp_path / "cell_bag"
    with BagWriter(bag) as w:
        for k in range(40):  # 4 s of frames at 10 Hz
            header = Header(frame_id=FRAME)
            header.stamp.sec, header.stamp.nanosec = 1, 100_000_000 * (k % 10)
            w.write("/camera/color/camera_info", camera_info_msg(CAM, header), 1_000_000_000 + 100_000_000 * k)
            w.write("/ground_truth/pose", pose_stamped(T_cam_true, header), 1_000_000_000 + 100_000_000 * k)
    proc = start_node("grasp_node", domain, {"product": "lunchbox", "sim": "true", "sim_time_scale": 0.0, "bag_path": str(bag),
                                             "loop": "true"},
                      remaps={"camera_info": "camera/color/camera_info"})
    pose_pub = node.create_publisher(PoseStamped, "pose", 10)
    pick = node.create_client(Trigger, "/grasp_node/pick_and_place")
    try:
        assert pick.wait_for_service(timeout_sec=60)
        assert spin_until(node, lambda: pose_pub.get_subscription_count() > 0, 30, proc)
        spin_until(node, lambda: False, 2.0)  # the replay reaches the node (camera_info, ground truth)
        # An estimate 3 cm too high: planned fine, but the cup stops short of the true lid.
        T_bad = T_cam_true.copy()
        T_bad[:3, 3] += 0.03 * CELL.table_up_cam
        for _ in range(3):
            pose_pub.publish(pose_stamped(T_bad, Header(frame_id=FRAME)))
            spin_until(node, lambda: False, 0.2)
        res = _call(node, pick, proc)
        assert not res.success and "no vacuum" in res.message, res.message
        for _ in range(3):
            pose_pub.publish(pose_stamped(T_cam_true, Header(frame_id=FRAME)))
            spin_until(node, lambda: False, 0.2)
        res = _call(node, pick, proc)
        assert res.success, res.message
    finally:
        out = stop_node(proc)
    assert "Traceback" not in out, out
