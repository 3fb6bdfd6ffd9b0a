"""The pick-and-place plan, the re-grasp search, the safety checks and the simulated cell."""

import dataclasses

import numpy as np
import pytest

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform, make_transform
from c2f_pose_ros.grasping.backend import SafetyViolation
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.executor import PlanExecutor
from c2f_pose_ros.grasping.faces import planar_faces, suction_faces
from c2f_pose_ros.grasping.plan import PlanningError, display_pose, front_direction, plan_pick_and_place, regrasp_routes, resting_pose
from c2f_pose_ros.grasping.robot import SafetyLimits, UR5eKinematics, transform_from_ur_pose, ur_pose_from_transform
from c2f_pose_ros.grasping.sim import SimArm, SimWorld, simulate_pick_and_place
from c2f_pose_ros.products import load_product

CELL = CellConfig()
CAM = PinholeCamera.realsense_d435_color()


def _plan(product, T):
    return plan_pick_and_place(product, T, CELL, T_cam_obj=invert_transform(CELL.T_base_cam) @ T, camera=CAM)


def test_ur_pose_round_trip_and_ik_matches_fk():
    rng = np.random.default_rng(0)
    kin = UR5eKinematics(CELL.T_flange_tcp)
    for _ in range(20):
        q = rng.uniform(-2.5, 2.5, 6)
        q[2] = rng.uniform(-2.5, 2.5)
        T = kin.fk(q)
        np.testing.assert_allclose(transform_from_ur_pose(ur_pose_from_transform(T)), T, atol=1e-9)
        q2 = kin.ik(T, q)
        assert q2 is not None
        np.testing.assert_allclose(kin.fk(q2), T, atol=1e-6)
        np.testing.assert_allclose(q2, q, atol=1e-5)  # the closest solution is the one we came from


def test_safety_limits_reject_what_is_outside():
    lim = SafetyLimits()
    inside = make_transform(np.eye(3), (0.4, 0.0, 0.2))
    assert lim.tcp_violation(inside) == ""
    assert "outside the workspace" in lim.tcp_violation(make_transform(np.eye(3), (2.0, 0.0, 0.2)))
    assert "below the table" in lim.tcp_violation(make_transform(np.eye(3), (0.4, 0.0, 0.001)))
    assert "speed" in lim.linear_violation(0.5, 0.1)
    assert "acceleration" in lim.joint_violation(0.5, 10.0)
    with pytest.raises(ValueError, match="half of what ur_rtde allows"):
        SafetyLimits(max_linear_speed_m_s=2.0)


@pytest.mark.parametrize("name,rest,regrasps", [("sandwich", "back", 0), ("sandwich", "front", 1), ("riceball", "front", 1),
                                                ("cupsoup", "bottom", 0), ("lunchbox", "lid", 1)])
def test_routes_and_plans_for_resting_products(name, rest, regrasps):
    p = load_product(name)
    T = resting_pose(p, p.class_id(rest), CELL.picking_area_xy_m, 0.4, CELL.limits.table_z_m)
    plan = _plan(p, T)
    assert plan.regrasps == regrasps
    # The last grasp can display the product; every linear target is inside the limits.
    assert display_pose(p, CELL, plan.grasps[-1].face) is not None
    for s in plan.steps:
        if s.kind in ("movel", "approach"):
            assert CELL.limits.tcp_violation(s.T_base_tcp) == "" and s.speed <= CELL.limits.max_linear_speed_m_s
        if s.kind == "approach":
            assert CELL.limits.tcp_violation(s.T_far) == ""


def test_the_paper_sandwich_case_back_then_front():
    p = load_product("sandwich")
    back = next(f for f in planar_faces(p) if f.class_id == p.class_id("back"))
    routes = regrasp_routes(p, CELL, back)
    assert routes and len(routes[0]) == 1 and routes[0][0][1].class_id == p.class_id("front")


def test_a_product_out_of_reach_gets_no_plan():
    p = load_product("lunchbox")
    T = resting_pose(p, p.class_id("bottom"), (1.5, 0.0), 0.0, 0.0)
    with pytest.raises(PlanningError):
        _plan(p, T)


