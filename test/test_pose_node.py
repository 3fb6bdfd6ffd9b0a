"""pose_node as a real process over real DDS: poses from rendered masks, the service, bad input."""

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from ros_harness import ros_test_node, spin_until, start_node, stop_node
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header
from std_srvs.srv import Trigger

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, rotation_about
from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.ros.conversions import image_from_array, transform_from_pose

CAM = PinholeCamera.realsense_d435_color()
FAST = {"estimator.codebook_size": 300, "torch_threads": 2}


def _info(stamp, frame="camera_color_optical_frame"):
    m = CameraInfo(header=Header(stamp=stamp, frame_id=frame), width=CAM.width, height=CAM.height)
    m.k = [CAM.fx, 0.0, CAM.cx, 0.0, CAM.fy, CAM.cy, 0.0, 0.0, 1.0]
    m.d = [0.0] * 5
    m.distortion_model = "plumb_bob"
    return m


@pytest.fixture(scope="module")
def ros():
    with ros_test_node("pose_node_tester", 11) as r:
        yield r


class _Client:
    def __init__(self, node):
        self.node = node
        self.mask_pub = node.create_publisher(Image, "surface_mask", 10)
        self.info_pub = node.create_publisher(CameraInfo, "camera_info", 10)
        self.poses: list[PoseStamped] = []
        self.sub = node.create_subscription(PoseStamped, "pose", self.poses.append, 10)

    def send(self, mask, sec, frame="camera_color_optical_frame", info=True):
        stamp = rclpy.time.Time(seconds=sec).to_msg()
        if info:
            self.info_pub.publish(_info(stamp, frame))
        self.mask_pub.publish(image_from_array(mask, "mono8", Header(stamp=stamp, frame_id=frame)))

    def close(self):
        for e in (self.mask_pub, self.info_pub):
            self.node.destroy_publisher(e)
        self.node.destroy_subscription(self.sub)


def _connected(client, proc):
    return spin_until(client.node, lambda: client.mask_pub.get_subscription_count() > 0 and client.sub.get_publisher_count() > 0, 60, proc)


def test_continuous_mode_publishes_accurate_poses(ros):
    node, domain = ros
    proc = start_node("pose_node", domain, {"product": "sandwich", **FAST})
    client = _Client(node)
    try:
        assert _connected(client, proc), stop_node(proc)
        p = load_product("sandwich")
        r = LabelRenderer(p)
        truths = [make_transform(rotation_about([0.3, 1.0, 0.2], 0.9), [0.015, -0.01, 0.45]),
                  make_transform(rotation_about([1.0, 0.2, 0.0], 2.2), [-0.02, 0.02, 0.50])]
        for i, T in enumerate(truths):
            n0 = len(client.poses)
            client.send(r.render_labels(T, CAM), 100.0 + i)
            assert spin_until(node, lambda n0=n0: len(client.poses) > n0, 90, proc), stop_node(proc)
            msg = client.poses[-1]
            assert msg.header.frame_id == "camera_color_optical_frame"
            assert msg.header.stamp.sec == 100 + i
            T_est = transform_from_pose(msg.pose)
            e = per_axis_errors(T_est, T)
            assert rotation_error_deg(T_est, T) < 15.0, e
            assert e["tx_mm"] < 10 and e["ty_mm"] < 10 and e["tz_mm"] < 40, e
    finally:
        client.close()
        out = stop_node(proc)
    assert "Traceback" not in out, out


