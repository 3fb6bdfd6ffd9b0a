"""The simulated cell: a UR5e with real kinematics, a suction cup, and the true product.

:class:`SimArm` implements :class:`~c2f_pose_ros.grasping.backend.RobotBackend`: it executes
moves in (optionally scaled) time through the same safety checks as the real backend, and, given
the true product pose (:class:`SimWorld`, e.g. from a bag's ground truth), decides whether the
suction seal holds (rays through the cup's centre and rim all land on true graspable surface that
the lip can meet, pressed within the cup's travel) and where the product ends up when released (on the resting face nearest to facing down).
:func:`simulate_pick_and_place` runs one whole episode: plan from a (possibly estimated) pose,
execute on the simulated arm with the true pose, and judge the shelf placement.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from c2f_pose_ros.core.geometry import invert_transform, make_transform, rotation_about
from c2f_pose_ros.core.metrics import rotation_error_deg
from c2f_pose_ros.grasping.backend import MoveResult, check_move_j, check_move_l
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.executor import PlanExecutor
from c2f_pose_ros.grasping.faces import cup_contact, lowest_resting_face
from c2f_pose_ros.grasping.plan import PlanningError, plan_pick_and_place, resting_pose
from c2f_pose_ros.grasping.robot import UR5eKinematics
from c2f_pose_ros.products.model import Product


class SimWorld:
    """The true state of one product in the simulated cell.

    Attributes:
        T_base_obj: the true product pose.
        T_tcp_obj: the product in the tool frame while held, else None.
    """

    def __init__(self, product: Product, T_base_obj: np.ndarray, cell: CellConfig) -> None:
        self.product, self.cell = product, cell
        self.T_base_obj = np.asarray(T_base_obj, dtype=np.float64)
        self.T_tcp_obj: np.ndarray | None = None

    def seal(self, T_base_tcp: np.ndarray) -> bool:
        """Whether a cup at ``T_base_tcp`` seals on the true product (:func:`~c2f_pose_ros.grasping.faces.cup_contact`).

        Every ray through the cup's centre and rim lands on graspable surface, the lip tilts and
        bends within the cup's tolerances, and the tip is between 1 mm short of the surface and
        the bellows' travel past it.
        """
        contact = cup_contact(self.product, invert_transform(self.T_base_obj) @ T_base_tcp, self.cell.cup_radius_m)
        return not contact.problem(self.product.suction.graspable_classes, self.cell.cup_compliance_m,
                                   self.cell.seal_normal_tol_deg, (-0.001, self.cell.seal_depth_tol_m))

    def settle(self, floor_z_m: float) -> None:
        """Drop the released product: it comes to rest on the resting face nearest to facing down
        (any of them: :func:`~c2f_pose_ros.grasping.faces.lowest_resting_face`)."""
        R = self.T_base_obj[:3, :3]
        n_base = R @ lowest_resting_face(self.product, R).normal_obj
        # The smallest rotation turning that face's normal straight down.
        axis = np.cross(n_base, [0.0, 0.0, -1.0])
        s, c = np.linalg.norm(axis), float(n_base @ [0.0, 0.0, -1.0])
        if s > 1e-9:
            R = rotation_about(axis / s, np.arctan2(s, c)) @ R
        z = floor_z_m - float(np.min(self.product.mesh.vertices @ R[2]))
        self.T_base_obj = make_transform(R, (*self.T_base_obj[:2, 3], z))


class SimArm:
    """A simulated UR5e (real kinematics, joint limits, the cell's safety limits) with a suction cup.

    Args:
        time_scale: wall-clock seconds per simulated second (0: instant, for benchmarks).
        world: the true product state; without one the vacuum never reports a seal.
    """

    def __init__(self, cell: CellConfig, world: SimWorld | None = None, time_scale: float = 0.0,
                 contact_detection: bool = True) -> None:
        self.cell, self.world, self.time_scale = cell, world, time_scale
        self.detects_contact = contact_detection
        self.kin = UR5eKinematics(cell.T_flange_tcp)
        self.q = np.asarray(cell.home_joints_rad, dtype=np.float64)
        self.suction = False
        self.payload = (cell.tool_mass_kg, tuple(cell.tool_cog_m))
        self.protective_stop = False
        self.commands: list[tuple] = []  # every command sent, for tests and benchmarks
        self.sim_time_s = 0.0

    def connect(self) -> None:
        pass

    def status(self) -> str:
        return "protective stop" if self.protective_stop else ""

    def joints(self) -> np.ndarray:
        return self.q.copy()

    def tcp_pose(self) -> np.ndarray:
        return self.kin.fk(self.q)

    def _run(self, duration_s: float, should_stop) -> MoveResult:
        self.sim_time_s += duration_s
        end = time.monotonic() + duration_s * self.time_scale
        while time.monotonic() < end:
            if should_stop():
                return MoveResult(False, "aborted")
            time.sleep(min(0.01, max(0.0, end - time.monotonic())))
        return MoveResult(True)

    def move_j(self, q, speed, acc, should_stop=lambda: False) -> MoveResult:
        check_move_j(self.cell.limits, self.kin, q, speed, acc)
        if self.status():
            return MoveResult(False, self.status())
        self.commands.append(("movej", np.asarray(q).copy(), speed, acc))
        dq = float(np.max(np.abs(np.asarray(q) - self.q)))
        res = self._run(dq / speed + speed / acc, should_stop)
        if res.ok:
            self._carry(lambda: setattr(self, "q", np.asarray(q, dtype=np.float64)))
        return res

    def move_l(self, T_base_tcp, speed, acc, should_stop=lambda: False, until_contact=False) -> MoveResult:
        check_move_l(self.cell.limits, T_base_tcp, speed, acc)
        if self.status():
            return MoveResult(False, self.status())
        q = self.kin.ik(T_base_tcp, self.q)
        if q is None:
            return MoveResult(False, "unreachable")
        self.commands.append(("movel", np.asarray(T_base_tcp).copy(), speed, acc))
        d = float(np.linalg.norm(T_base_tcp[:3, 3] - self.tcp_pose()[:3, 3]))
        touch = self._contact_distance(T_base_tcp) if until_contact and self.detects_contact else np.inf
        contact = touch < d
        if contact:  # stop where the lip first touches the true product
            T = T_base_tcp.copy()
            T[:3, 3] = self.tcp_pose()[:3, 3] + (T_base_tcp[:3, 3] - self.tcp_pose()[:3, 3]) * (max(touch, 0.0) / d)
            q = self.kin.ik(T, self.q)
            if q is None:
                return MoveResult(False, "unreachable")
            d = max(touch, 0.0)
        res = self._run(d / speed + speed / acc, should_stop)
        if res.ok:
            self._carry(lambda: setattr(self, "q", q))
            return MoveResult(True, contact=contact)
        return res

    def _contact_distance(self, T_base_tcp: np.ndarray) -> float:
        """How far the tool can move straight towards ``T_base_tcp`` before its cup touches the free product (inf: never)."""
        w = self.world
        T0 = self.tcp_pose()
        move = T_base_tcp[:3, 3] - T0[:3, 3]
        if w is None or w.T_tcp_obj is not None or np.linalg.norm(move) < 1e-9:
            return np.inf
        z = move / np.linalg.norm(move)
        if z @ T0[:3, 2] < np.cos(np.radians(5.0)):  # only moves along the cup axis are probed
            return np.inf
        return cup_contact(w.product, invert_transform(w.T_base_obj) @ T0, self.cell.cup_radius_m).gap_m

    def _carry(self, move) -> None:
        """Apply a move; a held product moves with the tool."""
        move()
        w = self.world
        if w is not None and w.T_tcp_obj is not None:
            w.T_base_obj = self.tcp_pose() @ w.T_tcp_obj

    def set_suction(self, on: bool) -> None:
        self.commands.append(("suction", bool(on)))
        self.suction = bool(on)
        w = self.world
        if w is None:
            return
        if on and w.T_tcp_obj is None and w.seal(self.tcp_pose()):
            w.T_tcp_obj = invert_transform(self.tcp_pose()) @ w.T_base_obj
        elif not on and w.T_tcp_obj is not None:
            w.T_tcp_obj = None
            p = w.T_base_obj[:3, 3]
            slot = np.asarray(self.cell.shelf_slot_xyz_m)
            on_shelf = np.linalg.norm(p[:2] - slot[:2]) < 0.15
            w.settle(slot[2] if on_shelf else self.cell.limits.table_z_m)

    def vacuum_ok(self) -> bool:
        return bool(self.suction and self.world is not None and self.world.T_tcp_obj is not None)

    def set_payload(self, mass_kg: float, cog_m) -> None:
        self.commands.append(("payload", float(mass_kg), tuple(cog_m)))
        self.payload = (float(mass_kg), tuple(cog_m))

    def stop(self) -> None:
        self.commands.append(("stop",))

    def close(self) -> None:
        pass


@dataclass(frozen=True)
class EpisodeResult:
    """One simulated pick-and-place: what was planned, how it ran, where the product ended up."""

    planned: bool
    first_grasp_ok: bool
    regrasps: int
    placed_ok: bool
    state: str
    front_error_deg: float = float("nan")
    position_error_m: float = float("nan")


def judge_shelf(product: Product, cell: CellConfig, T_base_obj: np.ndarray, T_target: np.ndarray) -> tuple[bool, float, float]:
    """``(correct, front error deg, position error m)`` of a product on the shelf against the display pose.

    Correct: standing on its display face, within 20 deg of the target orientation about the
    vertical (up to the product's symmetries) and 2 cm of the slot.
    """
    err_deg = rotation_error_deg(T_base_obj, T_target, product.symmetry_transforms())
    err_m = float(np.linalg.norm(T_base_obj[:3, 3] - T_target[:3, 3]))
    return err_deg <= 20.0 and err_m <= 0.02, err_deg, err_m


def cell_placements(product: Product, cell: CellConfig, n: int, rng: np.random.Generator) -> list[tuple[int, np.ndarray]]:
    """``n`` random placements ``(resting class, T_base_obj)`` on the cell's table.

    Each of the product's resting faces in turn (front face down included), at a random yaw and
    within 5 cm of the picking area's centre: the test placements of the grasp benchmark and of
    ``c2f_record_bag --cell``.
    """
    out = []
    for i in range(n):
        rest = product.resting_classes[i % len(product.resting_classes)]
        xy = np.asarray(cell.picking_area_xy_m) + rng.uniform(-0.05, 0.05, 2)
        out.append((rest, resting_pose(product, rest, xy, rng.uniform(0, 2 * np.pi), cell.limits.table_z_m)))
    return out


def simulate_pick_and_place(product: Product, T_base_obj_true: np.ndarray, cell: CellConfig, camera,
                            T_base_obj_est: np.ndarray | None = None, policy: str = "fewest_regrasps") -> EpisodeResult:
    """Plan from the estimate (default: the truth), run it on a :class:`SimArm` holding the truth, judge the shelf."""
    T_est = T_base_obj_true if T_base_obj_est is None else T_base_obj_est
    try:
        plan = plan_pick_and_place(product, T_est, cell, T_cam_obj=invert_transform(cell.T_base_cam) @ T_est, camera=camera, policy=policy)
    except PlanningError as exc:
        return EpisodeResult(False, False, 0, False, f"no plan: {exc}")
    world = SimWorld(product, T_base_obj_true, cell)
    arm = SimArm(cell, world)
    report = PlanExecutor(arm, cell.grasp_retries).run(plan)
    first_ok = report.grasp_retries == 0 and any("hold check" in s for s in report.log)
    placed, e_deg, e_m = judge_shelf(product, cell, world.T_base_obj, plan.T_base_obj_shelf)
    return EpisodeResult(True, first_ok, plan.regrasps, report.ok and placed, report.state, e_deg, e_m)
