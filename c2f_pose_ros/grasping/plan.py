"""The pick-and-place plan: first grasp, re-grasps at the station, shelf placement; all checked before motion.

The paper grasps the widest visible face along its normal and, when the front cannot be grasped,
puts the product down and re-grasps it from the front. A product is displayed standing on its
``display_rest_class`` with its front facing the aisle; a suction grasp can put it there only if,
in that pose, the grasped face looks at the aisle (front loading) or up (top loading, when the slot
has room above). When the first grasp cannot, the product is put down on the re-grasp station on a
resting face chosen by a breadth-first search over (held face -> resting face -> next face), which
finds the fewest re-grasps; the paper's sandwich needs one (back -> standing on its bottom -> front).

Every waypoint of the whole plan is checked for IK within the joint limits, the workspace, the
table clearance (also of a tilted tool's flange), joint jumps along linear moves and the speed and
acceleration caps before the first motion; a plan that fails any check is not returned.

Poses: ``T_base_obj`` product in the base frame; ``T_obj_tcp`` the tool at contact in the product
frame (z into the face); ``T_base_tcp`` what moveL is sent.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from c2f_pose_ros.core.geometry import look_at_rotation, make_transform, matrix_to_rotvec, rotation_about, rotvec_to_matrix
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.faces import Face, analyze_faces, planar_faces, sealing_points, suction_faces
from c2f_pose_ros.grasping.robot import UR5eKinematics
from c2f_pose_ros.products.model import Product

UP = np.array([0.0, 0.0, 1.0])
_YAWS = np.radians(np.arange(0.0, 360.0, 30.0))
_ROLLS = np.radians(np.arange(0.0, 360.0, 45.0))
_LINEAR_SAMPLES = 10
_SEARCH_BUDGET = 400  # grasp tries per route (each checks ~20 IK samples)
_POINTS_PER_FACE = 3
_TILT_TOL_DEG = 0.5  # a vertical face is 90 deg up to rounding


class PlanningError(RuntimeError):
    """No plan within the cell's limits exists; the message says why."""


@dataclass(frozen=True)
class Step:
    """One command of a plan; ``label`` is the state the grasp node publishes while it runs.

    Kinds: ``movej`` (``q``), ``movel`` (``T_base_tcp``, ``q`` its IK solution), ``approach``
    (a movel into contact: towards ``T_far`` until the first contact, then ``press_m`` further;
    without contact detection straight to ``T_base_tcp``, the planned press point), ``suction``
    (``on``), ``wait_vacuum`` (expect ``on`` within ``timeout_s``; on failure back off to
    ``retreat`` at ``speed``/``acc`` and restart at ``retry_from``), ``payload`` (``mass_kg``, ``cog_m``), ``wait``.
    """

    kind: str
    label: str
    T_base_tcp: np.ndarray | None = None
    q: np.ndarray | None = None
    speed: float = 0.0
    acc: float = 0.0
    on: bool = False
    timeout_s: float = 0.0
    mass_kg: float = 0.0
    cog_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    retry_from: int | None = None
    retreat: np.ndarray | None = None
    T_far: np.ndarray | None = None
    press_m: float = 0.0


@dataclass(frozen=True)
class Grasp:
    """A suction grasp: the face, the cup point and the tool at contact, in the product frame."""

    face: Face
    point_obj: np.ndarray
    T_obj_tcp: np.ndarray
    T_base_obj: np.ndarray  # where the product is when grasped (as planned)
    where: str  # "picking area" | "station" (the product's location at the grasp)


@dataclass
class Plan:
    """A validated plan: its steps, the grasps it makes, and the display pose it ends with."""

    steps: list[Step]
    grasps: list[Grasp]
    T_base_obj_shelf: np.ndarray
    shelf_mode: str  # "front" | "top"
    notes: list[str] = field(default_factory=list)

    @property
    def regrasps(self) -> int:
        return len(self.grasps) - 1


# ---------------------------------------------------------------------- product geometry
def resting_pose(product: Product, class_id: int, xy, yaw_rad: float, floor_z_m: float) -> np.ndarray:
    """``T_base_obj`` of the product resting on ``class_id``'s face at ``xy`` on a floor at ``floor_z_m``."""
    R = rotation_about(UP, yaw_rad) @ look_at_rotation(-product.support_normal(class_id)).T
    z = floor_z_m - float(np.min(product.mesh.vertices @ R[2]))
    return make_transform(R, (xy[0], xy[1], z))