def test_on_demand_service_and_bad_input(ros, tmp_path):
    node, domain = ros
    # Start from the shipped parameter file, as the launch file does, with on-demand mode.
    import yaml
    from ament_index_python.packages import get_package_share_directory

    params = yaml.safe_load(open(f"{get_package_share_directory('c2f_pose_ros')}/config/pose_node.yaml"))
    params["pose_node"]["ros__parameters"].update({"mode": "on_demand", "estimator.codebook_size": 300, "torch_threads": 2})
    (tmp_path / "p.yaml").write_text(yaml.safe_dump(params))
    proc = start_node("pose_node", domain, params_file=tmp_path / "p.yaml")
    client = _Client(node)
    cli = node.create_client(Trigger, "/pose_node/estimate")
    try:
        assert _connected(client, proc), stop_node(proc)
        assert cli.wait_for_service(timeout_sec=30)
        p = load_product("sandwich")
        T = make_transform(rotation_about([0.0, 1.0, 0.3], 0.6), [0.0, 0.01, 0.46])
        mask = LabelRenderer(p).render_labels(T, CAM)
        # Without a request nothing is estimated.
        client.send(mask, 200.0)
        spin_until(node, lambda: False, 2.0)
        assert client.poses == []
        # Bad inputs: wrong encoding, wrong size for camera_info, garbage; no pose, the node stays up.
        bad = image_from_array(mask, "mono8", Header(stamp=rclpy.time.Time(seconds=201).to_msg(), frame_id="camera_color_optical_frame"))
        bad.encoding = "rgb8"
        future = cli.call_async(Trigger.Request())
        spin_until(node, lambda: False, 0.5)  # let the request reach the node first
        client.info_pub.publish(_info(bad.header.stamp))
        client.mask_pub.publish(bad)
        assert spin_until(node, future.done, 60, proc)
        assert not future.result().success and "could not be used" in future.result().message
        # A good mask answers with the pose and publishes it.
        future = cli.call_async(Trigger.Request())
        spin_until(node, lambda: False, 0.5)  # let the request reach the node first
        client.send(mask, 202.0)
        assert spin_until(node, future.done, 90, proc), stop_node(proc)
        res = future.result()
        assert res.success, res.message
        assert "q_xyzw" in res.message and len(client.poses) == 1
        # The silhouette gate is a run-time parameter: held above what this estimate's outline reaches (~0.98),
        # the same mask is answered as rejected, with the reason, and nothing is published.
        params = AsyncParameterClient(node, "/pose_node")
        assert params.wait_for_services(timeout_sec=30)
        done = params.set_parameters([Parameter("min_silhouette_iou", value=0.999)])
        assert spin_until(node, done.done, 30, proc) and all(r.successful for r in done.result().results)
        future = cli.call_async(Trigger.Request())
        spin_until(node, lambda: False, 0.5)
        client.send(mask, 203.0)
        assert spin_until(node, future.done, 90, proc), stop_node(proc)
        res = future.result()
        assert not res.success and "silhouette IoU" in res.message and "< 0.999" in res.message, res.message
        assert len(client.poses) == 1
        # A product farther than the decoder was trained for (0.36-0.58 m) is fitted there, but not published
        # (the silhouette bar back at the product's own, a negative value).
        done = params.set_parameters([Parameter("min_silhouette_iou", value=-1.0)])
        assert spin_until(node, done.done, 30, proc) and all(r.successful for r in done.result().results)
        far = LabelRenderer(p).render_labels(make_transform(T[:3, :3], [0.0, 0.01, 0.68]), CAM)
        future = cli.call_async(Trigger.Request())
        spin_until(node, lambda: False, 0.5)
        client.send(far, 204.0)
        assert spin_until(node, future.done, 90, proc), stop_node(proc)
        res = future.result()
        assert not res.success and "outside the decoder's 0.36-0.58 m" in res.message, res.message
        assert len(client.poses) == 1
        assert proc.poll() is None
    finally:
        node.destroy_client(cli)
        client.close()
        out = stop_node(proc)
    assert "Traceback" not in out, out


def test_a_product_added_from_a_mesh_is_estimated_without_training(ros, tmp_path):
    """c2f_add_product on a scanned-like mesh (noisy, finely subdivided: decimated by the exact
    generator), then pose_node with no weights for it: generator auto falls back to exact. A view of one
    face only, which its 180 deg turn shows alike, is not published: /diagnostics warns that it is ambiguous."""
    import shutil
    import subprocess

    import numpy as np
    import trimesh

    from c2f_pose_ros.products.model import load_product_folder

    mesh = trimesh.creation.box(extents=(130.0, 85.0, 45.0))  # millimetres, as scans often are
    for _ in range(3):
        mesh = mesh.subdivide()
    mesh.vertices += np.random.default_rng(0).normal(0, 0.15, mesh.vertices.shape)
    mesh.export(tmp_path / "scan.obj")
    out = subprocess.run([shutil.which("c2f_add_product"), "--mesh", str(tmp_path / "scan.obj"), "--name", "scanned_box", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    folder = tmp_path / "scanned_box"
    p = load_product_folder(folder)
    assert len(p.mesh.faces) == 768 and p.num_classes == 7
    node, domain = ros
    proc = start_node("pose_node", domain, {"product": str(folder), **FAST})
    client = _Client(node)
    diags = []
    diag_sub = node.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
    try:
        assert _connected(client, proc), stop_node(proc)
        T = make_transform(rotation_about([0.3, 1.0, 0.2], 0.8), [0.02, -0.01, 0.47])
        client.send(LabelRenderer(p).render_labels(T, CAM), 300.0)
        assert spin_until(node, lambda: len(client.poses) >= 1, 120, proc), stop_node(proc)
        est = transform_from_pose(client.poses[0].pose)
        S = p.symmetry_transforms()
        e = per_axis_errors(est, T, S)
        assert rotation_error_deg(est, T, S) < 3.0, e
        assert max(e["tx_mm"], e["ty_mm"]) < 2.0 and e["tz_mm"] < 5.0, e
        assert p.symmetries == ()
        one_face = make_transform(rotation_about([1.0, 0.0, 0.0], np.pi), [0.004, -0.003, 0.47])  # +z, 130 x 85 mm, faces the camera
        mask = LabelRenderer(p).render_labels(one_face, CAM)
        assert len(np.unique(mask[mask > 0])) == 1

        def ambiguous():
            for arr in diags:
                for st in arr.status:
                    kv = {v.key: v.value for v in st.values}
                    if kv.get("stamp", "").startswith("301.") and kv.get("ambiguous") == "true" and "ambiguous" in st.message:
                        return st.level == DiagnosticStatus.WARN
            return False

        client.send(mask, 301.0)
        assert spin_until(node, ambiguous, 120, proc), [s.message for a in diags for s in a.status]
        assert len(client.poses) == 1  # nothing published for it
    finally:
        node.destroy_subscription(diag_sub)
        client.close()
        out = stop_node(proc)
    assert "generator=exact" in out and "Traceback" not in out, out
