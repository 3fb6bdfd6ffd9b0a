"""The ur_rtde backend: the unmodified ur_rtde client against the fake UR controller on 127.0.0.1."""

import threading
import time

import numpy as np
import pytest
from fake_ur_controller import FakeURProcess

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import invert_transform, make_transform
from c2f_pose_ros.grasping.backend import SafetyViolation
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.executor import PlanExecutor
from c2f_pose_ros.grasping.plan import plan_pick_and_place, resting_pose
from c2f_pose_ros.grasping.robot import transform_from_ur_pose
from c2f_pose_ros.grasping.ur_backend import URRtdeBackend
from c2f_pose_ros.products import load_product

CELL = CellConfig()
CAM = PinholeCamera.realsense_d435_color()


@pytest.fixture
def fake():
    f = FakeURProcess(q0=list(CELL.home_joints_rad), time_scale=25.0)
    yield f
    f.stop()


@pytest.fixture
def robot(fake):
    be = URRtdeBackend("127.0.0.1", CELL, suction_output=0, move_timeout_s=20.0, log=lambda m: None)
    be.connect()
    yield be
    be.close()


def _plan(name="sandwich", rest="back"):
    p = load_product(name)
    T = resting_pose(p, p.class_id(rest), CELL.picking_area_xy_m, 0.3, 0.0)
    return plan_pick_and_place(p, T, CELL, T_cam_obj=invert_transform(CELL.T_base_cam) @ T, camera=CAM)


def _within_limits(moves):
    lim = CELL.limits
    for kind, target, speed, acc in moves:
        if kind == "movel":
            assert lim.tcp_violation(transform_from_ur_pose(target)) == "" and lim.linear_violation(speed, acc) == ""
        else:
            assert lim.joint_violation(speed, acc) == ""


def test_full_pick_and_place(fake, robot):
    plan = _plan()
    report = PlanExecutor(robot).run(plan)
    assert report.ok, report.state
    st = fake.state()
    n_moves = sum(s.kind in ("movel", "movej", "approach") for s in plan.steps)
    assert len(st["moves"]) == n_moves
    _within_limits(st["moves"])
    assert st["digital_outputs"] == 0  # released at the shelf
    np.testing.assert_allclose(st["q"], CELL.home_joints_rad, atol=1e-6)  # ended at home
    np.testing.assert_allclose(st["tcp"], CELL.T_flange_tcp, atol=1e-9)  # setTcp reached the controller
    assert st["payload"][0] == pytest.approx(CELL.tool_mass_kg)


def test_approach_stops_at_contact_and_presses_from_there():
    """UR contact detection: the product's top is 6 mm higher than planned; the approach stops there."""
    plan = _plan()
    approach = next(s for s in plan.steps if s.kind == "approach")
    surface_z = approach.T_base_tcp[2, 3] + CELL.press_m + 0.006
    fake = FakeURProcess(q0=list(CELL.home_joints_rad), time_scale=25.0, contact_z_m=surface_z)
    try:
        be = URRtdeBackend("127.0.0.1", CELL, move_timeout_s=20.0, log=lambda m: None)
        be.connect()
        try:
            report = PlanExecutor(be).run(plan)
        finally:
            be.close()
        assert report.ok, report.state
        st = fake.state()
    finally:
        fake.stop()
    assert st["contacted"] and {62, 64, 63} <= set(st["commands"])
    # The press after the contact went press_m below the surface, 6 mm above the planned press point.
    z = [transform_from_ur_pose(t)[2, 3] for kind, t, _, _ in st["moves"] if kind == "movel"]
    assert any(abs(v - (surface_z - CELL.press_m)) < 1.5e-3 for v in z), (surface_z, z)
    _within_limits(st["moves"])


def test_vacuum_failure_retries_then_aborts_cleanly(fake, robot):
    fake.set_vacuum("never")
    report = PlanExecutor(robot, grasp_retries=1).run(_plan())
    assert not report.ok and "no vacuum" in report.state
    assert sum("retrying" in s for s in report.log) == 1
    st = fake.state()
    assert st["digital_outputs"] == 0  # suction off
    assert robot.tcp_pose()[2, 3] > 0.05  # backed off above the product


def _run_async(executor, plan):
    out = {}
    t = threading.Thread(target=lambda: out.setdefault("report", executor.run(plan)))
    t.start()
    return t, out


def _wait_moving(fake, timeout_s=10.0):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if fake.state()["moving"]:
            return True
        time.sleep(0.005)
    return False


def test_protective_stop_mid_move_stops_and_reports(fake, robot):
    t, out = _run_async(PlanExecutor(robot), _plan())
    assert _wait_moving(fake)
    n = len(fake.inject_protective_stop()["moves"])
    t.join(timeout=20)
    report = out["report"]
    assert not report.ok and "protective stop" in report.state
    assert len(fake.state()["moves"]) == n  # no further motion


def test_abort_mid_plan_sends_stop(fake, robot):
    ex = PlanExecutor(robot)
    t, out = _run_async(ex, _plan())
    assert _wait_moving(fake)
    ex.abort()
    t.join(timeout=20)
    assert not out["report"].ok and out["report"].state.endswith("aborted")
    st = fake.state()
    assert 33 in st["commands"] and not st["moving"]  # stopL reached the controller


def _lost_connection_client(queue) -> None:
    """The client side, in a child process: ur_rtde 1.6.5's own reconnect thread sometimes crashes
    (SIGSEGV) after a dropped connection, which must not take the test runner with it."""
    import os

    robot = URRtdeBackend("127.0.0.1", CELL, move_timeout_s=20.0, reconnect_tries=1, log=lambda m: None)
    robot.connect()
    t, out = _run_async(PlanExecutor(robot), _plan())
    queue.put("running")
    t.join(timeout=30)
    report = out.get("report")
    queue.put({"ok": report.ok, "state": report.state} if report else {"ok": False, "state": "still running"})
    queue.close()
    queue.join_thread()  # flush before the hard exit
    os._exit(0)


def test_lost_connection_mid_move_fails_cleanly_without_further_motion(fake):
    import multiprocessing as mp
    import queue as queue_mod

    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    proc = ctx.Process(target=_lost_connection_client, args=(q,))
    proc.start()
    assert q.get(timeout=60) == "running"
    assert _wait_moving(fake)
    n = len(fake.drop_connections()["moves"])
    try:
        res = q.get(timeout=40)
    except queue_mod.Empty:
        res = None
    proc.join(timeout=10)
    if proc.is_alive():
        proc.kill()
    # Whatever the client library did, nothing more reached the controller after the drop.
    time.sleep(0.5)
    assert len(fake.state()["moves"]) == n
    if res is not None:  # the client survived: the plan failed with the reason
        assert not res["ok"] and ("connection" in res["state"] or "rejected" in res["state"] or "robot error" in res["state"]), res
    else:  # ur_rtde's reconnect thread crashed the client process (a known ur_rtde 1.6.5 behaviour)
        assert proc.exitcode not in (0, None)


def test_unsafe_commands_never_reach_the_controller(fake, robot):
    below_table = make_transform(np.eye(3), (0.4, 0.0, -0.2))
    with pytest.raises(SafetyViolation):
        robot.move_l(below_table, 0.05, 0.5)
    with pytest.raises(SafetyViolation):
        robot.move_l(robot.tcp_pose(), 1.0, 0.5)  # faster than the cap
    with pytest.raises(SafetyViolation):
        robot.move_j(np.array(CELL.home_joints_rad) + [0, 0, 3.0, 0, 0, 0], 0.5, 0.5)
    assert fake.state()["moves"] == []
