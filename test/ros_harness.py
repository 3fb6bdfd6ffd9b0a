"""Real processes over real DDS for the node tests: start a node, talk to it from this process.

Every test module gets its own ROS_DOMAIN_ID so tests cannot hear each other.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import time

import rclpy
from rclpy.node import Node


def free_domain_id(seed: int) -> int:
    """A ROS_DOMAIN_ID for this test process (1..100), distinct per module seed."""
    return 1 + (os.getpid() * 7 + seed) % 100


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


@contextlib.contextmanager
def ros_test_node(name: str, seed: int):
    """rclpy initialised on this module's own domain, and a node to talk from: ``(node, domain_id)``."""
    domain = free_domain_id(seed)
    rclpy.init(domain_id=domain)
    node = Node(name)
    try:
        yield node, domain
    finally:
        node.destroy_node()
        rclpy.shutdown()