def _tilt_deg(normal_base: np.ndarray) -> float:
    return float(np.degrees(np.arccos(np.clip(normal_base @ UP, -1.0, 1.0))))


def _tool_at(face: Face, point_obj: np.ndarray, roll_rad: float) -> np.ndarray:
    """``T_obj_tcp``: tool z into the face at ``point_obj``, rolled by ``roll_rad`` about it."""
    z = -face.normal_obj
    x = np.cos(roll_rad) * face.axes_obj[0] + np.sin(roll_rad) * face.axes_obj[1]
    return make_transform(np.stack([x, np.cross(z, x), z], axis=1), point_obj)


def _translated(T: np.ndarray, d) -> np.ndarray:
    out = T.copy()
    out[:3, 3] += d
    return out


def clearance_ok(cell: CellConfig, point_base: np.ndarray, normal_base: np.ndarray, floor_z_m: float) -> bool:
    """Whether a tool on ``point_base`` along ``-normal_base`` keeps its cup and flange above the floor."""
    tilt = np.radians(_tilt_deg(normal_base))
    h = point_base[2] - floor_z_m
    c = cell.limits.table_clearance_m
    cup = h - cell.cup_radius_m * np.sin(tilt)
    flange = h + cell.tcp_length_m * np.cos(tilt) - cell.flange_radius_m * np.sin(tilt)
    return cup >= c and flange >= c


def display_pose(product: Product, cell: CellConfig, grasp_face: Face) -> tuple[np.ndarray, str] | None:
    """``(T_base_obj on the shelf, "front" | "top")`` if holding ``grasp_face`` can display the product, else None."""
    rest = product.display_rest_class
    if not rest:
        return None
    aisle = np.asarray(cell.shelf_aisle_dir, dtype=np.float64)
    slot = cell.shelf_slot_xyz_m
    base = resting_pose(product, rest, slot[:2], 0.0, slot[2])
    f = base[:3, :3] @ front_direction(product)
    n = base[:3, :3] @ grasp_face.normal_obj
    if abs(f @ UP) < 0.2:  # the front is a side: turn it to the aisle
        yaw = np.arctan2(aisle[1], aisle[0]) - np.arctan2(f[1], f[0])
    elif abs(n @ UP) < 0.2:  # yaw is free: turn the grasped side face to the aisle
        yaw = np.arctan2(aisle[1], aisle[0]) - np.arctan2(n[1], n[0])
    else:
        yaw = 0.0
    T = resting_pose(product, rest, slot[:2], yaw, slot[2])
    n = T[:3, :3] @ grasp_face.normal_obj
    if n @ aisle > np.cos(np.radians(10.0)):
        return T, "front"
    height = float(np.ptp(product.mesh.vertices @ T[:3, :3][2]))
    if n @ UP > np.cos(np.radians(10.0)) and cell.shelf_top_clearance_m > cell.approach_m * 0.5 + height:
        return T, "top"
    return None


def front_direction(product: Product) -> np.ndarray:
    """(3,) the way the front looks, object frame: its largest planar face's normal, or its mean normal if curved."""
    cid = product.front_class
    front = next((f for f in planar_faces(product) if f.class_id == cid), None)
    if front is not None and front.area_m2 >= 0.3 * product.class_areas_m2[cid]:
        return front.normal_obj
    return product.class_normals[cid]


def seal_points(product: Product, cell: CellConfig, face: Face) -> list[np.ndarray]:
    """Where the planner may put the cup on ``face``: inset from its edges and sealing within half the cup's tolerances."""
    return sealing_points(product, face, cell.cup_radius_m, cell.cup_compliance_m / 2, cell.seal_normal_tol_deg / 2)


def _graspable(product: Product, face: Face) -> bool:
    return face.class_id in product.suction.graspable_classes


_GRAPHS: dict[tuple, tuple[Product, list[Face], dict, dict]] = {}


