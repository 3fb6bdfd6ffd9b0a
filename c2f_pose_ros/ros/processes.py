"""Start installed node executables as real processes and wait on DDS (the tests' and the demo's launcher).

The ``ros2`` CLI and launch are not available everywhere this package runs; these few helpers are
what the CI tests and ``c2f_demo`` need: a node in its own process on a chosen ROS_DOMAIN_ID, a
clean stop (SIGINT, then kill) that returns what it printed, and spinning until a condition holds.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time

import rclpy
from rclpy.node import Node


def start_node(executable: str, domain_id: int, params: dict | None = None, remaps: dict | None = None, params_file=None) -> subprocess.Popen:
    """Start an installed node executable in its own process on ``domain_id``."""
    exe = shutil.which(executable)
    assert exe, f"{executable} is not installed (run scripts/test.sh)"
    args = [exe, "--ros-args"]
    if params_file is not None:
        args += ["--params-file", str(params_file)]
    for k, v in (params or {}).items():
        args += ["-p", f"{k}:={v}"]
    for k, v in (remaps or {}).items():
        args += ["-r", f"{k}:={v}"]
    env = {**os.environ, "ROS_DOMAIN_ID": str(domain_id), "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def stop_node(proc: subprocess.Popen) -> str:
    """Stop a node process (SIGINT, then kill) and return what it printed."""
    if proc.poll() is None:
        proc.send_signal(2)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.stdout.read() if proc.stdout else ""


def spin_until(node: Node, predicate, timeout_s: float, proc: subprocess.Popen | None = None) -> bool:
    """Spin ``node`` until ``predicate()`` is true; False on timeout or when ``proc`` died."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
        if predicate():
            return True
        if proc is not None and proc.poll() is not None:
            return False
    return False