def test_an_upside_down_cup_soup_is_picked_by_its_label_and_shelved_front_out():
    p = load_product("cupsoup")
    T = resting_pose(p, p.class_id("lid"), CELL.picking_area_xy_m, 0.0, 0.0)
    r = simulate_pick_and_place(p, T, CELL, CAM)
    assert r.planned and r.placed_ok, r.state
    plan = _plan(p, T)
    assert p.class_names[plan.grasps[-1].face.class_id] == "label" and plan.shelf_mode == "front"
    # With only its flat lid and bottom graspable, no sequence of grasps can turn it over: reported, not attempted.
    flat_only = dataclasses.replace(p, suction=dataclasses.replace(p.suction, graspable_classes=(1, 2)))
    with pytest.raises(PlanningError, match="no sequence of suction grasps|no plan passes"):
        _plan(flat_only, T)


@pytest.mark.parametrize("name", ["sandwich", "riceball", "cupsoup", "lunchbox"])
def test_every_display_pose_shows_the_front_to_the_aisle_or_the_ceiling(name):
    p = load_product(name)
    aisle = np.asarray(CELL.shelf_aisle_dir)
    targets = [display_pose(p, CELL, f) for f in suction_faces(p) if f.class_id in p.suction.graspable_classes]
    targets = [t for t in targets if t is not None]
    assert targets
    for T, _ in targets:
        front = T[:3, :3] @ front_direction(p)
        horizontal = front - front[2] * np.array([0.0, 0.0, 1.0])
        if front[2] > 0.9:  # a front on top (the lunchbox lid) faces the shopper from above
            continue
        cos = horizontal @ aisle / np.linalg.norm(horizontal)
        assert cos > np.cos(np.radians(3.0)), (name, np.degrees(np.arccos(cos)))


@pytest.mark.parametrize("name,rest", [("sandwich", "front"), ("lunchbox", "bottom"), ("riceball", "back")])
def test_simulated_episode_places_the_product_front_out(name, rest):
    p = load_product(name)
    T = resting_pose(p, p.class_id(rest), CELL.picking_area_xy_m, 1.1, 0.0)
    r = simulate_pick_and_place(p, T, CELL, CAM)
    assert r.planned and r.first_grasp_ok and r.placed_ok, r.state
    assert r.position_error_m < 0.005 and r.front_error_deg < 2.0


@pytest.mark.parametrize("name,rest", [("lunchbox", "bottom"), ("cupsoup", "lid")])
def test_contact_detection_seals_on_a_product_farther_than_estimated(name, rest):
    """The estimate puts the grasped face 8 mm nearer than it is (a depth error along the approach):
    pressing to the planned point stops 4 mm short of the true surface; searching for contact seals."""
    p = load_product(name)
    T_true = resting_pose(p, p.class_id(rest), CELL.picking_area_xy_m, 0.7, 0.0)
    plan = _plan(p, T_true)
    approach = next(s for s in plan.steps if s.kind == "approach")
    axis = approach.T_base_tcp[:3, 2]  # the cup's approach direction
    T_est = T_true.copy()
    T_est[:3, 3] -= 0.008 * axis
    plan = _plan(p, T_est)
    planned = next(s for s in plan.steps if s.kind == "approach")
    assert np.linalg.norm(planned.T_far[:3, 3] - planned.T_base_tcp[:3, 3]) == pytest.approx(CELL.contact_search_m, abs=1e-9)
    blind = SimArm(CELL, SimWorld(p, T_true, CELL), contact_detection=False)
    assert not PlanExecutor(blind, grasp_retries=0).run(plan).ok
    arm = SimArm(CELL, SimWorld(p, T_true, CELL))
    report = PlanExecutor(arm, grasp_retries=0).run(plan)
    assert report.ok, report.state
    # The cup stopped at the true surface and pressed press_m from there: 8 mm past the planned point.
    presses = [c[1][:3, 3] for c in arm.commands if c[0] == "movel"]
    assert any(np.linalg.norm(t - (planned.T_base_tcp[:3, 3] + 0.008 * axis)) < 1e-3 for t in presses)


def test_a_wrong_pose_fails_the_seal_and_aborts_cleanly_after_one_retry():
    p = load_product("lunchbox")
    T_true = resting_pose(p, p.class_id("bottom"), CELL.picking_area_xy_m, 0.0, 0.0)
    T_est = T_true.copy()
    T_est[2, 3] += 0.03  # 3 cm too high: the cup stops short of the lid
    plan = _plan(p, T_est)
    arm = SimArm(CELL, SimWorld(p, T_true, CELL))
    report = PlanExecutor(arm, grasp_retries=1).run(plan)
    assert not report.ok and "no vacuum" in report.state
    assert sum("retrying" in s for s in report.log) == 1
    assert arm.suction is False and arm.world.T_tcp_obj is None
    # It ended backed off at the pre-grasp pose, above the product.
    assert arm.tcp_pose()[2, 3] > T_est[2, 3]