def _route_graph(product: Product, cell: CellConfig) -> tuple[list[Face], dict, dict]:
    """The graspable faces and, per (face index, resting class) at the station, whether it can be put down holding
    that face / grasped there (abstract: tilts, a sealing suction point with clearance); cached per product and cell."""
    key = (id(product), cell)
    hit = _GRAPHS.get(key)
    if hit is not None and hit[0] is product:
        return hit[1:]
    faces = [f for f in suction_faces(product) if _graspable(product, f)]
    floor = cell.limits.table_z_m
    place, grasp = {}, {}
    for rest in product.resting_classes:
        T = resting_pose(product, rest, cell.station_xy_m, 0.0, floor)
        for i, f in enumerate(faces):
            n = T[:3, :3] @ f.normal_obj
            reachable = any(clearance_ok(cell, T[:3, :3] @ p + T[:3, 3], n, floor) for p in seal_points(product, cell, f))
            place[i, rest] = reachable and _tilt_deg(n) <= cell.max_place_tilt_deg + _TILT_TOL_DEG
            grasp[i, rest] = reachable and _tilt_deg(n) <= cell.max_grasp_tilt_deg + _TILT_TOL_DEG
    _GRAPHS[key] = (product, faces, place, grasp)
    return faces, place, grasp


def regrasp_routes(product: Product, cell: CellConfig, first: Face, max_regrasps: int = 3) -> list[list[tuple[int, Face]]]:
    """Routes from holding ``first`` to holding a face that can display the product, fewest re-grasps first.

    A route is a list of ``(resting class at the station, face grasped there)``; ``[]`` means the
    first grasp can go to the shelf directly. Abstract feasibility only (tilts, some suction point
    with clearance); the planner checks the concrete waypoints.
    """
    faces, can_place, can_grasp = _route_graph(product, cell)
    start = next((i for i, f in enumerate(faces) if f.class_id == first.class_id and np.allclose(f.normal_obj, first.normal_obj)
                  and np.allclose(f.origin_obj, first.origin_obj)), None)
    if start is None:
        return [[]] if display_pose(product, cell, first) is not None else []
    routes, queue, seen = [], deque([(start, [])]), {start}
    while queue:
        held, route = queue.popleft()
        if display_pose(product, cell, faces[held]) is not None:
            routes.append(route)
            continue
        if len(route) >= max_regrasps:
            continue
        for rest in product.resting_classes:
            if not can_place[held, rest]:
                continue
            for g in range(len(faces)):
                if g == held or g in seen or not can_grasp[g, rest]:
                    continue
                seen.add(g)
                queue.append((g, [*route, (rest, faces[g])]))
    return routes


# ---------------------------------------------------------------------- waypoint building
class _Builder:
    """Accumulates steps while tracking the joint configuration, checking every target."""

    def __init__(self, cell: CellConfig, kin: UR5eKinematics, q0: np.ndarray) -> None:
        self.cell, self.kin, self.lim = cell, kin, cell.limits
        self.q = np.asarray(q0, dtype=np.float64)
        self.T = kin.fk(self.q)
        self.steps: list[Step] = []

    def _check(self, T: np.ndarray, what: str) -> None:
        if why := self.lim.tcp_violation(T):
            raise PlanningError(f"{what}: {why}")

    def movej_to(self, T: np.ndarray, label: str) -> None:
        self._check(T, label)
        q = self.kin.ik(T, self.q)
        if q is None:
            raise PlanningError(f"{label}: no IK solution within the joint limits")
        self.movej(q, label)

    def movej(self, q: np.ndarray, label: str) -> None:
        for s in np.linspace(0.0, 1.0, _LINEAR_SAMPLES + 1)[1:]:  # the joint path must stay in the box too
            self._check(self.kin.fk(self.q + s * (q - self.q)), f"{label} (on the way)")
        self.steps.append(Step("movej", label, q=np.asarray(q), speed=self.cell.joint_speed, acc=self.cell.joint_acc))
        self.q, self.T = np.asarray(q), self.kin.fk(q)

    def movel(self, T: np.ndarray, label: str, speed: float | None = None) -> None:
        self._check(T, label)
        q = self.q
        dist = float(np.linalg.norm(T[:3, 3] - self.T[:3, 3]))
        angle = float(np.linalg.norm(matrix_to_rotvec(self.T[:3, :3].T @ T[:3, :3])))
        n = int(np.clip(np.ceil(max(dist / 0.03, angle / 0.15)), 2, _LINEAR_SAMPLES))
        fractions = np.linspace(0.0, 1.0, n + 1)[1:]
        rotations = _slerp(self.T[:3, :3], T[:3, :3], fractions)
        for s, R in zip(fractions, rotations):
            Ts = T.copy()
            Ts[:3, 3] = self.T[:3, 3] + s * (T[:3, 3] - self.T[:3, 3])
            Ts[:3, :3] = R
            qn = self.kin.ik(Ts, q)
            if qn is None:
                raise PlanningError(f"{label}: the linear path leaves the reachable space")
            if np.max(np.abs(qn - q)) > self.lim.max_joint_step_rad:
                raise PlanningError(f"{label}: a joint would turn {np.degrees(np.max(np.abs(qn - q))):.0f} deg on the linear path (singularity)")
            q = qn
        self.steps.append(Step("movel", label, T_base_tcp=T, q=q, speed=speed or self.cell.linear_speed, acc=self.cell.linear_acc))
        self.q, self.T = q, T

    def add(self, step: Step) -> int:
        self.steps.append(step)
        return len(self.steps) - 1

    def snapshot(self):
        return len(self.steps), self.q.copy(), self.T.copy()

    def restore(self, snap) -> None:
        n, self.q, self.T = snap
        del self.steps[n:]


