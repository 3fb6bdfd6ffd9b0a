"""grasp_node: the estimated pose -> a validated suction pick-and-place on the UR5e (or the simulated arm).

Subscribes ``pose`` (geometry_msgs/PoseStamped of the product in the camera optical frame, from
pose_node) and ``camera_info``; serves ``~/pick_and_place`` (std_srvs/Trigger: plan from the
latest pose, check every waypoint, execute; answers when the run ends) and ``~/abort``
(std_srvs/Trigger: stop the current move, keep a held product); publishes ``~/state``
(std_msgs/String: every state of the plan's state machine), ``~/plan`` (MarkerArray in the
robot's ``base`` frame: the grasped faces' normals, suction points and the waypoints) and
``joint_states`` (sensor_msgs/JointState of the UR5e, from either backend).

``backend:=sim`` (or ``sim:=true``) runs the simulated UR5e; with ``bag_path`` it also replays the
bag's frames on the camera topics (an in-process frame_replay), and, when the bag has
``/ground_truth/pose``, the simulator uses that as the product's true pose (the seal and the
shelf placement are judged against it). ``backend:=ur_rtde`` drives a real UR5e at ``robot_ip``.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from dataclasses import dataclass

import numpy as np
from geometry_msgs.msg import Point, PoseStamped
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.node import Node
from rclpy.parameter import Parameter
from sensor_msgs.msg import CameraInfo, JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import Marker, MarkerArray

from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.executor import PlanExecutor
from c2f_pose_ros.grasping.plan import Plan, PlanningError, plan_pick_and_place
from c2f_pose_ros.grasping.robot import SafetyLimits
from c2f_pose_ros.grasping.sim import SimArm, SimWorld
from c2f_pose_ros.nodes.frame_replay import FrameReplay
from c2f_pose_ros.products import load_product
from c2f_pose_ros.ros.conversions import camera_from_info, transform_from_pose
from c2f_pose_ros.ros.params import ParamSpec, declare_from_config
from c2f_pose_ros.ros.runtime import run_node, stream_qos

BACKENDS = ("sim", "ur_rtde")


@dataclass(frozen=True)
class GraspNodeConfig:
    """grasp_node's own settings (the cell's are :class:`CellConfig`, the limits :class:`SafetyLimits`)."""

    product: str = "sandwich"
    backend: str = "sim"
    sim: bool = False
    sim_time_scale: float = 1.0
    bag_path: str = ""
    robot_ip: str = "192.168.1.10"
    base_frame: str = "base"
    policy: str = "fewest_regrasps"
    max_pose_age_s: float = 5.0
    suction_output: int = 0
    vacuum_input: int = 0
    vacuum_analog: bool = False
    vacuum_analog_threshold: float = 0.5
    move_timeout_s: float = 30.0
    joint_state_rate_hz: float = 10.0


NODE_SPECS = {
    "product": ParamSpec("Product to grasp (a shipped product or a folder added with c2f_add_product)."),
    "backend": ParamSpec("Robot backend.", choices=BACKENDS, read_only=True),
    "sim": ParamSpec("Shorthand for backend:=sim.", read_only=True),
    "sim_time_scale": ParamSpec("Simulated arm: wall-clock seconds per simulated second (0: instant).", (0.0, 10.0), read_only=True),
    "bag_path": ParamSpec("Simulation: a rosbag2 folder whose frames are replayed on the camera topics.", read_only=True),
    "robot_ip": ParamSpec("UR controller address (ur_rtde backend).", read_only=True),
    "base_frame": ParamSpec("frame_id of the robot's base frame in ~/plan markers (UR's base, z up)."),
    "policy": ParamSpec("First grasp: the paper's widest visible face, or the face needing the fewest re-grasps.",
                        choices=("fewest_regrasps", "widest")),
    "max_pose_age_s": ParamSpec("A pose older than this (receive time) is not used.", (0.1, 600.0)),
    "suction_output": ParamSpec("Standard digital output that switches the vacuum.", (0, 7), read_only=True),
    "vacuum_input": ParamSpec("Standard digital input (or analog input 0/1) of the vacuum sensor.", (0, 7), read_only=True),
    "vacuum_analog": ParamSpec("Read the vacuum sensor on an analog input instead of a digital one.", read_only=True),
    "vacuum_analog_threshold": ParamSpec("Analog vacuum reading (V or mA) at or above which the seal is OK.", (0.0, 24.0), read_only=True),
    "move_timeout_s": ParamSpec("Deadline per move; a move past it is stopped and the plan fails.", (1.0, 300.0), read_only=True),
    "joint_state_rate_hz": ParamSpec("Rate of joint_states from the backend (0: off).", (0.0, 125.0), read_only=True),
}
UR_JOINT_NAMES = ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint")
_CELL_DOC = {
    "camera_xyz_m": "T_base_cam translation (camera optical frame in UR's base frame), metres.",
    "camera_quat_xyzw": "T_base_cam rotation, quaternion x, y, z, w.",
    "tcp_offset": "T_flange_tcp as a UR pose [x, y, z, rx, ry, rz] (m, rad): the suction cup tip.",
    "tool_mass_kg": "Tool mass without a product.",
    "tool_cog_m": "Tool centre of gravity in the flange frame.",
    "cup_radius_m": "Suction cup radius.",
    "flange_radius_m": "Radius of the tool body behind the cup (table clearance of tilted tools).",
    "home_joints_rad": "Home joint configuration, radians.",
    "picking_area_xy_m": "Centre of the picking area on the table (base frame).",
    "station_xy_m": "Centre of the re-grasp station on the table (base frame).",
    "shelf_slot_xyz_m": "Shelf slot floor point under the product centre, at the shelf's front edge.",
    "shelf_aisle_dir": "Unit horizontal vector from the shelf towards the aisle.",
    "shelf_entry_m": "Start of a front-loading shelf approach, in front of the slot.",
    "shelf_top_clearance_m": "Free height above the slot for top loading (0: front loading only).",
    "approach_m": "Pre-grasp / pre-place distance along the face normal.",
    "press_m": "How far the cup is pressed past first contact.",
    "lift_m": "Straight lift after grasping, before the hold check.",
    "transit_z_m": "Height of transit poses.",
    "max_grasp_tilt_deg": "Most angle between the tool axis and straight down when grasping.",
    "max_place_tilt_deg": "Most angle between the tool axis and straight down when placing.",
    "joint_speed": "moveJ speed, rad/s.",
    "joint_acc": "moveJ acceleration, rad/s^2.",
    "linear_speed": "moveL speed between near poses, m/s.",
    "linear_acc": "moveL acceleration, m/s^2.",
    "approach_speed": "moveL speed into and out of contact, m/s.",
    "vacuum_timeout_s": "Wait for the vacuum-OK input.",
    "release_wait_s": "Wait after suction off before retreating.",
    "grasp_retries": "Extra grasp attempts after a vacuum failure.",
    "seal_normal_tol_deg": "Most angle between the cup axis and the surface under the rim for a seal (simulator; the planner keeps within half).",
    "seal_depth_tol_m": "Simulator: most press depth for a seal.",
    "contact_search_m": "Contact detection: how far past the planned press point an approach may go to find the surface (0: off).",
    "cup_compliance_m": "How far the cup lip bends to meet a curved surface (simulator; the planner keeps within half).",
}
CELL_SPECS = {k: ParamSpec(v, read_only=True) for k, v in _CELL_DOC.items()}
LIMIT_SPECS = {
    "workspace_min_m": ParamSpec("Lower corner of the box the TCP must stay in (base frame).", read_only=True),
    "workspace_max_m": ParamSpec("Upper corner of the box the TCP must stay in (base frame).", read_only=True),
    "table_z_m": ParamSpec("Table (and station) surface height in the base frame.", read_only=True),
    "table_clearance_m": ParamSpec("Least TCP height above the table.", (0.0, 0.2), read_only=True),
    "max_linear_speed_m_s": ParamSpec("Cap on moveL speed (ur_rtde allows 3).", (0.001, 1.5), read_only=True),
    "max_linear_acc_m_s2": ParamSpec("Cap on moveL acceleration.", (0.001, 75.0), read_only=True),
    "max_joint_speed_rad_s": ParamSpec("Cap on moveJ speed (ur_rtde allows 3.14).", (0.001, 1.57), read_only=True),
    "max_joint_acc_rad_s2": ParamSpec("Cap on moveJ acceleration.", (0.001, 20.0), read_only=True),
    "max_joint_step_rad": ParamSpec("Most joint turn between samples of a linear move (singularity guard).", (0.01, 3.14), read_only=True),
}


def declare_cell(node: Node) -> CellConfig:
    """The cell from the node's ``cell.*`` and ``limits.*`` parameters (validated by CellConfig)."""
    limits = declare_from_config(node, SafetyLimits(), LIMIT_SPECS, prefix="limits.")
    cell = declare_from_config(node, CellConfig(), CELL_SPECS, prefix="cell.")
    return dataclasses.replace(cell, limits=limits)


