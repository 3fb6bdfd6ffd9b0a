"""The work cell: where the camera, the picking area, the re-grasp station and the shelf are.

All positions are in UR's ``base`` frame (z up, metres; see :mod:`c2f_pose_ros.grasping.robot`).
One frozen dataclass holds the whole set-up; the grasp node declares every field as a ROS
parameter, and the README's cell set-up section explains how to measure them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from c2f_pose_ros.core.geometry import look_at_rotation, make_transform, matrix_to_quat, pose_to_transform
from c2f_pose_ros.grasping.robot import SafetyLimits, transform_from_ur_pose


def _default_camera_quat() -> tuple[float, ...]:
    # Looking down at the picking area, tilted 20 deg towards +x, image up towards +x.
    f = np.array([np.sin(np.radians(20.0)), 0.0, -np.cos(np.radians(20.0))])
    return tuple(float(v) for v in matrix_to_quat(look_at_rotation(f, up_hint=(0.0, 0.0, 1.0))))


@dataclass(frozen=True)
class CellConfig:
    """The cell's geometry, tool, motion settings and I/O-independent thresholds.

    Attributes:
        camera_xyz_m / camera_quat_xyzw: ``T_base_cam`` of the camera *optical* frame (x right,
            y down, z forward), from a hand-eye calibration.
        tcp_offset: ``T_flange_tcp`` as a UR pose ``[x, y, z, rx, ry, rz]`` (m, rad): the cup tip.
        tool_mass_kg / tool_cog_m: the tool's payload without a product.
        cup_radius_m: suction cup radius (with the product's edge margin: the inset from a face's edge).
        flange_radius_m: radius of the tool flange/body behind the cup, for the table clearance of tilted tools.
        home_joints_rad: where every plan starts and ends.
        picking_area_xy_m: centre of the picking area on the table (for test placements).
        station_xy_m: centre of the re-grasp station on the table.
        shelf_slot_xyz_m: the slot's floor point under the product's centre, at the shelf's front edge.
        shelf_aisle_dir: unit horizontal vector from the shelf towards the aisle (where the front must face).
        shelf_entry_m: how far in front of the slot a front-loading approach starts.
        shelf_top_clearance_m: free height above the slot for top loading (0: front loading only).
        approach_m: distance of the pre-grasp/pre-place pose from the surface, along the normal.
        press_m: how far the cup is pressed past first contact.
        contact_search_m: contact detection: how far past the planned press point an approach may
            go looking for the surface (it stops at the first contact and presses ``press_m`` from
            there, so a product lower or farther than estimated is still sealed on); 0: off, the
            approach goes to the planned press point.
        lift_m: straight lift after grasping, before the hold check.
        transit_z_m: height of transit poses between the areas.
        max_grasp_tilt_deg / max_place_tilt_deg: most angle between the tool axis and straight down.
        joint_speed / joint_acc: moveJ transit (rad/s, rad/s^2).
        linear_speed / linear_acc: moveL between near poses (m/s, m/s^2).
        approach_speed: moveL into contact and out of it (m/s).
        vacuum_timeout_s: how long to wait for the vacuum-OK input.
        release_wait_s: wait after switching suction off before retreating.
        grasp_retries: extra grasp attempts after a vacuum failure.
        seal_normal_tol_deg / seal_depth_tol_m / cup_compliance_m: what the cup tolerates: the most
            angle between its axis and the surface under its rim (the bellows tilts the lip), press
            depth, and bend of the lip to meet a curved surface. The simulator's seal physics; the
            planner keeps within half the angle and the bend.
        limits: the safety limits every command is checked against.
    """

    camera_xyz_m: tuple[float, float, float] = (0.28, 0.0, 0.50)
    camera_quat_xyzw: tuple[float, float, float, float] = field(default_factory=_default_camera_quat)
    tcp_offset: tuple[float, ...] = (0.0, 0.0, 0.15, 0.0, 0.0, 0.0)
    tool_mass_kg: float = 0.6
    tool_cog_m: tuple[float, float, float] = (0.0, 0.0, 0.06)
    cup_radius_m: float = 0.01
    flange_radius_m: float = 0.0375
    home_joints_rad: tuple[float, ...] = (0.0, -1.75, 1.6, -1.42, -1.5708, 0.0)
    picking_area_xy_m: tuple[float, float] = (0.45, 0.0)
    station_xy_m: tuple[float, float] = (0.40, 0.30)
    shelf_slot_xyz_m: tuple[float, float, float] = (0.15, -0.50, 0.10)
    shelf_aisle_dir: tuple[float, float, float] = (0.0, 1.0, 0.0)
    shelf_entry_m: float = 0.12
    shelf_top_clearance_m: float = 0.20
    approach_m: float = 0.08
    press_m: float = 0.004
    contact_search_m: float = 0.015
    lift_m: float = 0.06
    transit_z_m: float = 0.30
    max_grasp_tilt_deg: float = 90.0
    max_place_tilt_deg: float = 90.0
    joint_speed: float = 0.8
    joint_acc: float = 1.0
    linear_speed: float = 0.15
    linear_acc: float = 0.5
    approach_speed: float = 0.03
    vacuum_timeout_s: float = 1.5
    release_wait_s: float = 0.4
    grasp_retries: int = 1
    seal_normal_tol_deg: float = 12.0
    seal_depth_tol_m: float = 0.008
    cup_compliance_m: float = 0.002
    limits: SafetyLimits = field(default_factory=SafetyLimits)

    def __post_init__(self) -> None:
        if abs(np.linalg.norm(self.camera_quat_xyzw) - 1.0) > 1e-3:
            raise ValueError(f"camera_quat_xyzw must be a unit quaternion (x, y, z, w), got {self.camera_quat_xyzw}")
        d = np.asarray(self.shelf_aisle_dir, dtype=np.float64)
        if abs(np.linalg.norm(d) - 1.0) > 1e-3 or abs(d[2]) > 1e-3:
            raise ValueError(f"shelf_aisle_dir must be a horizontal unit vector, got {self.shelf_aisle_dir}")
        transform_from_ur_pose(self.tcp_offset)  # validates
        lim = self.limits
        for name in ("linear_speed", "approach_speed"):
            if why := lim.linear_violation(getattr(self, name), self.linear_acc):
                raise ValueError(f"{name}: {why}")
        if why := lim.joint_violation(self.joint_speed, self.joint_acc):
            raise ValueError(f"joint_speed/joint_acc: {why}")

    @property
    def T_base_cam(self) -> np.ndarray:
        """(4, 4) camera optical frame in the base frame."""
        return pose_to_transform(np.asarray(self.camera_quat_xyzw), np.asarray(self.camera_xyz_m))

    @property
    def T_flange_tcp(self) -> np.ndarray:
        return transform_from_ur_pose(self.tcp_offset)

    @property
    def tcp_length_m(self) -> float:
        """Distance from the flange to the cup tip."""
        return float(np.linalg.norm(self.T_flange_tcp[:3, 3]))

    @property
    def table_up_cam(self) -> np.ndarray:
        """(3,) the table's up direction in the camera frame."""
        return self.T_base_cam[:3, :3].T @ np.array([0.0, 0.0, 1.0])

    def table_frame(self, xy) -> np.ndarray:
        """``T_base_place``: a frame on the table surface at ``xy``, z up."""
        return make_transform(np.eye(3), (xy[0], xy[1], self.limits.table_z_m))