def _slerp(Ra: np.ndarray, Rb: np.ndarray, s) -> np.ndarray:
    """Rotations (..., 3, 3) at fractions ``s`` (scalar or (N,)) of the way from ``Ra`` to ``Rb``."""
    s = np.asarray(s, dtype=np.float64)
    return Ra @ rotvec_to_matrix(matrix_to_rotvec(Ra.T @ Rb) * s[..., None])


def _transit(b: _Builder, T: np.ndarray, label: str) -> None:
    """Up to the transit height, across by moveJ to above ``T`` (same orientation), ready to descend."""
    z = b.cell.transit_z_m
    if b.T[2, 3] < z - 1e-6:
        b.movel(_translated(b.T, (0, 0, z - b.T[2, 3])), f"{label}: lift to transit height")
    above = T.copy()
    above[2, 3] = max(z, T[2, 3])
    b.movej_to(above, f"{label}: transit")


def _pick(b: _Builder, product: Product, grasp: Grasp, label: str) -> None:
    """Pre-grasp, slow approach, suction on, vacuum check (one retry), lift, hold check, payload."""
    cell = b.cell
    T_contact = grasp.T_base_obj @ grasp.T_obj_tcp
    n = -T_contact[:3, 2]
    pre = _translated(T_contact, n * cell.approach_m)
    _transit(b, pre, label)
    b.movel(pre, f"{label}: pre-grasp")
    approach_at = len(b.steps)
    T_far = _translated(T_contact, -n * (cell.press_m + cell.contact_search_m))
    if cell.contact_search_m > 0:  # the whole search line must pass the checks too
        snap = b.snapshot()
        b.movel(T_far, f"{label}: approach (contact search)", speed=cell.approach_speed)
        b.restore(snap)
    b.movel(_translated(T_contact, -n * cell.press_m), f"{label}: approach", speed=cell.approach_speed)
    press = b.steps[-1]
    b.steps[-1] = Step("approach", press.label, T_base_tcp=press.T_base_tcp, q=press.q, speed=press.speed, acc=press.acc,
                       T_far=T_far if cell.contact_search_m > 0 else None, press_m=cell.press_m)
    b.add(Step("suction", f"{label}: suction on", on=True))
    b.add(Step("wait_vacuum", f"{label}: wait for vacuum", on=True, timeout_s=cell.vacuum_timeout_s,
               retry_from=approach_at, retreat=pre, speed=cell.approach_speed, acc=cell.linear_acc))
    b.add(Step("payload", f"{label}: payload with product", mass_kg=cell.tool_mass_kg + product.suction.mass_kg,
               cog_m=tuple(cell.tool_cog_m)))
    b.movel(_translated(b.T, UP * cell.lift_m), f"{label}: lift", speed=cell.approach_speed)
    b.add(Step("wait_vacuum", f"{label}: hold check", on=True, timeout_s=cell.vacuum_timeout_s))


def _release(b: _Builder, T_place: np.ndarray, back: np.ndarray, label: str) -> None:
    cell = b.cell
    b.movel(T_place, f"{label}: place", speed=cell.approach_speed)
    b.add(Step("suction", f"{label}: suction off", on=False))
    b.add(Step("wait", f"{label}: release", timeout_s=cell.release_wait_s))
    b.add(Step("payload", f"{label}: payload without product", mass_kg=cell.tool_mass_kg, cog_m=tuple(cell.tool_cog_m)))
    b.movel(_translated(T_place, back), f"{label}: retreat", speed=cell.approach_speed)


