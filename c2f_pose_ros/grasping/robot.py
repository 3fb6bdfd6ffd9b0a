"""The UR5e: kinematics, UR pose vectors, and the safety limits every command is checked against.

Frames (see the README's cell set-up): ``base`` is UR's base frame as RTDE reports poses (z up,
not ROS's ``base_link``, which is rotated 180 deg about z); ``flange`` is the tool flange; ``tcp``
is the suction cup's tip, its z axis pointing out of the cup (the approach direction). UR pose
vectors are ``[x, y, z, rx, ry, rz]``: metres and a rotation vector in radians, as ur_rtde takes
them. Joint vectors are radians, base to wrist 3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ur_analytic_ik import ur5e

from c2f_pose_ros.core.geometry import make_transform, matrix_to_rotvec, rotvec_to_matrix

# UR5e joint limits (radians): +-360 deg, except the elbow, which self-collides beyond +-180 deg.
UR5E_JOINT_LIMITS_RAD = np.array([[-2 * np.pi, 2 * np.pi]] * 2 + [[-np.pi, np.pi]] + [[-2 * np.pi, 2 * np.pi]] * 3)

# Hardware maxima that ur_rtde accepts; our caps must stay well below them.
UR_RTDE_MAX_LINEAR_SPEED_M_S = 3.0
UR_RTDE_MAX_LINEAR_ACC_M_S2 = 150.0
UR_RTDE_MAX_JOINT_SPEED_RAD_S = 3.14
UR_RTDE_MAX_JOINT_ACC_RAD_S2 = 40.0


def ur_pose_from_transform(T: np.ndarray) -> list[float]:
    """``[x, y, z, rx, ry, rz]`` (metres, rotation vector in radians) of a (4, 4) transform."""
    return [float(v) for v in (*T[:3, 3], *matrix_to_rotvec(T[:3, :3]))]


def transform_from_ur_pose(pose) -> np.ndarray:
    """(4, 4) transform of a UR pose vector ``[x, y, z, rx, ry, rz]``."""
    p = np.asarray(pose, dtype=np.float64)
    if p.shape != (6,) or not np.all(np.isfinite(p)):
        raise ValueError(f"a UR pose is 6 finite numbers [x, y, z, rx, ry, rz], got {pose!r}")
    return make_transform(rotvec_to_matrix(p[3:]), p[:3])


class UR5eKinematics:
    """Forward and inverse kinematics of a UR5e with a tool at ``T_flange_tcp``.

    IK is analytic (ur-analytic-ik, ~10 us per call); of the up to 8 solutions (each joint also
    shifted by +-2 pi where the limits allow) the one closest to a given configuration is taken.
    """

    def __init__(self, T_flange_tcp: np.ndarray, joint_limits_rad: np.ndarray = UR5E_JOINT_LIMITS_RAD) -> None:
        self.T_flange_tcp = np.asarray(T_flange_tcp, dtype=np.float64)
        self._T_tcp_flange = np.linalg.inv(self.T_flange_tcp)
        self.limits = np.asarray(joint_limits_rad, dtype=np.float64)

    def fk(self, q) -> np.ndarray:
        """``T_base_tcp`` (4, 4) of joint angles ``q`` (6,) radians."""
        return np.asarray(ur5e.forward_kinematics(*map(float, q))) @ self.T_flange_tcp

    def ik(self, T_base_tcp: np.ndarray, q_near) -> np.ndarray | None:
        """Joint angles (6,) reaching ``T_base_tcp`` within the joint limits, closest to ``q_near``; None if none."""
        T = np.ascontiguousarray(T_base_tcp @ self._T_tcp_flange, dtype=np.float64)
        q_near = np.asarray(q_near, dtype=np.float64)
        sols = np.asarray(ur5e.inverse_kinematics(T), dtype=np.float64).reshape(-1, 6)
        sols = sols[np.all(np.isfinite(sols), axis=1)]
        if not len(sols):
            return None
        # Per joint, of q + 2 pi m (m = 0 and the three turns nearest q_near), the nearest that the limits allow.
        k = np.round((q_near - sols) / (2 * np.pi))
        shifts = np.stack([np.zeros_like(k), k - 1, k, k + 1], axis=1)  # (K, 4, 6)
        cand = sols[:, None, :] + 2 * np.pi * shifts
        lo, hi = self.limits[:, 0], self.limits[:, 1]
        dist = np.where((cand >= lo) & (cand <= hi), np.abs(cand - q_near), np.inf)
        pick = np.argmin(dist, axis=1)  # (K, 6); all inf: m = 0, rejected below
        q = np.take_along_axis(cand, pick[:, None, :], axis=1)[:, 0]
        inside = np.all((q >= lo) & (q <= hi), axis=1)
        if not inside.any():
            return None
        cost = np.sum(np.abs(q - q_near) * (3, 3, 2, 1, 1, 1), axis=1)  # moving the big joints costs more
        cost[~inside] = np.inf
        return q[int(np.argmin(cost))]


@dataclass(frozen=True)
class SafetyLimits:
    """What no command sent to the robot may exceed (base frame, metres, seconds, radians).

    Attributes:
        workspace_min_m / workspace_max_m: the box the TCP must stay in.
        table_z_m: height of the table (and re-grasp station) surface.
        table_clearance_m: least height of the TCP above the table.
        max_linear_speed_m_s / max_linear_acc_m_s2: caps for moveL (ur_rtde allows 3 m/s, 150 m/s^2).
        max_joint_speed_rad_s / max_joint_acc_rad_s2: caps for moveJ (ur_rtde allows 3.14, 40).
        max_joint_step_rad: most any joint may turn between two samples of a linear move
            (10 per move); more means a wrist flip or a singularity on the way.
    """

    workspace_min_m: tuple[float, float, float] = (-0.75, -0.75, -0.05)
    workspace_max_m: tuple[float, float, float] = (0.75, 0.75, 0.80)
    table_z_m: float = 0.0
    table_clearance_m: float = 0.003
    max_linear_speed_m_s: float = 0.25
    max_linear_acc_m_s2: float = 0.8
    max_joint_speed_rad_s: float = 1.05
    max_joint_acc_rad_s2: float = 1.4
    max_joint_step_rad: float = 0.6

    def __post_init__(self) -> None:
        if not np.all(np.less(self.workspace_min_m, self.workspace_max_m)):
            raise ValueError(f"workspace_min_m {self.workspace_min_m} must be below workspace_max_m {self.workspace_max_m}")
        caps = [
            ("max_linear_speed_m_s", self.max_linear_speed_m_s, UR_RTDE_MAX_LINEAR_SPEED_M_S),
            ("max_linear_acc_m_s2", self.max_linear_acc_m_s2, UR_RTDE_MAX_LINEAR_ACC_M_S2),
            ("max_joint_speed_rad_s", self.max_joint_speed_rad_s, UR_RTDE_MAX_JOINT_SPEED_RAD_S),
            ("max_joint_acc_rad_s2", self.max_joint_acc_rad_s2, UR_RTDE_MAX_JOINT_ACC_RAD_S2),
        ]
        for name, v, hw in caps:
            if not 0 < v <= hw / 2:
                raise ValueError(f"{name} = {v} must be in (0, {hw / 2}] (half of what ur_rtde allows)")

    def tcp_violation(self, T_base_tcp: np.ndarray) -> str:
        """Why a TCP pose is not allowed, or "" when it is."""
        p = np.asarray(T_base_tcp)[:3, 3]
        if not np.all(np.isfinite(T_base_tcp)):
            return "pose is not finite"
        if np.any(p < self.workspace_min_m) or np.any(p > self.workspace_max_m):
            return f"TCP {np.round(p, 3).tolist()} m outside the workspace {list(self.workspace_min_m)}..{list(self.workspace_max_m)}"
        if p[2] < self.table_z_m + self.table_clearance_m:
            return f"TCP z {p[2]:.3f} m below the table {self.table_z_m:.3f} m + clearance {self.table_clearance_m:.3f} m"
        return ""

    def linear_violation(self, speed_m_s: float, acc_m_s2: float) -> str:
        """Why a moveL speed/acceleration is not allowed, or ""."""
        if not (0 < speed_m_s <= self.max_linear_speed_m_s):
            return f"linear speed {speed_m_s} m/s outside (0, {self.max_linear_speed_m_s}]"
        if not (0 < acc_m_s2 <= self.max_linear_acc_m_s2):
            return f"linear acceleration {acc_m_s2} m/s^2 outside (0, {self.max_linear_acc_m_s2}]"
        return ""

    def joint_violation(self, speed_rad_s: float, acc_rad_s2: float) -> str:
        """Why a moveJ speed/acceleration is not allowed, or ""."""
        if not (0 < speed_rad_s <= self.max_joint_speed_rad_s):
            return f"joint speed {speed_rad_s} rad/s outside (0, {self.max_joint_speed_rad_s}]"
        if not (0 < acc_rad_s2 <= self.max_joint_acc_rad_s2):
            return f"joint acceleration {acc_rad_s2} rad/s^2 outside (0, {self.max_joint_acc_rad_s2}]"
        return ""