def test_abort_stops_the_plan_and_keeps_a_held_product():
    p = load_product("sandwich")
    T = resting_pose(p, p.class_id("back"), CELL.picking_area_xy_m, 0.0, 0.0)
    plan = _plan(p, T)
    arm = SimArm(CELL, SimWorld(p, T, CELL))
    ex = PlanExecutor(arm)
    ex.on_state = lambda s: ex.abort() if s.startswith("shelf") else None
    report = ex.run(plan)
    assert not report.ok and report.state.endswith("aborted")
    assert arm.vacuum_ok()  # still holding: an abort never drops the product
    assert arm.commands[-1] == ("stop",)


def test_a_protective_stop_ends_the_plan_without_further_motion():
    p = load_product("sandwich")
    T = resting_pose(p, p.class_id("back"), CELL.picking_area_xy_m, 0.0, 0.0)
    plan = _plan(p, T)
    arm = SimArm(CELL, SimWorld(p, T, CELL))
    marks = []

    def on_state(text):
        if text.endswith(": lift"):  # the controller goes into a protective stop as the lift starts
            arm.protective_stop = True
            marks.append(len(arm.commands))

    report = PlanExecutor(arm, on_state=on_state).run(plan)
    assert not report.ok and "protective stop" in report.state
    assert marks and [c for c in arm.commands[marks[0]:] if c[0] in ("movel", "movej")] == []


def test_no_command_outside_the_limits_is_ever_sent():
    arm = SimArm(CELL)
    out = make_transform(np.eye(3), (0.4, 0.0, -0.1))  # under the table
    with pytest.raises(SafetyViolation):
        arm.move_l(out, 0.1, 0.5)
    ok = arm.tcp_pose()
    with pytest.raises(SafetyViolation):
        arm.move_l(ok, 2.0, 0.5)  # too fast
    with pytest.raises(SafetyViolation):
        arm.move_j(np.array([0, -1.57, 4.0, 0, 0, 0]), 0.5, 0.5)  # elbow past its limit
    assert arm.commands == []