def _place_station(b: _Builder, T_obj_tcp: np.ndarray, T_base_obj: np.ndarray, label: str) -> None:
    cell = b.cell
    T_place = _translated(T_base_obj @ T_obj_tcp, UP * 0.002)  # let go 2 mm above the table
    _transit(b, _translated(T_place, UP * cell.approach_m), label)
    b.movel(_translated(T_place, UP * cell.approach_m), f"{label}: above the station")
    _release(b, T_place, -T_place[:3, 2] * cell.approach_m + UP * 0.01, label)


def _place_shelf(b: _Builder, T_obj_tcp: np.ndarray, T_base_obj: np.ndarray, mode: str, label: str) -> None:
    cell = b.cell
    T_place = _translated(T_base_obj @ T_obj_tcp, UP * 0.002)
    out = np.asarray(cell.shelf_aisle_dir, dtype=np.float64) * cell.shelf_entry_m if mode == "front" else UP * cell.approach_m
    entry = _translated(T_place, out)
    _transit(b, entry, label)
    b.movel(entry, f"{label}: shelf entry")
    _release(b, T_place, out, label)


# ---------------------------------------------------------------------- planning
def level_tol_deg(cell: CellConfig) -> float:
    """Most angle below the horizontal at which a face's normal is still approached with the tool level, and
    the most the tool is swung about the vertical off a side face's normal: half the cup's seal tolerance, less
    a degree. A vertical face estimated a few degrees off can point a little down; level, the cup still seals."""
    return max(cell.seal_normal_tol_deg / 2 - 1.0, 0.0)


def level_turn(normal_base: np.ndarray) -> np.ndarray:
    """(3, 3) rotation (base frame) that turns a face normal pointing below the horizontal up to it, about the
    horizontal axis across it (the identity for a normal at or above the horizontal)."""
    n = np.asarray(normal_base, dtype=np.float64)
    below = -float(n @ UP)
    axis = np.cross(n, UP)
    if below <= 0.0 or np.linalg.norm(axis) < 1e-9:
        return np.eye(3)
    return rotation_about(axis / np.linalg.norm(axis), np.arcsin(min(below, 1.0)))


def _grasp_choices(product: Product, cell: CellConfig, face: Face, T_base_obj: np.ndarray, floor_z: float, where: str):
    n = T_base_obj[:3, :3] @ face.normal_obj
    # A side face whose normal points a little down (within level_tol_deg: analyze_faces let it through) is
    # approached with the tool level; clearance is judged for the tool as it will stand.
    level = level_turn(n)
    n_tool = level @ n
    points = [p for p in seal_points(product, cell, face)
              if clearance_ok(cell, T_base_obj[:3, :3] @ p + T_base_obj[:3, 3], n_tool, floor_z)]
    # A side face (tool horizontal) may put the wrist in its singularity (tool axis along joint 4's);
    # turning the tool a few degrees about the vertical, within the seal's tolerance, avoids it.
    swing = np.radians(level_tol_deg(cell))
    swings = (0.0, swing, -swing) if abs(n_tool @ UP) < np.cos(np.radians(30.0)) and swing > 0 else (0.0,)
    R = T_base_obj[:3, :3]
    for a in swings:
        turn = R.T @ rotation_about(UP, a) @ level @ R  # level, then about the vertical, in the product frame
        for p in points[:_POINTS_PER_FACE]:
            for roll in _ROLLS:
                T = _tool_at(face, p, roll)
                T[:3, :3] = turn @ T[:3, :3]
                yield Grasp(face, p, T, T_base_obj, where)


