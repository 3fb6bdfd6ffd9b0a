"""The real UR5e over ur_rtde (RTDEControlInterface, RTDEReceiveInterface, RTDEIOInterface).

Every move is first checked against the safety limits (:func:`check_move_l` / :func:`check_move_j`:
nothing outside them is sent), then sent asynchronously; the backend polls its progress, the
safety status and the caller's stop request, and stops the arm (stopL/stopJ) on an abort, a
protective stop or our own deadline. An approach into contact runs under UR's contact detection
(startContactDetection in the direction of travel, moveL, readContactDetection polled; the
controller stops the arm at the contact), then waits for the arm to be still. A ``False`` return from ur_rtde is a failure. A lost
connection is retried with back-off (``reconnect``) before a command, never in the middle of one.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from c2f_pose_ros.grasping.backend import MoveResult, check_move_j, check_move_l
from c2f_pose_ros.grasping.cell import CellConfig
from c2f_pose_ros.grasping.robot import UR5eKinematics, transform_from_ur_pose, ur_pose_from_transform

# What the receive interface subscribes to (ur_rtde's default is every variable at 500 Hz).
RECEIVE_VARIABLES = ("timestamp", "actual_q", "actual_TCP_pose", "robot_mode", "safety_mode", "safety_status_bits",
                     "robot_status_bits", "runtime_state", "actual_digital_input_bits", "actual_digital_output_bits", "actual_TCP_speed",
                     "standard_analog_input0", "standard_analog_input1")


@dataclass(frozen=True)
class VacuumSensor:
    """Where the vacuum-OK signal comes in: a standard digital input, or analog input 0/1 with a threshold."""

    channel: int = 0
    analog: bool = False
    threshold: float = 0.5


class URRtdeBackend:
    """A :class:`~c2f_pose_ros.grasping.backend.RobotBackend` for a UR5e (e-Series) over ur_rtde.

    Args:
        ip: controller address.
        suction_output: standard digital output switching the vacuum.
        vacuum: the vacuum sensor input.
        move_timeout_s: deadline per move, after which the move is stopped and reported as failed.
        reconnect_tries: attempts (with back-off 0.5, 1, 2, ... s) to restore a lost connection.
    """

    def __init__(self, ip: str, cell: CellConfig, suction_output: int = 0, vacuum: VacuumSensor = VacuumSensor(),
                 move_timeout_s: float = 30.0, reconnect_tries: int = 3, log: Callable[[str], None] = print) -> None:
        self.ip, self.cell, self.limits = ip, cell, cell.limits
        self.kin = UR5eKinematics(cell.T_flange_tcp)
        self.suction_output, self.vacuum = suction_output, vacuum
        self.move_timeout_s, self.reconnect_tries, self.log = move_timeout_s, reconnect_tries, log
        self.ctrl = self.recv = self.io = None
        self._lost = False  # a connection was lost: nothing is sent until it is back

    # ------------------------------------------------------------------ connection
    def connect(self) -> None:
        import rtde_control
        import rtde_io
        import rtde_receive

        self.recv = rtde_receive.RTDEReceiveInterface(self.ip, -1.0, list(RECEIVE_VARIABLES))
        self.ctrl = rtde_control.RTDEControlInterface(self.ip)
        self.io = rtde_io.RTDEIOInterface(self.ip)
        self._require(self.ctrl.setTcp(list(self.cell.tcp_offset)), "setTcp")
        self.set_payload(self.cell.tool_mass_kg, self.cell.tool_cog_m)

    def _require(self, ok: bool, what: str) -> None:
        if not ok:
            raise RuntimeError(f"ur_rtde {what} returned False")

    def _ensure_connected(self) -> None:
        if self.ctrl is None:
            self.connect()
            return
        # The control interface reconnects by itself (its receive thread re-uploads the script);
        # calling into it meanwhile can crash ur_rtde, so it is only polled. The receive and I/O
        # interfaces are reconnected here.
        ifaces = (self.recv, self.ctrl, self.io)
        for k in range(self.reconnect_tries + 1):
            if all(i.isConnected() for i in ifaces):
                self._lost = False
                return
            if k == self.reconnect_tries:
                break
            self.log(f"UR connection lost, reconnecting ({k + 1}/{self.reconnect_tries})")
            time.sleep(0.5 * 2**k)
            for iface in (self.recv, self.io):
                try:
                    if not iface.isConnected():
                        iface.reconnect()
                except Exception as exc:  # the controller may still be away
                    self.log(f"reconnect failed: {exc}")
        raise ConnectionError(f"no connection to the UR controller at {self.ip}")

    def status(self) -> str:
        try:
            self._ensure_connected()
        except Exception as exc:
            return f"disconnected: {exc}"
        if self.recv.isEmergencyStopped():
            return "emergency stop"
        if self.recv.isProtectiveStopped():
            return "protective stop"
        return ""

    # ------------------------------------------------------------------ state
    def joints(self) -> np.ndarray:
        self._ensure_connected()
        return np.asarray(self.recv.getActualQ(), dtype=np.float64)

    def tcp_pose(self) -> np.ndarray:
        self._ensure_connected()
        return transform_from_ur_pose(self.recv.getActualTCPPose())

    # ------------------------------------------------------------------ motion
    detects_contact = True

    def move_l(self, T_base_tcp, speed, acc, should_stop=lambda: False, until_contact=False) -> MoveResult:
        check_move_l(self.limits, T_base_tcp, speed, acc)
        move = lambda: self.ctrl.moveL(ur_pose_from_transform(T_base_tcp), speed, acc, True)  # noqa: E731
        stop = lambda: self.ctrl.stopL(self.limits.max_linear_acc_m_s2)  # noqa: E731
        if not until_contact:
            return self._move(move, stop, should_stop)
        self._ensure_connected()
        d = T_base_tcp[:3, 3] - self.tcp_pose()[:3, 3]
        d = d / max(float(np.linalg.norm(d)), 1e-9)
        if not self.ctrl.startContactDetection([float(v) for v in d] + [0.0, 0.0, 0.0]):
            return MoveResult(False, "the controller rejected contact detection (it needs PolyScope 5.4+; "
                                     "cell.contact_search_m:=0 approaches to the planned press point without it)")
        try:
            return self._move(move, stop, should_stop, contact=True)
        finally:
            if self.ctrl.isConnected() and not self._lost:
                self.ctrl.stopContactDetection()

    def move_j(self, q, speed, acc, should_stop=lambda: False) -> MoveResult:
        check_move_j(self.limits, self.kin, q, speed, acc)
        return self._move(lambda: self.ctrl.moveJ([float(v) for v in q], speed, acc, True),
                          lambda: self.ctrl.stopJ(self.limits.max_joint_acc_rad_s2), should_stop)

    def _move(self, start, stop, should_stop, contact: bool = False) -> MoveResult:
        self._ensure_connected()
        if why := self.status():
            return MoveResult(False, why)
        if not start():
            if not (self.ctrl.isConnected() and self.recv.isConnected()) or self.status():
                return MoveResult(False, f"connection lost: the move was not sent ({self.status() or 'reconnecting'})")
            return MoveResult(False, "the controller rejected the move")
        deadline = time.monotonic() + self.move_timeout_s
        time.sleep(0.02)
        while True:
            if should_stop():
                stop()
                return MoveResult(False, "aborted")
            if not (self.ctrl.isConnected() and self.recv.isConnected()):
                self._lost = True
                return MoveResult(False, "connection lost during the move")
            if why := self.status():
                return MoveResult(False, why)
            if contact and self.ctrl.readContactDetection():
                return self._still(deadline)
            if self.ctrl.getAsyncOperationProgress() < 0:
                # The controller also ends the move when it stops at a contact: ask again.
                if contact and self.ctrl.readContactDetection():
                    return self._still(deadline)
                return MoveResult(True)
            if time.monotonic() > deadline:
                stop()
                return MoveResult(False, f"timeout after {self.move_timeout_s:.0f} s")
            time.sleep(0.01)

    def _still(self, deadline: float) -> MoveResult:
        """After a contact: wait until the controller has brought the arm to rest there."""
        while time.monotonic() < deadline:
            if why := self.status():
                return MoveResult(False, why)
            if np.linalg.norm(self.recv.getActualTCPSpeed()[:3]) < 1e-3:
                return MoveResult(True, contact=True)
            time.sleep(0.01)
        self.ctrl.stopL(self.limits.max_linear_acc_m_s2)
        return MoveResult(False, f"timeout after {self.move_timeout_s:.0f} s (still moving after a contact)")

    def stop(self) -> None:
        # After a lost connection the controller stops the arm itself when the script loses RTDE;
        # sending stopL into ur_rtde's reconnect would race with it.
        if self.ctrl is not None and not self._lost and self.ctrl.isConnected():
            self.ctrl.stopL(self.limits.max_linear_acc_m_s2)

    # ------------------------------------------------------------------ tool
    def set_suction(self, on: bool) -> None:
        self._ensure_connected()
        self._require(self.io.setStandardDigitalOut(self.suction_output, bool(on)), "setStandardDigitalOut")

    def vacuum_ok(self) -> bool:
        self._ensure_connected()
        v = self.vacuum
        if v.analog:
            value = self.recv.getStandardAnalogInput0() if v.channel == 0 else self.recv.getStandardAnalogInput1()
            return value >= v.threshold
        return bool(self.recv.getDigitalInState(v.channel))

    def set_payload(self, mass_kg: float, cog_m) -> None:
        self._ensure_connected()
        self._require(self.ctrl.setPayload(float(mass_kg), [float(c) for c in cog_m]), "setPayload")

    def close(self) -> None:
        for iface in (self.ctrl, self.io, self.recv):
            if iface is None:
                continue
            try:
                if iface is self.ctrl:
                    iface.stopScript()
                iface.disconnect()
            except Exception as exc:
                self.log(f"closing ur_rtde: {exc}")