def test_cell_recording_and_poses_bag_drive_the_grasp_benchmark(tmp_path):
    """c2f_record_bag --cell puts products on the cell's table in its camera's view; a poses bag
    (what c2f_demo --poses-bag writes) replays in c2f_bench_grasp: a frame without a pose fails
    without motion, the others are judged against the recording's ground truth."""
    import shutil
    import subprocess

    from c2f_pose_ros.grasping.cell import CellConfig
    from c2f_pose_ros.ros.bag import read_bag
    from c2f_pose_ros.ros.conversions import transform_from_pose
    from c2f_pose_ros.tools.bench_grasp import POSE_TOPIC, resting_class
    from c2f_pose_ros.tools.demo import write_poses_bag

    rec = subprocess.run([shutil.which("c2f_record_bag"), "--cell", "--products", "lunchbox", "--frames", "3", "--out", str(tmp_path / "cell")],
                         capture_output=True, text=True, timeout=120)
    assert rec.returncode == 0, rec.stderr
    cell, p = CellConfig(), load_product("lunchbox")
    msgs = list(read_bag(tmp_path / "cell"))
    gts = [m for topic, _, m in msgs if topic == "/ground_truth/pose"]
    masks = [m for topic, _, m in msgs if topic == "/ground_truth/surface_mask"]
    assert len(gts) == 3 and all(np.frombuffer(bytes(m.data), np.uint8).astype(bool).sum() > 2000 for m in masks)
    rests = []
    for m in gts:
        T_base = cell.T_base_cam @ transform_from_pose(m.pose)
        lowest = (T_base[:3, :3] @ p.mesh.vertices.T + T_base[:3, 3:4])[2].min()
        assert abs(lowest - cell.limits.table_z_m) < 1e-6  # resting on the table
        rests.append(resting_class(p, T_base))
    assert rests == list(p.resting_classes[:3])
    # A poses bag: the truth as the estimate for two frames, no pose for the third.
    rows = [{"product": "lunchbox", "stamp": m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec, "_gt_msg": m, "_pose_msg": m if i < 2 else None}
            for i, m in enumerate(gts)]
    write_poses_bag(tmp_path / "poses", rows)
    assert sum(topic == POSE_TOPIC for topic, _, _ in read_bag(tmp_path / "poses")) == 2
    out = subprocess.run([shutil.which("c2f_bench_grasp"), "--poses-bag", str(tmp_path / "poses")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    total = next(line for line in out.stdout.splitlines() if line.startswith("TOTAL")).split()
    assert total[1:3] == ["3", "2"] and total[4] == "2"  # three frames, two plans and placements; no pose: no plan




def test_a_symmetric_twin_of_the_pose_is_regrasped_at_the_station():
    """A lunchbox lying on its lid, planned from its 180-degree twin (the same shape and labels: what the
    estimator may return): picked by the bottom, set on a long side at the station, it lands on the
    *other* long side, where it rests as stably, and the lid re-grasp seals. (The simulator used to
    know one long side only, toppled the box onto its bottom and lost the re-grasp.)"""
    p = load_product("lunchbox")
    S = p.symmetry_transforms()[1]
    T_true = resting_pose(p, p.class_id("lid"), CELL.picking_area_xy_m, 0.4, 0.0)
    r = simulate_pick_and_place(p, T_true, CELL, CAM, T_base_obj_est=T_true @ S)
    assert r.planned and r.regrasps == 1 and r.placed_ok, r.state
    world = SimWorld(p, resting_pose(p, p.class_id("long_side"), CELL.station_xy_m, 0.0, 0.0) @ S, CELL)
    before = world.T_base_obj.copy()
    world.settle(0.0)
    np.testing.assert_allclose(world.T_base_obj, before, atol=1e-9)  # it stays on that side


def test_a_side_face_estimated_a_little_down_is_approached_level():
    """A rice ball standing on its bottom, its back (vertical) to the robot and the front out of reach: the
    cell-demo frame that found no plan (session 26). An estimate a few degrees off tilts the back face's
    normal below the horizontal; within level_tol_deg it is still a side face, grasped with the tool level
    (the cup takes up the difference), re-grasped by the front at the station and shelved. Beyond it, the
    face faces the table."""
    from c2f_pose_ros.core.geometry import rotation_about
    from c2f_pose_ros.grasping.faces import analyze_faces
    from c2f_pose_ros.grasping.plan import level_tol_deg, level_turn

    p = load_product("riceball")
    c, s = np.cos(np.radians(107.854)), np.sin(np.radians(107.854))  # standing on its bottom (y up), yawed
    T_true = make_transform(np.array([[c, 0.0, s], [s, 0.0, -c], [0.0, 1.0, 0.0]]), (0.48277, -0.00908, 0.046))
    back = next(f for f in suction_faces(p) if p.class_names[f.class_id] == "back")
    n = T_true[:3, :3] @ back.normal_obj
    assert abs(n[2]) < 1e-4  # vertical
    axis = np.cross(n, [0.0, 0.0, 1.0]) / np.linalg.norm(np.cross(n, [0.0, 0.0, 1.0]))

    def tilted(deg):
        T = T_true.copy()
        T[:3, :3] = rotation_about(axis, -np.radians(deg)) @ T_true[:3, :3]
        return T

    def back_reason(T, tol):
        cands = analyze_faces(p, invert_transform(CELL.T_base_cam) @ T, CAM, CELL.table_up_cam, cup_radius_m=CELL.cup_radius_m,
                              max_tilt_deg=CELL.max_grasp_tilt_deg, level_tol_deg=tol)
        return next(c.reason for c in cands if c.face is back)

    tol = level_tol_deg(CELL)
    assert tol == pytest.approx(5.0)  # half the seal's 12 deg, less one
    T_est = tilted(3.0)
    assert (T_est[:3, :3] @ back.normal_obj)[2] < -0.05  # 3 deg below the horizontal
    assert back_reason(T_est, 0.0) == "facing the table" and back_reason(T_est, tol) == ""
    assert back_reason(tilted(8.0), tol) == "facing the table"
    np.testing.assert_allclose((level_turn(T_est[:3, :3] @ back.normal_obj) @ T_est[:3, :3] @ back.normal_obj)[2], 0.0, atol=1e-12)
    np.testing.assert_allclose(level_turn(np.array([0.0, 0.6, 0.8])), np.eye(3))
    plan = _plan(p, T_est)
    first = plan.grasps[0]
    assert p.class_names[first.face.class_id] == "back" and plan.regrasps == 1
    tool_z = (T_est @ first.T_obj_tcp)[:3, 2]
    assert abs(tool_z[2]) < 1e-9  # the tool level, not along the estimated normal
    r = simulate_pick_and_place(p, T_true, CELL, CAM, T_base_obj_est=T_est)
    assert r.planned and r.placed_ok, r.state