def plan_pick_and_place(
    product: Product,
    T_base_obj: np.ndarray,
    cell: CellConfig,
    first_faces: list[Face] | None = None,
    T_cam_obj: np.ndarray | None = None,
    camera=None,
    policy: str = "fewest_regrasps",
    q_start=None,
) -> Plan:
    """Plan the whole pick-and-place of a product lying at ``T_base_obj`` in the picking area.

    Args:
        first_faces: candidate faces for the first grasp, best first; default: the graspable faces
            :func:`analyze_faces` sees from the camera (``T_cam_obj``, ``camera``), widest first.
        policy: ``"widest"`` (the paper: the widest visible face) or ``"fewest_regrasps"`` (of the
            visible graspable faces, one that needs the fewest re-grasps; widest among those).
        q_start: joint configuration the plan starts from (default: home).

    Raises:
        PlanningError: no plan within the cell's limits (the message lists why each try failed).
    """
    if policy not in ("widest", "fewest_regrasps"):
        raise ValueError(f"policy must be 'widest' or 'fewest_regrasps', got {policy!r}")
    if not np.all(np.isfinite(T_base_obj)):
        raise PlanningError("the product pose is not finite")
    kin = UR5eKinematics(cell.T_flange_tcp)
    floor = cell.limits.table_z_m
    if first_faces is None:
        if T_cam_obj is None or camera is None:
            raise ValueError("give first_faces, or T_cam_obj and camera")
        cands = analyze_faces(product, T_cam_obj, camera, cell.table_up_cam, cup_radius_m=cell.cup_radius_m,
                              max_tilt_deg=cell.max_grasp_tilt_deg + _TILT_TOL_DEG,
                              compliance_m=cell.cup_compliance_m / 2, seal_tilt_deg=cell.seal_normal_tol_deg / 2,
                              level_tol_deg=level_tol_deg(cell))
        # Visible faces first (widest first); faces the camera does not see but that are reachable next.
        first_faces = [c.face for c in cands if c.ok] + [c.face for c in cands if c.reason == "hidden"]
        if not first_faces:
            reasons = sorted({f"{product.class_names[c.face.class_id]}: {c.reason}" for c in cands})
            raise PlanningError("no graspable face is visible (" + "; ".join(reasons) + ")")
    options = [(f, r) for f in first_faces for r in regrasp_routes(product, cell, f)]
    if policy == "fewest_regrasps":
        options.sort(key=lambda fr: len(fr[1]))  # stable: widest first among equals
    else:
        widest = first_faces[0]
        options = [o for o in options if o[0] is widest]
    if not options:
        raise PlanningError("no sequence of suction grasps can display the product front-face-out from this pose")
    errors = []
    q0 = np.asarray(cell.home_joints_rad if q_start is None else q_start, dtype=np.float64)
    for face, route in options:
        try:
            return _instantiate(product, cell, kin, q0, T_base_obj, face, route, floor)
        except PlanningError as exc:
            errors.append(f"{product.class_names[face.class_id]} + {len(route)} re-grasp(s): {exc}")
    raise PlanningError("no plan passes the checks: " + " | ".join(errors[:4]))


def _instantiate(product, cell, kin, q0, T_base_obj, face, route, floor) -> Plan:
    """Concrete waypoints for one route, searching rolls and station yaws; raises PlanningError."""
    b = _Builder(cell, kin, q0)
    last_error = ["no suction point with clearance"]

    budget = [_SEARCH_BUDGET]

    def stage(k: int, held: Face, T_obj: np.ndarray, where: str, grasps: list[Grasp]) -> Plan | None:
        for g in _grasp_choices(product, cell, held, T_obj, floor, where):
            budget[0] -= 1
            if budget[0] < 0:
                last_error[0] = f"search budget of {_SEARCH_BUDGET} grasp tries exhausted ({last_error[0]})"
                return None
            snap = b.snapshot()
            try:
                _pick(b, product, g, "grasp" if k == 0 else f"re-grasp {k}")
                if k == len(route):
                    T_shelf, mode = display_pose(product, cell, held)
                    _place_shelf(b, g.T_obj_tcp, T_shelf, mode, "shelf")
                    b.movej(np.asarray(cell.home_joints_rad), "home")
                    return Plan(list(b.steps), [*grasps, g], T_shelf, mode)
                rest, nxt = route[k]
                for yaw in _YAWS:
                    T_st = resting_pose(product, rest, cell.station_xy_m, yaw, floor)
                    snap2 = b.snapshot()
                    try:
                        _place_station(b, g.T_obj_tcp, T_st, f"station {k + 1}")
                        plan = stage(k + 1, nxt, T_st, "station", [*grasps, g])
                        if plan is not None:
                            return plan
                    except PlanningError as exc:
                        last_error[0] = str(exc)
                    b.restore(snap2)
            except PlanningError as exc:
                last_error[0] = str(exc)
            b.restore(snap)
        return None

    b.movej(np.asarray(cell.home_joints_rad), "home")
    b.add(Step("payload", "payload without product", mass_kg=cell.tool_mass_kg, cog_m=tuple(cell.tool_cog_m)))
    plan = stage(0, face, T_base_obj, "picking area", [])
    if plan is None:
        raise PlanningError(last_error[0])
    return plan
