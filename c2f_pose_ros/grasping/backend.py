"""The robot interface the plan executor drives, and the safety checks every backend applies.

:class:`RobotBackend` is the small interface both backends implement: the real UR5e over ur_rtde
(:mod:`c2f_pose_ros.grasping.ur_backend`) and the simulated one (:mod:`c2f_pose_ros.grasping.sim`).
Moves are synchronous from the executor's view but interruptible: ``move_*`` return a
:class:`MoveResult` and stop early when ``should_stop()`` turns true (an abort request), a
deadline passes, or the robot reports a protective stop. ``move_l(..., until_contact=True)``
stops at the first contact of the tool with something (UR's contact detection; the simulator's
true product and table) and says so in ``MoveResult.contact``. Every backend calls :func:`check_move_l`
/ :func:`check_move_j` before it sends anything, so no command outside the limits leaves the host.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from c2f_pose_ros.grasping.robot import SafetyLimits, UR5eKinematics


@dataclass(frozen=True)
class MoveResult:
    """How a move ended: ``ok``, or why not (``"aborted"``, ``"timeout"``, ``"protective stop"``, ...).

    ``contact``: a ``move_l(..., until_contact=True)`` stopped at a contact before its target.
    """

    ok: bool
    reason: str = ""
    contact: bool = False


class SafetyViolation(RuntimeError):
    """A command outside the safety limits was about to be sent; it was not."""


class RobotBackend(Protocol):
    """What the executor needs from a robot (poses are ``T_base_tcp``, joints radians).

    ``detects_contact``: ``move_l(..., until_contact=True)`` stops at a contact (else the
    executor approaches to the planned press point).
    """

    detects_contact: bool

    def connect(self) -> None: ...
    def status(self) -> str: ...  # "" when ready, else why not (protective stop, disconnected, ...)
    def joints(self) -> np.ndarray: ...
    def tcp_pose(self) -> np.ndarray: ...
    def move_j(self, q: np.ndarray, speed: float, acc: float, should_stop: Callable[[], bool]) -> MoveResult: ...
    def move_l(self, T_base_tcp: np.ndarray, speed: float, acc: float, should_stop: Callable[[], bool],
               until_contact: bool = False) -> MoveResult: ...
    def set_suction(self, on: bool) -> None: ...
    def vacuum_ok(self) -> bool: ...
    def set_payload(self, mass_kg: float, cog_m) -> None: ...
    def stop(self) -> None: ...
    def close(self) -> None: ...


def check_move_l(limits: SafetyLimits, T_base_tcp: np.ndarray, speed: float, acc: float) -> None:
    """Raise :class:`SafetyViolation` unless a moveL is within the limits (every backend calls it)."""
    why = limits.tcp_violation(T_base_tcp) or limits.linear_violation(speed, acc)
    if why:
        raise SafetyViolation(f"moveL refused: {why}")


def check_move_j(limits: SafetyLimits, kin: UR5eKinematics, q: np.ndarray, speed: float, acc: float) -> None:
    """Raise :class:`SafetyViolation` unless a moveJ is within the joint limits, speeds and workspace."""
    q = np.asarray(q, dtype=np.float64)
    if q.shape != (6,) or not np.all(np.isfinite(q)):
        raise SafetyViolation(f"moveJ refused: joint target must be 6 finite numbers, got {q!r}")
    if np.any(q < kin.limits[:, 0]) or np.any(q > kin.limits[:, 1]):
        raise SafetyViolation(f"moveJ refused: {np.round(q, 3).tolist()} outside the joint limits")
    why = limits.tcp_violation(kin.fk(q)) or limits.joint_violation(speed, acc)
    if why:
        raise SafetyViolation(f"moveJ refused: {why}")