class GraspNode(Node):
    """Thin ROS layer over the planner, the executor and a backend."""

    def __init__(self, **kwargs) -> None:
        super().__init__("grasp_node", **kwargs)
        self.cfg = declare_from_config(self, GraspNodeConfig(), NODE_SPECS)
        self.cell = declare_cell(self)
        if self.cfg.sim:
            self.cfg = dataclasses.replace(self.cfg, backend="sim")
        self.product = load_product(self.cfg.product)
        self._lock = threading.Lock()
        self._pose: tuple[float, PoseStamped] | None = None
        self._truth: np.ndarray | None = None
        self._info: CameraInfo | None = None
        self._busy = False
        self.extra_nodes: list[Node] = []
        self.backend = self._make_backend()
        self.executor_ = PlanExecutor(self.backend, self.cell.grasp_retries, on_state=self._publish_state)

        inputs = MutuallyExclusiveCallbackGroup()
        qos = stream_qos("reliable", 5)
        self.create_subscription(PoseStamped, "pose", self._on_pose, qos, callback_group=inputs)
        self.create_subscription(CameraInfo, "camera_info", self._on_info, stream_qos("best_effort", 1), callback_group=inputs)
        self.create_subscription(PoseStamped, "ground_truth/pose", self._on_truth, qos, callback_group=inputs)
        self.state_pub = self.create_publisher(String, "~/state", 10)
        self.plan_pub = self.create_publisher(MarkerArray, "~/plan", 10)
        self.joint_pub = self.create_publisher(JointState, "joint_states", 10)
        if self.cfg.joint_state_rate_hz > 0:
            self.create_timer(1.0 / self.cfg.joint_state_rate_hz, self._publish_joints, callback_group=MutuallyExclusiveCallbackGroup())
        services = ReentrantCallbackGroup()
        self.create_service(Trigger, "~/pick_and_place", self._on_pick, callback_group=services)
        self.create_service(Trigger, "~/abort", self._on_abort, callback_group=services)
        if self.cfg.backend == "sim" and self.cfg.bag_path:
            self.extra_nodes.append(FrameReplay(parameter_overrides=[Parameter("bag_path", value=self.cfg.bag_path)]))
        self._publish_state("idle")
        self.get_logger().info(f"grasp_node ready: product={self.product.name}, backend={self.cfg.backend}")

    def _make_backend(self):
        if self.cfg.backend == "sim":
            return SimArm(self.cell, None, time_scale=self.cfg.sim_time_scale)
        from c2f_pose_ros.grasping.ur_backend import URRtdeBackend, VacuumSensor

        sensor = VacuumSensor(self.cfg.vacuum_input, self.cfg.vacuum_analog, self.cfg.vacuum_analog_threshold)
        be = URRtdeBackend(self.cfg.robot_ip, self.cell, self.cfg.suction_output, sensor, self.cfg.move_timeout_s,
                           log=self.get_logger().warning)
        be.connect()
        return be

    # ------------------------------------------------------------------ inputs
    def _on_pose(self, msg: PoseStamped) -> None:
        self._pose = (time.monotonic(), msg)

    def _on_info(self, msg: CameraInfo) -> None:
        self._info = msg

    def _on_truth(self, msg: PoseStamped) -> None:
        self._truth = self.cell.T_base_cam @ transform_from_pose(msg.pose)

    def _publish_joints(self) -> None:
        try:
            q = self.backend.joints()
        except Exception as exc:  # a lost connection: say so, do not stop the node
            self.get_logger().warning(f"joint states unavailable: {exc}", throttle_duration_sec=5.0)
            return
        msg = JointState(name=list(UR_JOINT_NAMES), position=[float(v) for v in q])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.joint_pub.publish(msg)

    def _publish_state(self, text: str) -> None:
        if self.context.ok():
            self.state_pub.publish(String(data=text))

    # ------------------------------------------------------------------ services
    def _on_abort(self, request, response):
        self.executor_.abort()
        response.success, response.message = True, "abort requested" if self._busy else "nothing to abort"
        return response

    def _on_pick(self, request, response):
        with self._lock:
            if self._busy:
                response.success, response.message = False, "a pick-and-place is already running"
                return response
            self._busy = True
        try:
            ok, message = self._pick()
        finally:
            self._busy = False
        response.success, response.message = ok, message
        return response

    def _pick(self) -> tuple[bool, str]:
        pose, info = self._pose, self._info
        if pose is None:
            return False, "no pose received on 'pose' yet"
        age = time.monotonic() - pose[0]
        if age > self.cfg.max_pose_age_s:
            return False, f"the latest pose is {age:.1f} s old (max_pose_age_s {self.cfg.max_pose_age_s})"
        if info is None:
            return False, "no camera_info received yet (needed to know which faces are visible)"
        T_cam_obj = transform_from_pose(pose[1].pose)
        if not np.all(np.isfinite(T_cam_obj)):
            return False, "the pose is not finite"
        T_base_obj = self.cell.T_base_cam @ T_cam_obj
        self._publish_state("planning")
        try:
            plan = plan_pick_and_place(self.product, T_base_obj, self.cell, T_cam_obj=T_cam_obj, camera=camera_from_info(info),
                                       policy=self.cfg.policy, q_start=self.backend.joints())
        except (PlanningError, ValueError) as exc:
            self._publish_state(f"failed: no plan: {exc}")
            return False, f"no plan: {exc}"
        self.plan_pub.publish(self._markers(plan))
        if isinstance(self.backend, SimArm):
            truth = self._truth if self._truth is not None else T_base_obj
            self.backend.world = SimWorld(self.product, truth, self.cell)
        report = self.executor_.run(plan)
        faces = " -> ".join(self.product.class_names[g.face.class_id] for g in plan.grasps)
        summary = f"{report.state}; grasps: {faces}; re-grasps: {plan.regrasps}; shelf: {plan.shelf_mode} loading"
        return report.ok, summary

    def _markers(self, plan: Plan) -> MarkerArray:
        out = MarkerArray()
        stamp = self.get_clock().now().to_msg()

        def marker(mid: int, kind: int, color, scale) -> Marker:
            m = Marker(ns="grasp_plan", id=mid, type=kind, action=Marker.ADD)
            m.header.frame_id, m.header.stamp = self.cfg.base_frame, stamp
            m.pose.orientation.w = 1.0
            m.scale.x, m.scale.y, m.scale.z = scale
            m.color.r, m.color.g, m.color.b, m.color.a = color
            return m

        path = marker(0, Marker.LINE_STRIP, (0.2, 0.6, 1.0, 1.0), (0.003, 0.0, 0.0))
        for s in plan.steps:
            if s.kind in ("movel", "movej", "approach"):
                T = s.T_base_tcp if s.T_base_tcp is not None else self.backend.kin.fk(s.q)
                path.points.append(Point(x=float(T[0, 3]), y=float(T[1, 3]), z=float(T[2, 3])))
        out.markers.append(path)
        for k, g in enumerate(plan.grasps):
            p = g.T_base_obj[:3, :3] @ g.point_obj + g.T_base_obj[:3, 3]
            n = g.T_base_obj[:3, :3] @ g.face.normal_obj
            arrow = marker(1 + 2 * k, Marker.ARROW, (1.0, 0.3, 0.1, 1.0), (0.004, 0.008, 0.01))
            arrow.points = [Point(x=float(a), y=float(b), z=float(c)) for a, b, c in (p + 0.08 * n, p)]
            cup = marker(2 + 2 * k, Marker.SPHERE, (0.1, 1.0, 0.3, 0.8), (2 * self.cell.cup_radius_m,) * 3)
            cup.pose.position = Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))
            out.markers += [arrow, cup]
        return out

    def destroy_node(self):
        self.executor_.abort()
        for n in self.extra_nodes:
            n.destroy_node()
        try:
            self.backend.close()
        except Exception as exc:
            self.get_logger().warning(f"closing the robot connection: {exc}")
        return super().destroy_node()


def main(args=None) -> None:
    run_node(GraspNode, args, threads=4)


if __name__ == "__main__":
    main()
