"""Runs a validated :class:`~c2f_pose_ros.grasping.plan.Plan` on a robot backend, step by step.

The state machine is the plan itself: each step's label is the state reported through
``on_state`` while it runs. Failures end the run in a safe state and are reported, never retried
blindly:

* vacuum not OK after the approach: suction off, back off to the pre-grasp pose, try again from
  the approach (``cell.grasp_retries`` times), then abort there;
* vacuum lost while holding (hold check): stop, suction off only if nothing is held any more;
* a protective stop, a lost connection or a failed move: stop, report, no further motion;
* an abort request: stop the current move (stopL/stopJ), keep the suction as it is (a held
  product is not dropped), report.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from c2f_pose_ros.grasping.backend import MoveResult, RobotBackend, SafetyViolation
from c2f_pose_ros.grasping.plan import Plan, Step


@dataclass
class RunReport:
    """The outcome of running a plan."""

    ok: bool
    state: str  # the last state: "done", or "<step label>: <why>"
    steps_done: int = 0
    grasp_retries: int = 0  # grasps tried again after a vacuum failure
    log: list[str] = field(default_factory=list)


class PlanExecutor:
    """Executes plans on one backend; ``abort()`` may be called from any thread."""

    def __init__(self, backend: RobotBackend, grasp_retries: int = 1, on_state: Callable[[str], None] = lambda s: None) -> None:
        self.backend, self.grasp_retries, self.on_state = backend, grasp_retries, on_state
        self._abort = threading.Event()

    def abort(self) -> None:
        self._abort.set()

    def _state(self, report: RunReport, text: str) -> None:
        report.log.append(text)
        self.on_state(text)

    def _fail(self, report: RunReport, step: Step, why: str) -> RunReport:
        try:
            self.backend.stop()
        except Exception as exc:  # the connection may be the problem
            why += f" (stop failed: {exc})"
        report.ok, report.state = False, f"{step.label}: {why}"
        self._state(report, f"failed: {report.state}")
        return report

    def run(self, plan: Plan) -> RunReport:
        """Run ``plan`` to the end or to the first failure; never raises for robot-side failures."""
        self._abort.clear()
        report = RunReport(ok=False, state="started")
        be = self.backend
        if why := be.status():
            report.state = f"robot not ready: {why}"
            self._state(report, f"failed: {report.state}")
            return report
        retries = {}
        i = 0
        while i < len(plan.steps):
            step = plan.steps[i]
            if self._abort.is_set():
                return self._fail(report, step, "aborted")
            self._state(report, step.label)
            try:
                res = self._do(step)
            except SafetyViolation as exc:
                return self._fail(report, step, str(exc))
            except Exception as exc:  # a dropped connection, a controller error
                return self._fail(report, step, f"robot error: {exc}")
            if step.kind == "wait_vacuum" and not res.ok:
                if step.retry_from is not None and retries.get(i, 0) < self.grasp_retries:
                    retries[i] = retries.get(i, 0) + 1
                    report.grasp_retries += 1
                    self._state(report, f"{step.label}: no vacuum, retrying ({retries[i]}/{self.grasp_retries})")
                    be.set_suction(False)
                    back = be.move_l(step.retreat, step.speed, step.acc, self._abort.is_set)
                    if not back.ok:
                        return self._fail(report, step, f"backing off failed: {back.reason}")
                    i = step.retry_from
                    continue
                if step.retry_from is not None:  # nothing held: let go and back off
                    be.set_suction(False)
                    be.move_l(step.retreat, step.speed, step.acc, self._abort.is_set)
                return self._fail(report, step, res.reason or "no vacuum")
            if not res.ok:
                return self._fail(report, step, res.reason)
            report.steps_done += 1
            i += 1
        report.ok, report.state = True, "done"
        self._state(report, "done")
        return report

    def _do(self, s: Step) -> MoveResult:
        be = self.backend
        if s.kind == "movej":
            return be.move_j(s.q, s.speed, s.acc, self._abort.is_set)
        if s.kind == "movel":
            return be.move_l(s.T_base_tcp, s.speed, s.acc, self._abort.is_set)
        if s.kind == "approach":
            return self._approach(s)
        if s.kind == "suction":
            be.set_suction(s.on)
            return MoveResult(True)
        if s.kind == "payload":
            be.set_payload(s.mass_kg, s.cog_m)
            return MoveResult(True)
        if s.kind == "wait":
            return self._wait(s.timeout_s, lambda: False, True)
        if s.kind == "wait_vacuum":
            return self._wait(s.timeout_s, lambda: be.vacuum_ok() == s.on, False)
        raise ValueError(f"unknown step kind {s.kind!r}")

    def _approach(self, s: Step) -> MoveResult:
        """Into contact: search along the approach up to ``T_far``, then press ``press_m`` past the contact."""
        be = self.backend
        if s.T_far is None or not be.detects_contact:
            return be.move_l(s.T_base_tcp, s.speed, s.acc, self._abort.is_set)
        res = be.move_l(s.T_far, s.speed, s.acc, self._abort.is_set, until_contact=True)
        if not res.ok or not res.contact:
            return res  # no contact up to the end of the search: the vacuum check decides
        T = be.tcp_pose()
        d = s.T_far[:3, 3] - T[:3, 3]
        left = float(np.linalg.norm(d))
        if left > 1e-6:
            T[:3, 3] += d / left * min(s.press_m, left)
        return be.move_l(T, s.speed, s.acc, self._abort.is_set)

    def _wait(self, timeout_s: float, done: Callable[[], bool], until_timeout: bool) -> MoveResult:
        """Poll ``done`` for ``timeout_s``; ok when ``done`` (or when the time passes, if ``until_timeout``)."""
        end = time.monotonic() + timeout_s
        while True:
            if self._abort.is_set():
                return MoveResult(False, "aborted")
            if why := self.backend.status():
                return MoveResult(False, why)
            if not until_timeout and done():
                return MoveResult(True)
            if time.monotonic() >= end:
                return MoveResult(until_timeout, "" if until_timeout else "no vacuum")
            time.sleep(0.01)
